// What a cloth or teleop scene draws over MuJoCo's scene: shared by the scenario
// runners' videos and the live window, so both show the same thing.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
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

class Towel;

// A status block: (name, value) lines, drawn as two columns at the frame's top left.
using StatusLines = std::vector<std::pair<std::string, std::string>>;

// Sets ov's text columns to `lines` (names left, values right), replacing its text.
void setOverlayText(render::Overlay& ov, const StatusLines& lines);

// The cloth app's status as the live window, replay videos and `run` videos show it:
// time, mode, lift / top-only, finger radius, the tear threshold (app.tearScale() times
// the scene's: the live window's hot-keys change it; 1 elsewhere), create outline,
// contact shape, tearing, repulsion, the last swipe's refusal, touches of `latest` / fingers,
// cloths / pins.
StatusLines clothStatus(const cloth::ClothApp& app, const touch::TouchFrame& latest);

// The teleop app's status, shown the same three ways: time, IK error, touches of
// `latest` / active fingers, stalled, region z, tilt and, with a towel, what it holds.
StatusLines teleopStatus(const teleop::TeleopApp& app, const touch::TouchFrame& latest, const Towel* towel);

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
// teleopStatus's text block (without a towel's line: add it with setOverlayText).
render::Overlay teleopOverlay(const teleop::TeleopApp& app, const touch::TouchFrame& frame);

}  // namespace sticky::scenario
