// Runs any scenario: dispatches on its application.
#pragma once

#include "scenario/results.h"
#include "scenario/run_options.h"
#include "scenario/scenario_def.h"

namespace sticky::scenario {

RunResult runScenario(const ScenarioDef& def, const RunOptions& opt);

}  // namespace sticky::scenario
