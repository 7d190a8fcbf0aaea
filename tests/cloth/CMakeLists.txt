sticky_add_test(test_cloth
  SOURCES
    test_solver.cpp
    test_tear.cpp
    test_collide.cpp
    test_robust.cpp
    test_creation.cpp
    test_app.cpp
    test_tasks.cpp
    test_alloc.cpp
    test_hard_cases.cpp
    test_big_cloth.cpp
  LIBS sticky_cloth)
