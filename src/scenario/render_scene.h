// MJCF for drawing a scene that has no MuJoCo simulation of its own (the cloth
// application): a floor, the scene shapes as static geoms, lights. The cloth itself
// is drawn as a mesh by the renderer.
#pragma once

#include <string>

#include "scenario/scenario_def.h"

namespace sticky::scenario {

std::string clothRenderXml(const SceneDef& scene);

}  // namespace sticky::scenario
