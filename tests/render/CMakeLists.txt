sticky_add_test(test_render
  SOURCES test_render.cpp test_video_hostile.cpp
  LIBS sticky_render sticky_mj)
