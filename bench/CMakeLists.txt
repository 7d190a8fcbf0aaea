# Benchmark suites, run by `sticky bench SUITE`. Apart from the tests on purpose.
add_library(sticky_bench STATIC
  rows.cpp
  suites.cpp
)
target_include_directories(sticky_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sticky_bench
  PUBLIC sticky_touch
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
sticky_target(sticky_bench)
