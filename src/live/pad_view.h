// Where the pad lies in the picture: the homography from pad (u, v) to window pixels
// of a region as the renderer's camera draws it, and its inverse, so a mouse click
// lands on the pad point drawn under the cursor.
#pragma once

#include <array>

#include "render/scene_renderer.h"
#include "touch/region.h"

namespace sticky::live {

class PadView {
 public:
  // From the projections of the region's four pad corners with the camera of the
  // renderer's last render. False (and the view unchanged) if a corner is behind
  // the camera or the corners are degenerate. px_scale: window pixels per rendered
  // pixel (2 when the picture is drawn at half size and scaled up).
  bool update(const render::SceneRenderer& r, const touch::Region& region, double px_scale = 1);
  // From the pixels of pad corners (0,0), (1,0), (1,1), (0,1) (as corners() gives).
  bool fromCorners(const std::array<std::array<double, 2>, 4>& px);
  bool valid() const { return valid_; }
  // Window pixel (x right, y down) -> pad point; may fall outside [0, 1]^2.
  std::array<double, 2> toPad(double x_px, double y_px) const;
  // Pad point -> window pixel.
  std::array<double, 2> toPixel(double u, double v) const;
  // Pixels of pad corners (0,0), (1,0), (1,1), (0,1).
  const std::array<std::array<double, 2>, 4>& corners() const { return corners_; }

 private:
  bool valid_ = false;
  std::array<double, 9> h_{};      // pad -> pixel, row-major, h_[8] = 1
  std::array<double, 9> h_inv_{};  // pixel -> pad
  std::array<std::array<double, 2>, 4> corners_{};
};

}  // namespace sticky::live
