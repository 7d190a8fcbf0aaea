// The list of benchmark suites. Each suite lives in its own file.
#include "bench/bench.h"

namespace sticky::bench {

std::vector<Row> runTouchBench(const SuiteOptions&);  // touch_bench.cpp
std::vector<Row> runClothBench(const SuiteOptions&);  // cloth_bench.cpp
std::vector<Row> runClothStabilityBench(const SuiteOptions&);  // cloth_stability_bench.cpp
std::vector<Row> runIkBench(const SuiteOptions&);     // ik_bench.cpp
std::vector<Row> runRenderBench(const SuiteOptions&); // render_bench.cpp
std::vector<Row> runScenarioBench(const SuiteOptions&);  // scenario_bench.cpp
std::vector<Row> runLiveBench(const SuiteOptions&);      // live_bench.cpp

const std::vector<Suite>& suites() {
  static const std::vector<Suite> all = {
      {"touch", runTouchBench},
      {"cloth", runClothBench},
      {"cloth-stability", runClothStabilityBench},
      {"ik", runIkBench},
      {"render", runRenderBench},
      {"scenarios", runScenarioBench},
      {"live", runLiveBench},
  };
  return all;
}

}  // namespace sticky::bench
