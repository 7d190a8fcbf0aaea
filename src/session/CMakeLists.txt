# Sessions: the cloth and teleop applications on a scenario's scene behind one
# interface (session.h), and the one scenario runner that drives them. The live
# window and headless replay drive the same sessions (src/live).
pkg_check_modules(GLFW3_KEYS REQUIRED IMPORTED_TARGET glfw3)  # GLFW_KEY_* names only: nothing is linked
add_library(sticky_session STATIC
  cloth_session.cpp
  run.cpp
  teleop_session.cpp
)
target_include_directories(sticky_session PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(sticky_session PRIVATE ${GLFW3_KEYS_INCLUDE_DIRS})
target_link_libraries(sticky_session
  PUBLIC sticky_scenario sticky_touch sticky_render sticky_cloth sticky_teleop sticky_mj
  PRIVATE sticky_touch_io nlohmann_json::nlohmann_json)
sticky_target(sticky_session)
