// Resource budgets of a scenario run (docs/budgets.md): what one file may ask for,
// checked while the file is read, before anything is allocated. Every limit has an
// override flag of `run` and `sweep` (--max-particles N ..., app/budget_options.h).
#pragma once

#include <cstddef>

#include "touch/io/yaml_limits.h"

namespace sticky::scenario {

struct Budgets {
  long max_particles = 300000;      // all cloths and the towel together (~100 MB of solver state)
  long max_cloths = 64;             // cloths in scene.cloths (also bounds criterion cloth indices)
  double max_time_limit_s = 3600;   // time_limit, simulated seconds
  long max_steps = 10000;           // operator steps (a pinch counts as its down and its move)
  long max_track_samples = 2000000; // samples of a raw track: rate_hz x its length (tilt settling included)
  yamlread::YamlLimits yaml;        // file size, nesting depth, nodes with aliases expanded
};

}  // namespace sticky::scenario
