#include "cloth/outline.h"

#include <algorithm>
#include <cmath>

namespace sticky::cloth {

namespace {

using P = std::array<double, 2>;

double segPointDistance(const P& a, const P& b, const P& q) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], uu = ux * ux + uy * uy;
  const double t = uu > 0 ? std::clamp(((q[0] - a[0]) * ux + (q[1] - a[1]) * uy) / uu, 0.0, 1.0) : 0.0;
  return std::hypot(q[0] - a[0] - t * ux, q[1] - a[1] - t * uy);
}

// Douglas-Peucker on pts[lo..hi]: marks the points kept.
void simplify(const std::vector<P>& pts, size_t lo, size_t hi, double eps, std::vector<char>& keep) {
  if (hi <= lo + 1) return;
  double worst = -1;
  size_t at = lo;
  for (size_t k = lo + 1; k < hi; ++k) {
    const double d = segPointDistance(pts[lo], pts[hi], pts[k]);
    if (d > worst) worst = d, at = k;
  }
  if (worst <= eps) return;
  keep[at] = 1;
  simplify(pts, lo, at, eps, keep);
  simplify(pts, at, hi, eps, keep);
}

double orient(const P& a, const P& b, const P& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool properCross(const P& a, const P& b, const P& c, const P& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

}  // namespace

StrokeOutline recognizeOutline(const std::vector<P>& stroke, const OutlineSettings& s) {
  StrokeOutline out;
  if (static_cast<int>(stroke.size()) < s.min_points) {
    out.reason = "too few points for a closed stroke";
    return out;
  }
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const P& p : stroke) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) {
      out.reason = "a stroke point is not finite";
      return out;
    }
    u0 = std::min(u0, p[0]), u1 = std::max(u1, p[0]), v0 = std::min(v0, p[1]), v1 = std::max(v1, p[1]);
  }
  const double size = std::max(u1 - u0, v1 - v0);
  if (u1 - u0 < s.min_side_pad || v1 - v0 < s.min_side_pad) {
    out.reason = "the outline is too small";
    return out;
  }
  if (std::hypot(stroke.back()[0] - stroke.front()[0], stroke.back()[1] - stroke.front()[1]) > s.closure_fraction * size) {
    out.reason = "the stroke is open: its end is far from its start";
    return out;
  }
  // Close the loop, simplify, drop the repeated end point.
  std::vector<P> pts = stroke;
  pts.push_back(stroke.front());
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  // Split at the point farthest from the start, so the closed loop simplifies well.
  size_t far = 0;
  double far_d = -1;
  for (size_t k = 0; k < pts.size(); ++k) {
    const double d = std::hypot(pts[k][0] - pts[0][0], pts[k][1] - pts[0][1]);
    if (d > far_d) far_d = d, far = k;
  }
  keep[far] = 1;
  const double eps = s.simplify_fraction * size;
  simplify(pts, 0, far, eps, keep);
  simplify(pts, far, pts.size() - 1, eps, keep);
  for (size_t k = 0; k + 1 < pts.size(); ++k)
    if (keep[k]) out.polygon.push_back(pts[k]);
  if (out.polygon.size() < 3) {
    out.polygon.clear();
    out.reason = "the outline has no area";
    return out;
  }
  // Simple: no two non-adjacent edges cross.
  const size_t n = out.polygon.size();
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 2; b < n; ++b) {
      if (a == 0 && b == n - 1) continue;  // adjacent through the closing edge
      if (properCross(out.polygon[a], out.polygon[(a + 1) % n], out.polygon[b], out.polygon[(b + 1) % n])) {
        out.polygon.clear();
        out.reason = "the outline crosses itself";
        return out;
      }
    }
  // Counter-clockwise in the world's sense (u right, -v up).
  double area2 = 0;
  for (size_t k = 0; k < n; ++k) {
    const P& p = out.polygon[k];
    const P& q = out.polygon[(k + 1) % n];
    area2 += p[0] * (-q[1]) - q[0] * (-p[1]);
  }
  if (std::fabs(area2) < 1e-12) {
    out.polygon.clear();
    out.reason = "the outline has no area";
    return out;
  }
  if (area2 < 0) std::reverse(out.polygon.begin(), out.polygon.end());
  out.ok = true;
  return out;
}

}  // namespace sticky::cloth
