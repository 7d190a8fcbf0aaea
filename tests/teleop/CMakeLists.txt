sticky_add_test(test_teleop
  SOURCES test_models.cpp test_ik.cpp test_ik_hard.cpp test_ik_avoid.cpp test_app.cpp test_alloc.cpp
  LIBS sticky_teleop)
