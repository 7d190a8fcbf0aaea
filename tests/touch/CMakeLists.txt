sticky_add_test(test_touch
  SOURCES test_touch_core.cpp test_touch_files.cpp test_tuio_udp.cpp
  LIBS sticky_touch sticky_touch_io sticky_touch_tuio PkgConfig::LIBLO)
