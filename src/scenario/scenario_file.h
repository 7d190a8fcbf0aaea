// Reading scenario files. Every problem is a sticky::InputError naming the file,
// line and field: unknown keys, wrong types, impossible values.
#pragma once

#include <optional>
#include <string>

#include "scenario/scenario_def.h"

namespace sticky::scenario {

// Reads `path`; `seed` overrides the file's seed (the random values are drawn from
// whichever is used).
ScenarioDef loadScenario(const std::string& path, std::optional<long> seed = std::nullopt);

}  // namespace sticky::scenario
