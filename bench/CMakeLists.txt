# Benchmark suites, run by `sticky bench SUITE`. Apart from the tests on purpose.
add_library(sticky_bench STATIC
  rows.cpp
  suites.cpp
  touch_bench.cpp
  cloth_bench.cpp
  cloth_stability_bench.cpp
  ik_bench.cpp
  render_bench.cpp
  scenario_bench.cpp
  live_bench.cpp
)
target_include_directories(sticky_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sticky_bench
  PUBLIC sticky_touch
  PRIVATE sticky_touch_tuio nlohmann_json::nlohmann_json Threads::Threads sticky_version)
target_link_libraries(sticky_bench PRIVATE sticky_cloth mujoco::mujoco)
find_package(orocos_kdl REQUIRED)  # Debian liborocos-kdl-dev: the IK suite's peer
target_link_libraries(sticky_bench PRIVATE sticky_teleop ${orocos_kdl_LIBRARIES})
target_link_libraries(sticky_bench PRIVATE sticky_render sticky_scenario sticky_session)
target_link_libraries(sticky_bench PRIVATE sticky_data)
sticky_target(sticky_bench)
