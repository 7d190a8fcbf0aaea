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
    test_split_tear.cpp
    test_cut_stitch.cpp
    test_smooth.cpp
    test_user_test.cpp
    test_contact_ellipse.cpp
    test_outline.cpp
  LIBS sticky_cloth)
