#include "cloth/creation.h"

#include <algorithm>
#include <cmath>

namespace sticky::cloth {

StrokeRect recognizeRectangle(const std::vector<std::array<double, 2>>& stroke,
                              const CreationSettings& s) {
  StrokeRect r;
  if (static_cast<int>(stroke.size()) < std::max(2, s.min_points)) {
    r.reason = "stroke too short: " + std::to_string(stroke.size()) + " samples, need " +
               std::to_string(std::max(2, s.min_points));
    return r;
  }
  for (const auto& p : stroke)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
      r.reason = "stroke has a non-finite point";
      return r;
    }
  r.u_min = r.u_max = stroke[0][0];
  r.v_min = r.v_max = stroke[0][1];
  for (const auto& p : stroke) {
    r.u_min = std::min(r.u_min, p[0]);
    r.u_max = std::max(r.u_max, p[0]);
    r.v_min = std::min(r.v_min, p[1]);
    r.v_max = std::max(r.v_max, p[1]);
  }
  const double w = r.u_max - r.u_min, h = r.v_max - r.v_min;
  if (w < s.min_side_pad || h < s.min_side_pad) {
    r.reason = "degenerate stroke: box " + std::to_string(w) + " x " + std::to_string(h) +
               " pad units, each side must be at least " + std::to_string(s.min_side_pad);
    return r;
  }
  const double gap = std::hypot(stroke.back()[0] - stroke.front()[0], stroke.back()[1] - stroke.front()[1]);
  if (gap > s.closure_fraction * std::max(w, h)) {
    r.reason = "stroke not closed: start-end gap " + std::to_string(gap) + " exceeds " +
               std::to_string(s.closure_fraction) + " of the stroke's size " +
               std::to_string(std::max(w, h));
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace sticky::cloth
