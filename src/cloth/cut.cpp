#include "cloth/cut.h"

#include <algorithm>
#include <cmath>

#include "cloth/tear.h"
#include "cloth/topology_edit.h"

namespace sticky::cloth {

namespace {

using P2 = std::array<double, 2>;

// Distance from q to segment [a, b] in the plane, and the signed side of q w.r.t. the
// segment's line (> 0 left of a -> b).
double segDistance(const P2& a, const P2& b, const P2& q, double& side) {
  const double ux = b[0] - a[0], uy = b[1] - a[1];
  const double uu = ux * ux + uy * uy;
  const double t = uu > 0 ? std::clamp(((q[0] - a[0]) * ux + (q[1] - a[1]) * uy) / uu, 0.0, 1.0) : 0.0;
  side = ux * (q[1] - a[1]) - uy * (q[0] - a[0]);
  return std::hypot(q[0] - a[0] - t * ux, q[1] - a[1] - t * uy);
}

// Nearest segment of the path to q: its index and distance (and q's side of it).
int nearestSegment(const std::vector<P2>& path, const P2& q, double& dist, double& side) {
  int best = -1;
  dist = INFINITY;
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    if (path[s] == path[s + 1]) continue;
    double sd = 0;
    const double d = segDistance(path[s], path[s + 1], q, sd);
    if (d < dist) {
      dist = d;
      side = sd;
      best = static_cast<int>(s);
    }
  }
  return best;
}

double orient(const P2& a, const P2& b, const P2& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Proper crossing of segments [a, b] and [c, d] (touching ends do not count).
bool segmentsCross(const P2& a, const P2& b, const P2& c, const P2& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0;
}

const char* refusePath(const std::vector<P2>& path) {
  if (path.size() < 2) return "a swipe needs at least two points";
  double len = 0;
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    if (!std::isfinite(path[s][0]) || !std::isfinite(path[s][1])) return "a swipe point is not finite";
    len += std::hypot(path[s + 1][0] - path[s][0], path[s + 1][1] - path[s][1]);
  }
  if (!(len > 0) || !std::isfinite(len)) return "the swipe has zero length";
  return nullptr;
}

P2 xy(const ClothWorld& w, int i) { return {w.state.x[3 * i], w.state.x[3 * i + 1]}; }

}  // namespace

EditReport cutAlongPath(ClothWorld& world, const std::vector<P2>& path) {
  EditReport r;
  if (const char* why = refusePath(path)) {
    r.reason = why;
    return r;
  }
  const ClothModel& m = world.model;
  // Longest stretch or shear rest length at each particle: how near the path a
  // particle must be for a triangle of it to straddle the path.
  std::vector<float> reach(static_cast<size_t>(m.particles()), 0.0f);
  for (int c = 0; c < m.constraints(); ++c) {
    if (!world.state.alive[c] || m.type[c] == static_cast<std::uint8_t>(ConstraintType::Bend)) continue;
    reach[static_cast<size_t>(m.ci[c])] = std::max(reach[static_cast<size_t>(m.ci[c])], m.rest[c]);
    reach[static_cast<size_t>(m.cj[c])] = std::max(reach[static_cast<size_t>(m.cj[c])], m.rest[c]);
  }
  const int n0 = m.particles();  // copies made below are not candidates themselves
  for (int i = 0; i < n0; ++i) {
    double d = 0, side = 0;
    const int s = nearestSegment(path, xy(world, i), d, side);
    if (s < 0 || !(d < reach[static_cast<size_t>(i)])) continue;
    const P2& a = path[static_cast<size_t>(s)];
    const P2& b = path[static_cast<size_t>(s) + 1];
    const std::array<float, 3> point{static_cast<float>(a[0]), static_cast<float>(a[1]), 0.0f};
    const std::array<float, 3> normal{static_cast<float>(-(b[1] - a[1])), static_cast<float>(b[0] - a[0]), 0.0f};
    if (splitParticle(world, i, point, normal).particle >= 0) ++r.particles;
  }
  // Constraints that are no triangle's edge (bends, second shear diagonals) and still
  // cross the swipe would sew the two sides together: they go, as in a tear.
  std::vector<char> edge(static_cast<size_t>(m.constraints()), 0);
  for (std::int32_t e : m.tri_edges) edge[static_cast<size_t>(e)] = 1;
  for (int c = 0; c < m.constraints() && r.particles > 0; ++c) {
    if (!world.state.alive[c] || edge[static_cast<size_t>(c)]) continue;
    const P2 a = xy(world, m.ci[c]), b = xy(world, m.cj[c]);
    for (size_t k = 0; k + 1 < path.size(); ++k)
      if (segmentsCross(a, b, path[k], path[k + 1])) {
        removeConstraint(world.state, c);
        break;
      }
  }
  r.ok = r.particles > 0;
  if (!r.ok) r.reason = "the swipe crossed no cloth that could be cut";
  return r;
}

EditReport stitchAlongPath(ClothWorld& world, const std::vector<P2>& path, double reach_m) {
  EditReport r;
  if (const char* why = refusePath(path)) {
    r.reason = why;
    return r;
  }
  const std::vector<char> boundary = boundaryParticles(world);
  std::vector<int> left, right;
  for (int i = 0; i < world.model.particles(); ++i) {
    if (!boundary[static_cast<size_t>(i)]) continue;
    double d = 0, side = 0;
    if (nearestSegment(path, xy(world, i), d, side) < 0 || !(d <= reach_m)) continue;
    (side > 0 ? left : right).push_back(i);
  }
  // Already linked pairs (any alive constraint) are not stitched again.
  auto linked = [&](int a, int b) {
    const ClothModel& m = world.model;
    for (int c = 0; c < m.constraints(); ++c)
      if (world.state.alive[c] && ((m.ci[c] == a && m.cj[c] == b) || (m.ci[c] == b && m.cj[c] == a))) return true;
    return false;
  };
  auto stitchFrom = [&](const std::vector<int>& from, const std::vector<int>& to) {
    for (int a : from) {
      int best = -1;
      double best_d = 2 * reach_m;
      for (int b : to) {
        const P2 pa = xy(world, a), pb = xy(world, b);
        const double d = std::hypot(pa[0] - pb[0], pa[1] - pb[1]);
        if (d <= best_d) {
          best_d = d;
          best = b;
        }
      }
      if (best < 0 || linked(a, best)) continue;
      addLinkConstraint(world, a, best, 0.0f, ConstraintType::Stretch, 1.0f);
      ++r.particles;
    }
  };
  stitchFrom(left, right);
  stitchFrom(right, left);
  r.ok = r.particles > 0;
  if (!r.ok) r.reason = "no cloth edges on both sides of the swipe";
  return r;
}

}  // namespace sticky::cloth
