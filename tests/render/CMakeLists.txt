sticky_add_test(test_render
  SOURCES test_render.cpp
  LIBS sticky_render)
