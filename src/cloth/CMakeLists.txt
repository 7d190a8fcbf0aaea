# Standalone cloth (thesis ch. 2): Verlet particles, constraints, colliders, tearing,
# sticky fingers and pins, and the cloth application over touch frames.
# Eigen and the touch core only: no MuJoCo, no liblo.
add_library(sticky_cloth STATIC
  anchor_tethers.cpp
  anchors.cpp
  cloth_app.cpp
  cloth_model.cpp
  cloth_world.cpp
  colliders.cpp
  constraints.cpp
  creation.cpp
  integrate.cpp
  measures.cpp
  projection_kernels.cpp
  projection_plan.cpp
  step.cpp
  stretch_limit.cpp
  tear.cpp
)
target_include_directories(sticky_cloth PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sticky_cloth PUBLIC Eigen3::Eigen sticky_touch)
sticky_target(sticky_cloth)
# The projection kernels must round alike at every SIMD width (bit-identical results):
# no contraction of a multiply and an add into an FMA, which GCC does by default in
# C++ wherever the target has FMA (the AVX-512 kernel's target implies it).
set_source_files_properties(constraints.cpp projection_kernels.cpp stretch_limit.cpp
  PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
