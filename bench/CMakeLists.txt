# Benchmark suites, run by `sticky bench SUITE`. Apart from the tests on purpose.
add_library(sticky_bench STATIC
  rows.cpp
  suites.cpp
  touch_bench.cpp
  cloth_bench.cpp
)
target_include_directories(sticky_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sticky_bench
  PUBLIC sticky_touch
  PRIVATE sticky_touch_tuio nlohmann_json::nlohmann_json PkgConfig::LIBLO Threads::Threads)
target_link_libraries(sticky_bench PRIVATE sticky_cloth mujoco::mujoco)
sticky_target(sticky_bench)
