#include "scenario/run.h"

#include <stdexcept>

#include "scenario/cloth_run.h"

namespace sticky::scenario {

RunResult runScenario(const ScenarioDef& def, const RunOptions& opt) {
  if (def.app == "cloth") return runClothScenario(def, opt);
  throw std::runtime_error(def.file + ": teleop scenarios are not available yet");
}

}  // namespace sticky::scenario
