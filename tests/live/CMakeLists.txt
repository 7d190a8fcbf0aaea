sticky_add_test(test_live
  SOURCES test_live_window.cpp test_mouse_touches.cpp test_live_scenes.cpp test_live_parts.cpp test_session_drivers.cpp
  LIBS sticky_live sticky_touch_tuio sticky_render PkgConfig::LIBLO nlohmann_json::nlohmann_json
  # Live windows render and step in real time: two at once on 2 cores starve each other
  # (the cloth window tests failed their frame-rate and drag checks so under ctest -j2).
  LOCK live_window)
target_compile_definitions(test_live PRIVATE STICKY_BINARY="$<TARGET_FILE:sticky>")
add_dependencies(test_live sticky)
