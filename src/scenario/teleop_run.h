// Runs a teleop scenario: the composed robot scene in a TeleopApp, the scripted
// operator's frames (taken once per 50 Hz control step, the latest one, as a live
// session does), the criteria measured on the MuJoCo state.
#pragma once

#include "scenario/results.h"
#include "scenario/run_options.h"
#include "scenario/scenario_def.h"

namespace sticky::scenario {

RunResult runTeleopScenario(const ScenarioDef& def, const RunOptions& opt);

}  // namespace sticky::scenario
