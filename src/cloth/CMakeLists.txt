# Standalone cloth (thesis ch. 2): Verlet particles, constraints, colliders, tearing,
# sticky fingers and pins, and the cloth application over touch frames.
# Eigen and the touch core only: no MuJoCo, no liblo.
add_library(sticky_cloth STATIC
  anchor_tethers.cpp
  anchors.cpp
  cloth_app.cpp
  cloth_mode.cpp
  cloth_model.cpp
  cloth_world.cpp
  colliders.cpp
  constraints.cpp
  creation.cpp
  hold_patch.cpp
  cut.cpp
  integrate.cpp
  measures.cpp
  projection_kernels.cpp
  projection_plan.cpp
  repulsion.cpp
  mesh_cloth.cpp
  outline.cpp
  outline_mesh.cpp
  split_tear.cpp
  step.cpp
  stretch_hierarchy.cpp
  stretch_limit.cpp
  tear.cpp
  topology_edit.cpp
)
target_include_directories(sticky_cloth PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sticky_cloth PUBLIC Eigen3::Eigen sticky_touch)
# CGAL's 2D constrained Delaunay mesher (Debian libcgal-dev, header-only), used by
# outline_mesh.cpp alone for arbitrarily shaped cloths; PRIVATE: no CGAL header leaks.
find_package(CGAL REQUIRED)
target_link_libraries(sticky_cloth PRIVATE CGAL::CGAL)
sticky_target(sticky_cloth)
# The projection kernels must round alike at every SIMD width (bit-identical results):
# no contraction of a multiply and an add into an FMA, which GCC does by default in
# C++ wherever the target has FMA (the AVX-512 kernel's target implies it).
set_source_files_properties(constraints.cpp projection_kernels.cpp stretch_hierarchy.cpp stretch_limit.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
