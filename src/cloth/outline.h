// Arbitrarily shaped cloth (thesis ch. 4: "support for both gesture recognition and
// modeling of arbitrarily-shaped cloth"): a single closed stroke of any outline is
// simplified to a simple polygon, or refused with a reason. Meshing it is
// outline_mesh.h; building the cloth is mesh_cloth.h.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sticky::cloth {

struct OutlineSettings {
  // Closed when |end - start| <= closure_fraction · max(box width, height) (as for
  // rectangles, §2.4.2).
  double closure_fraction = 0.25;
  double min_side_pad = 0.03;     // the stroke's box at least this wide and high, pad units
  int min_points = 8;             // samples in the stroke
  // Douglas-Peucker tolerance, as a fraction of max(box width, height): the outline
  // keeps every corner deeper than this.
  double simplify_fraction = 0.02;
};

struct StrokeOutline {
  bool ok = false;
  std::string reason;                          // why it was refused; empty when ok
  std::vector<std::array<double, 2>> polygon;  // pad points, counter-clockwise in (u, -v), no repeat
};

// Closure, size, simplification, then simplicity: an outline whose simplified polygon
// crosses itself is refused.
StrokeOutline recognizeOutline(const std::vector<std::array<double, 2>>& stroke, const OutlineSettings& s = {});

}  // namespace sticky::cloth
