// What a scenario video shows besides the scene: the scenario's name while it runs
// and, over the final state, the verdict with each criterion's value and limit.
#pragma once

#include <string>
#include <vector>

#include "render/overlay.h"
#include "scenario/results.h"

namespace sticky::scenario {

// Seconds of closing frames that hold the final state under the verdict.
constexpr double kVerdictHoldS = 2.0;

// `ov` with the scenario's name as the first line of its text blocks.
render::Overlay withName(render::Overlay ov, const std::string& name);
// `ov` with its text replaced by the verdict: "PASS name" (or FAIL), then one line
// per criterion: its name, and "value <= limit" (>=, or "in [min, max]") with ok or
// FAIL.
render::Overlay withVerdict(render::Overlay ov, const std::string& name, const std::vector<CriterionResult>& criteria);

}  // namespace sticky::scenario
