// Reading scenario files. Every problem is a sticky::InputError naming the file,
// line and field: unknown keys, wrong types, impossible values.
#pragma once

#include <optional>
#include <string>

#include "scenario/budgets.h"
#include "scenario/scenario_def.h"

namespace sticky::scenario {

// Reads `path`; `seed` overrides the file's seed (the random values are drawn from
// whichever is used). What the file asks for is checked against `budgets` before
// anything is allocated (budgets.h).
ScenarioDef loadScenario(const std::string& path, std::optional<long> seed = std::nullopt,
                         const Budgets& budgets = {});

}  // namespace sticky::scenario
