#include "scenario/run.h"

#include <stdexcept>

#include "scenario/cloth_run.h"
#include "scenario/teleop_run.h"

namespace sticky::scenario {

RunResult runScenario(const ScenarioDef& def, const RunOptions& opt) {
  if (def.app == "cloth") return runClothScenario(def, opt);
  return runTeleopScenario(def, opt);
}

}  // namespace sticky::scenario
