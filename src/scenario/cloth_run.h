// Runs a cloth scenario: the scene's cloths and shapes in a ClothApp, the scripted
// operator's frames through ClothApp::ingest, the criteria measured on the world.
#pragma once

#include "scenario/results.h"
#include "scenario/run_options.h"
#include "scenario/scenario_def.h"

namespace sticky::scenario {

RunResult runClothScenario(const ScenarioDef& def, const RunOptions& opt);

}  // namespace sticky::scenario
