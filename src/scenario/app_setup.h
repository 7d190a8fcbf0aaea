// Builds an application from a scenario's scene: the cloth app with the scene's
// cloths and shapes, or the teleop settings for its robot scene. Shared by the
// scenario runners and live sessions (which take a scene from a scenario file).
#pragma once

#include <memory>

#include "cloth/cloth_app.h"
#include "scenario/scenario_def.h"
#include "teleop/teleop_app.h"

namespace sticky::scenario {

// A ClothApp holding the scene's cloths (oldest first) and shapes as colliders, the
// capture region from the scene if given. Throws std::runtime_error naming the file
// if a cloth cannot be made.
std::unique_ptr<cloth::ClothApp> makeClothApp(const ScenarioDef& def);

// The touch plane that follows the camera (scene touch_plane: camera; thesis ch. 4):
// `region`'s half sizes on the plane through camera.lookat facing the camera, pad
// x/y along the camera's right/up (touch::viewPlaneAxes). Why this plane: the pad
// then acts as the screen (a drag moves the held cloth across the picture as the
// finger moves, the region is drawn centred and square-on), it is defined for any
// camera, and facing a tilted surface square-on (elevation = -(90° - slope)) puts the
// plane in the surface, with lifting along its normal, towards the camera.
touch::Region cameraTouchRegion(const touch::Region& region, const render::CameraDef& camera);

// Teleop settings for the scene: robot, table, objects (not at home), the control
// region from the scene if given.
teleop::TeleopSettings teleopSettings(const ScenarioDef& def);

}  // namespace sticky::scenario
