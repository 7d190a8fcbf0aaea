// --save-scene: the composed MJCF a user opens in `mujoco-simulate`, posed and
// framed as the run starts.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

#include "render/scene_renderer.h"

namespace sticky::scenario {

// Adds to the MJCF text `xml`, before its closing </mujoco>: a <keyframe> "start"
// with d's qpos and ctrl (the run's start pose; simulate's "Load key" restores it), and the
// scenario's camera as MuJoCo's free camera (<statistic center extent>, where the
// free camera looks from 1.5 extents away, and <visual><global azimuth elevation>).
// `m` is the model the xml compiles to (qpos in its order).
std::string withStartPoseAndCamera(const std::string& xml, const mjModel* m, const mjData* d,
                                   const render::CameraDef& camera);
// The same camera block for an MJCF without a simulated state (the cloth backdrop).
std::string withCamera(const std::string& xml, const render::CameraDef& camera);

}  // namespace sticky::scenario
