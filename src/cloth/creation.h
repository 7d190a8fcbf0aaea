// Cloth creation by drawing (§2.2.1, §2.4.2, fig. 2.10): a single continuous stroke
// is tested for closure, then its axis-aligned bounding box becomes a rectangle.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sticky::cloth {

struct CreationSettings {
  // The stroke is closed when |end - start| <= closure_fraction · max(box width, height).
  double closure_fraction = 0.25;
  double min_side_pad = 0.03;  // each side of the box at least this, pad units
  int min_points = 8;          // samples in the stroke
};

struct StrokeRect {
  bool ok = false;
  std::string reason;                // why it was rejected; empty when ok
  double u_min = 0, v_min = 0, u_max = 0, v_max = 0;  // pad units
};

// Recognises an axis-aligned rectangle from a stroke of pad points (u, v).
StrokeRect recognizeRectangle(const std::vector<std::array<double, 2>>& stroke,
                              const CreationSettings& settings = {});

}  // namespace sticky::cloth
