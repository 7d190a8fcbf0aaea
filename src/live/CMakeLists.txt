# Live sessions: the window (GLFW, no GL context; frames from the offscreen renderer
# put up with XPutImage), the mouse as a TUIO pseudo-sender on loopback, the cloth
# and teleop sessions (src/session) at their fixed rate, headless replay to video.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)  # Debian libpng-dev: screenshots
find_package(X11 REQUIRED)
add_library(sticky_live STATIC
  draw_state.cpp
  key_log.cpp
  live_loop.cpp
  loop_stats.cpp
  loopback_sender.cpp
  mouse_touches.cpp
  pad_view.cpp
  png_file.cpp
  quality.cpp
  replay_video.cpp
  sim_thread.cpp
  view_camera.cpp
  window.cpp
)
target_include_directories(sticky_live PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sticky_live
  PUBLIC sticky_session sticky_touch sticky_touch_tuio sticky_render sticky_scenario sticky_cloth sticky_teleop sticky_mj
  PRIVATE PkgConfig::GLFW3 PkgConfig::LIBPNG X11::X11 X11::Xext Threads::Threads Eigen3::Eigen nlohmann_json::nlohmann_json)
sticky_target(sticky_live)
