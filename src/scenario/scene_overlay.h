// What a cloth or teleop scene draws over MuJoCo's scene: shared by the scenario
// runners' videos and the live window, so both show the same thing.
#pragma once

#include <cstdint>
#include <vector>

#include "render/overlay.h"
#include "touch/touch_frame.h"

namespace sticky::cloth {
class ClothApp;
}
namespace sticky::teleop {
class TeleopApp;
}

namespace sticky::scenario {

// The app's visible triangles split by cloth: tris[c] holds cloth c's (3t_c) vertex
// indices. Reuses tris' storage.
void visibleTrianglesByCloth(const cloth::ClothApp& app, std::vector<std::vector<std::int32_t>>& tris);

// Fingers (disks), pins (red markers), the capture region, one mesh per cloth (tris
// from visibleTrianglesByCloth; must outlive the render) and every touch of `frame`
// (the latest the app ingested) as a small white dot at its pad point on the region
// plane: under its finger's disk while the finger is on the plane, apart from it once
// the finger is lifted (a pinch, the lift hot-key). The live window, replay videos
// and `run` videos all draw this.
render::Overlay clothOverlay(const cloth::ClothApp& app, const std::vector<std::vector<std::int32_t>>& tris,
                             const touch::TouchFrame& frame);

// The control region, the touches of `frame` on it, the active fingertip targets and
// a text block with time, IK error, active fingers and stall state.
render::Overlay teleopOverlay(const teleop::TeleopApp& app, const touch::TouchFrame& frame);

}  // namespace sticky::scenario
