sticky_add_test(test_touch
  SOURCES test_touch_core.cpp test_touch_files.cpp test_tuio_udp.cpp test_hostile_input.cpp test_hostile_udp.cpp test_tuio_writer.cpp
  LIBS sticky_touch sticky_touch_io sticky_touch_tuio PkgConfig::LIBLO)
# TUIO under a 10 000 touches/s flood with a 50 Hz TeleopApp consumer: its own program,
# so the touch tests above need no MuJoCo.
sticky_add_test(test_touch_load
  SOURCES test_touch_load.cpp
  LIBS sticky_teleop sticky_touch_tuio PkgConfig::LIBLO)
