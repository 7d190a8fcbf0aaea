# The `sticky` executable: the command line over every module.
add_executable(sticky
  cmd_bench.cpp
  cmd_live.cpp
  cmd_replay.cpp
  cmd_scenarios.cpp
  demo.cpp
  input_options.cpp
  live_options.cpp
  main.cpp
  monitor.cpp
)
target_include_directories(sticky PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_compile_definitions(sticky PRIVATE STICKY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(sticky PRIVATE sticky_touch sticky_touch_io sticky_touch_tuio sticky_scenario sticky_live sticky_bench CLI11::CLI11 sticky_version)
sticky_target(sticky)
set_target_properties(sticky PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
