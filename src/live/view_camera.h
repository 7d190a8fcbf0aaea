// The window's own view of the scene, as MuJoCo's viewer moves it: right-button drag
// orbits (azimuth, elevation), Shift + right drag or middle drag pans the lookat in
// the view plane, the wheel zooms. Kept as an offset from the scene's camera, so the
// scene's camera keys (recorded and replayed) still turn the view, and a reset (the
// identity offset) returns to the scene's camera. The view never reaches the scene:
// it is not recorded and the touch plane does not follow it (the pad mapping does:
// the window maps clicks through the picture as drawn).
#pragma once

#include "render/scene_renderer.h"

namespace sticky::live {

struct ViewOffset {
  double azimuth_deg = 0;            // added to the scene camera's
  double elevation_deg = 0;          // added, the sum kept within -90..90
  double zoom = 1;                   // distance multiplier
  render::Vec3 lookat{0, 0, 0};      // added to the scene camera's lookat, m, world
  bool identity() const { return azimuth_deg == 0 && elevation_deg == 0 && zoom == 1 && lookat == render::Vec3{0, 0, 0}; }
};

// The scene camera moved by the offset.
render::CameraDef applyView(const render::CameraDef& scene, const ViewOffset& v);

// Mouse drags on the view. Pixel deltas are scaled by the window height, as MuJoCo's
// simulate does: a drag over the full height orbits 180 degrees, and pans by the
// height of the view at the lookat (vertical field of view fovy_deg).
class ViewDrag {
 public:
  enum class Mode { None, Orbit, Pan };
  explicit ViewDrag(double fovy_deg = 45) : fovy_deg_(fovy_deg) {}
  // A right or middle press starts a drag (true); any other button is not ours.
  bool press(int button, bool shift, double x, double y);
  // Cursor moved: updates `v` during a drag (true if it changed); scene is the scene
  // camera now, height_px the window's height.
  bool move(double x, double y, double height_px, const render::CameraDef& scene, ViewOffset& v);
  // Button released: ends the drag; true if it was a click (the cursor moved less
  // than kClickPx since the press), which the caller may give its click meaning.
  bool release(int button, double x, double y);
  Mode mode() const { return mode_; }
  static constexpr double kClickPx = 4;

 private:
  Mode mode_ = Mode::None;
  int button_ = -1;
  double x0_ = 0, y0_ = 0, last_x_ = 0, last_y_ = 0;
  double fovy_deg_;
};

// One wheel step of `steps` (+ = away from the user: closer).
void zoomView(ViewOffset& v, double steps);

}  // namespace sticky::live
