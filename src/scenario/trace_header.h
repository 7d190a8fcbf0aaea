// The first line of a trace (--trace): what the lines after it hold. Every other
// line is one step and starts with its time "t".
//   {"header": "sticky trace", "app": "teleop"|"cloth", "scenario": name, "file": path,
//    "seed": N, "qpos": [joint names, one per qpos entry] (teleop),
//    "measures": [criterion names, the keys of each line] (cloth),
//    "sticky_version": str, "sticky_commit": str}
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "scenario/scenario_def.h"

namespace sticky::scenario {

// Names of m's qpos entries in order: a hinge or slide joint by its name, a free
// joint as name:x, :y, :z, :qw, :qx, :qy, :qz, a ball joint as name:qw ... :qz;
// unnamed joints as joint<index>.
std::vector<std::string> qposNames(const mjModel* m);
// The header line for a teleop trace (m: the scene the trace's qpos belong to) or,
// with m null, a cloth trace.
std::string traceHeader(const ScenarioDef& def, const mjModel* m);

}  // namespace sticky::scenario
