# Teleoperation (thesis ch. 3): scene composition, robot view, whole-tree IK,
# registration, control region, TeleopApp. MuJoCo itself comes through src/mj.
add_library(sticky_teleop STATIC
  scene.cpp
  robot.cpp
  ik_model.cpp
  ik_kinematics.cpp
  ik_geometry.cpp
  ik_broadphase.cpp
  ik_collision.cpp
  ik_solve.cpp
  registration.cpp
  control_region.cpp
  teleop_app.cpp
)
target_include_directories(sticky_teleop PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sticky_teleop
  PUBLIC sticky_mj Eigen3::Eigen sticky_touch
  PRIVATE nlohmann_json::nlohmann_json sticky_data)
sticky_target(sticky_teleop)
