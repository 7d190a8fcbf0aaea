// The IK's broadphase (ik_broadphase.h): a Verlet list of the shape pairs.
#include "teleop/ik_broadphase.h"

#include <algorithm>
#include <cmath>

namespace sticky::teleop {

namespace {

// Covers the rounding of the gaps (a few operations on metre-sized numbers, ~1e-15) and
// ikNearPairs' own cull slack (1e-9): a pair left out is dropped there with room to spare.
constexpr double kBroadTol_m = 1e-8;

// Whether the list still holds every pair within reach_m: no plane has turned, and no
// two shapes together have moved kBroadSkin_m - kBroadTol_m since the build.
bool listHolds(const IkModel& k, const IkData& d, double reach_m) {
  const IkData::Broadphase& B = d.broad;
  if (!B.built || reach_m > B.reach_m) return false;
  double m1 = 0, m2 = 0;  // the two largest squared displacements
  for (size_t i = 0; i < k.prox.size(); ++i) {
    if (k.prox[i].kind == ProxGeom::kPlane && d.prox_rot[i].col(2) != B.plane_n[i]) return false;
    const double m = (d.prox_pos[i] - B.at[i]).squaredNorm();
    if (!std::isfinite(m)) return false;  // a NaN pose: rebuild (and keep its pairs)
    if (m > m2) {
      m2 = std::min(m, m1);
      m1 = std::max(m, m1);
    }
  }
  return std::sqrt(m1) + std::sqrt(m2) + kBroadTol_m < kBroadSkin_m;
}

// Every pair whose bounding-sphere gap at the current poses is within reach_m +
// kBroadSkin_m (with kBroadTol_m to spare: a pair left out is above it).
void rebuild(const IkModel& k, IkData& d, double reach_m) {
  IkData::Broadphase& B = d.broad;
  B.pairs.clear();  // within the capacity reserved by makeIkData
  const double grow = reach_m + kBroadSkin_m + kBroadTol_m;
  for (size_t p = 0; p < k.prox_pairs.size(); ++p) {
    const ProxPair& pr = k.prox_pairs[p];
    const size_t a = static_cast<size_t>(pr.a), b = static_cast<size_t>(pr.b);
    const Eigen::Vector3d ab = d.prox_pos[a] - d.prox_pos[b];
    const double r = grow + k.pair_bound[p];
    // Written as "not beyond", so a pair with a NaN pose is kept, as the loop over every
    // pair would keep it.
    const bool keep = k.prox[b].kind == ProxGeom::kPlane ? !(d.prox_rot[b].col(2).dot(ab) > r)
                                                         : !(r < 0 || ab.squaredNorm() > r * r);
    if (keep) B.pairs.push_back(static_cast<int>(p));
  }
  for (size_t i = 0; i < k.prox.size(); ++i) {
    B.at[i] = d.prox_pos[i];
    B.plane_n[i] = d.prox_rot[i].col(2);
  }
  B.reach_m = reach_m;
  B.built = true;
  ++B.builds;
}

}  // namespace

const std::vector<int>& ikBroadPairs(const IkModel& k, IkData& d, double reach_m) {
  IkData::Broadphase& B = d.broad;
  B.want_m = std::max(B.want_m, reach_m);
  if (!listHolds(k, d, reach_m)) {
    // At the largest reach asked since the last build: the solver asks for the
    // activation distance and the prefilter's margin in turn, one list serves both.
    rebuild(k, d, B.want_m);
    B.want_m = reach_m;
  }
  return B.pairs;
}

}  // namespace sticky::teleop
