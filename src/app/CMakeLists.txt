# The `sticky` executable: the command line over every module.
add_executable(sticky
  budget_options.cpp
  cli_checks.cpp
  cmd_bench.cpp
  cmd_live.cpp
  cmd_merge.cpp
  cmd_replay.cpp
  cmd_scenarios.cpp
  cmd_sweep.cpp
  demo.cpp
  input_options.cpp
  live_options.cpp
  main.cpp
  monitor.cpp
  sweep_files.cpp
  sweep_table.cpp
)
target_include_directories(sticky PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(sticky PRIVATE sticky_touch sticky_touch_io sticky_touch_tuio sticky_scenario sticky_session sticky_live sticky_bench sticky_mj CLI11::CLI11 sticky_version nlohmann_json::nlohmann_json sticky_data)
sticky_target(sticky)
set_target_properties(sticky PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# `cmake --install build --prefix P`: P/bin/sticky finds its data in P/share/sticky
# (data/data_dir.h), so the install can be moved and needs no source tree.
include(GNUInstallDirs)
install(TARGETS sticky RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models ${PROJECT_SOURCE_DIR}/scenarios
        DESTINATION ${CMAKE_INSTALL_DATADIR}/sticky)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
