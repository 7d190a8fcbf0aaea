#include "scenario/cloth_measures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cloth/colliders.h"
#include "cloth/measures.h"

namespace sticky::scenario {

namespace {


// Angle (rad) of cloth c's middle row, from its first to its last particle, in xy.
double rowAngle(const cloth::ClothWorld& w, int c) {
  const cloth::ClothInfo& ci = w.cloths[static_cast<size_t>(c)];
  if (ci.cols < 2 || ci.rows < 1 || ci.cols * ci.rows != ci.n_particles) return 0;  // not a grid
  const int r = ci.rows / 2;
  const int a = ci.first_particle + r * ci.cols, b = a + ci.cols - 1;
  const auto& x = w.state.x;
  return std::atan2(x[3 * b + 1] - x[3 * a + 1], x[3 * b] - x[3 * a]);
}

double wrapPi(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a <= -M_PI) a += 2 * M_PI;
  return a;
}


}  // namespace

std::array<double, 4> clothPose(const cloth::ClothWorld& w, int c) {
  if (c < 0 || c >= static_cast<int>(w.cloths.size()) || w.cloths[static_cast<size_t>(c)].n_particles <= 0)
    return {std::nan(""), std::nan(""), std::nan(""), std::nan("")};
  const auto p = cloth::centroid(w.model, w.state, {c});
  return {p[0], p[1], p[2], rowAngle(w, c)};
}

double clothMeasure(const Criterion& k, const cloth::ClothWorld& w, const ClothBaseline& base,
                    const ClothCounters& counters) {
  const int c = k.cloth;
  const cloth::Selection sel{c};
  const bool one = c >= 0 && c < static_cast<int>(w.cloths.size());
  if (c >= static_cast<int>(w.cloths.size()) && k.measure != "cloth_count" && k.measure != "creations_rejected" &&
      k.measure != "edits_refused")
    return std::nan("");
  const int cc = one ? c : 0;
  // Cloth cc exists now / existed at the start (a cloth drawn since has no baseline;
  // a create-mode scene may start with none): the measures of one cloth, and those
  // against the start, are NaN without them.
  const bool cc_now = static_cast<size_t>(cc) < w.cloths.size();
  const bool cc_start = static_cast<size_t>(cc) < base.centroid.size();
  static const char* const kOfOneCloth[] = {"rotation_deg", "fold_fraction", "layer_gap", "layer_rank", "min_corner_height"};
  static const char* const kAgainstStart[] = {"centroid_error", "rotation_deg", "height_variance_ratio", "centroid_shift"};
  for (const char* n : kOfOneCloth)
    if (!cc_now && k.measure == n) return std::nan("");
  for (const char* n : kAgainstStart)
    if (!cc_start && k.measure == n) return std::nan("");
  auto particles = [&](auto&& fn) {  // fn(index) over the selection
    for (size_t i = 0; i < w.model.cloth_of.size(); ++i)
      if (c < 0 || w.model.cloth_of[i] == c) fn(i);
  };
  const std::string& m = k.measure;
  if (m == "footprint_ratio") {
    // Relative to the cloth's own rest footprint (its grid at the start).
    double a0 = 0;
    for (size_t i = 0; i < w.cloths.size(); ++i) {
      if (c >= 0 && static_cast<int>(i) != c) continue;
      const auto& ci = w.cloths[i];
      a0 += ci.cols * ci.rows == ci.n_particles && ci.cols > 0 ? (ci.cols - 1) * ci.spacing_u_m * (ci.rows - 1) * ci.spacing_v_m
                                                               : ci.rest_area_m2;  // a mesh cloth
    }
    return a0 > 0 ? cloth::footprintArea(w.model, w.state, sel) / a0 : std::nan("");
  }
  if (m == "centroid_error") {
    const auto now = cloth::centroid(w.model, w.state, sel);
    const auto& b0 = base.centroid[static_cast<size_t>(cc)];
    const double gx = k.goal[0], gy = k.goal[1];
    const double g = std::hypot(gx, gy);
    const double e = std::hypot(now[0] - b0[0] - gx, now[1] - b0[1] - gy);
    return g > 0 ? e / g : e;
  }
  if (m == "rotation_deg") return wrapPi(rowAngle(w, cc) - base.row_angle[static_cast<size_t>(cc)]) * 180 / M_PI;
  if (m == "pieces") return static_cast<double>(cloth::pieceSizes(w.model, w.state, sel).size());
  if (m == "smallest_piece_fraction") {
    const auto sizes = cloth::pieceSizes(w.model, w.state, sel);
    int total = 0;
    for (int s : sizes) total += s;
    if (sizes.size() < 2 || total == 0) return 0.0;
    return static_cast<double>(sizes[1]) / total;  // the second largest: both halves big
  }
  if (m == "fold_fraction") {
    // Half A = the columns left of the middle of cloth cc, half B the rest: the
    // fraction of A's particles that now lie over B (inside B's xy bounding box).
    // The cloth has no self-collision (thesis §2.4.3), so "over" is judged in xy.
    const cloth::ClothInfo& ci = w.cloths[static_cast<size_t>(cc)];
    double bx0 = 1e300, bx1 = -1e300, by0 = 1e300, by1 = -1e300;
    for (int r = 0; r < ci.rows; ++r)
      for (int col = ci.cols / 2; col < ci.cols; ++col) {
        const size_t i = static_cast<size_t>(ci.first_particle + r * ci.cols + col);
        bx0 = std::min(bx0, double(w.state.x[3 * i])), bx1 = std::max(bx1, double(w.state.x[3 * i]));
        by0 = std::min(by0, double(w.state.x[3 * i + 1])), by1 = std::max(by1, double(w.state.x[3 * i + 1]));
      }
    int n = 0, over = 0;
    for (int r = 0; r < ci.rows; ++r)
      for (int col = 0; col < ci.cols / 2; ++col) {
        const size_t i = static_cast<size_t>(ci.first_particle + r * ci.cols + col);
        ++n;
        const double x = w.state.x[3 * i], y = w.state.x[3 * i + 1];
        if (x >= bx0 && x <= bx1 && y >= by0 && y <= by1) ++over;
      }
    return n ? static_cast<double>(over) / n : 0.0;
  }
  if (m == "layer_gap") {
    // Median height of cloth cc's particles over what lies beneath them (layerGap),
    // pairs found within half its grid spacing in xy.
    const cloth::ClothInfo& ci = w.cloths[static_cast<size_t>(cc)];
    const double spacing = std::min(ci.spacing_u_m, ci.spacing_v_m);
    return cloth::layerGap(w.model, w.state, spacing > 0 ? spacing / 2 : 0.005, sel);
  }
  if (m == "layer_rank") {
    // 0 = bottom: how many cloths lie under cloth cc in the layer order.
    int below = 0;
    for (const auto& ci : w.cloths) below += ci.layer < w.cloths[static_cast<size_t>(cc)].layer ? 1 : 0;
    return below;
  }
  if (m == "max_height") {
    double z = -1e300;
    particles([&](size_t i) { z = std::max(z, static_cast<double>(w.state.x[3 * i + 2])); });
    return z;
  }
  if (m == "min_corner_height") {
    const cloth::ClothInfo& ci = w.cloths[static_cast<size_t>(cc)];
    if (ci.cols < 2 || ci.cols * ci.rows != ci.n_particles) return std::nan("");  // a mesh cloth has no corners
    const int corners[4] = {0, ci.cols - 1, (ci.rows - 1) * ci.cols, ci.rows * ci.cols - 1};
    double z = 1e300;
    for (int k2 : corners) z = std::min(z, static_cast<double>(w.state.x[3 * static_cast<size_t>(ci.first_particle + k2) + 2]));
    return z;
  }
  if (m == "particles_inside") {
    int inside = 0;
    particles([&](size_t i) {
      for (const auto& col : w.colliders) {
        std::array<float, 3> p{w.state.x[3 * i], w.state.x[3 * i + 1], w.state.x[3 * i + 2]}, n{};
        // Deeper than 1 mm below the surface counts as inside (the resting offset is 2 mm out).
        if (cloth::projectOut(col, -0.001f, p, n)) {
          ++inside;
          break;
        }
      }
    });
    return inside;
  }
  if (m == "cloth_count") return static_cast<double>(w.cloths.size());
  if (m == "creations_rejected") return counters.creations_rejected;
  if (m == "edits_refused") return counters.edits_refused;
  if (m == "height_variance_ratio") {
    // Variance of cloth cc's particle heights now over at the start (wrinkles).
    const double v0 = base.height_var[static_cast<size_t>(cc)];
    return v0 > 0 ? cloth::heightVariance(w.model, w.state, {cc}) / v0 : std::nan("");
  }
  if (m == "cloth_area") return cloth::triangleArea(w.model, w.state, sel);
  if (m == "area_ratio") {
    // Visible triangle area now over the same cloths' at the start (cloths added
    // since have no baseline and are left out).
    double a0 = 0, a1 = 0;
    for (size_t i = 0; i < base.tri_area.size(); ++i) {
      if (c >= 0 && static_cast<int>(i) != c) continue;
      a0 += base.tri_area[i];
      a1 += cloth::triangleArea(w.model, w.state, {static_cast<int>(i)});
    }
    return a0 > 0 ? a1 / a0 : std::nan("");
  }
  if (m == "centroid_separation") {
    if (w.cloths.size() < 2) return std::nan("");
    const auto a = cloth::centroid(w.model, w.state, {0});
    const auto b = cloth::centroid(w.model, w.state, {1});
    return std::hypot(a[0] - b[0], a[1] - b[1]);
  }
  if (m == "centroid_shift") {  // displacement since the start along a unit direction
    const auto now = cloth::centroid(w.model, w.state, sel);
    const auto& b0 = base.centroid[static_cast<size_t>(cc)];
    return (now[0] - b0[0]) * k.along[0] + (now[1] - b0[1]) * k.along[1] + (now[2] - b0[2]) * k.along[2];
  }
  if (m == "centroid_x" || m == "centroid_y" || m == "centroid_z") {
    const auto now = cloth::centroid(w.model, w.state, sel);
    return now[m == "centroid_x" ? 0 : (m == "centroid_y" ? 1 : 2)];
  }
  if (m == "max_stretch") return cloth::stretchStats(w.model, w.state, cloth::ConstraintType::Stretch, sel).max;
  throw std::logic_error("clothMeasure: '" + m + "' is not a cloth measure (measure_registry.cpp)");
}


ClothBaseline clothBaseline(const cloth::ClothWorld& w) {
  ClothBaseline b;
  for (size_t c = 0; c < w.cloths.size(); ++c) {
    b.centroid.push_back(cloth::centroid(w.model, w.state, {static_cast<int>(c)}));
    b.row_angle.push_back(rowAngle(w, static_cast<int>(c)));
    b.tri_area.push_back(cloth::triangleArea(w.model, w.state, {static_cast<int>(c)}));
    b.height_var.push_back(cloth::heightVariance(w.model, w.state, {static_cast<int>(c)}));
  }
  return b;
}

}  // namespace sticky::scenario
