// The IK's collision world: the §3.4 check on MuJoCo's scratch data, the conservative
// prefilter that skips it, and the near pairs that feed the avoidance task.
#include <algorithm>
#include <array>
#include <cmath>

#include "teleop/ik.h"
#include "teleop/ik_broadphase.h"
#include "teleop/ik_geometry.h"

namespace sticky::teleop {

namespace {

// World poses of every IK shape at the last ikForward: shapes on IK nodes from the own
// tree, the rest (known world, pedestal, torso) from the scratch data.
void shapePoses(const IkModel& k, IkData& d) {
  const mjData* s = d.scratch.get();
  for (size_t i = 0; i < k.prox.size(); ++i) {
    const ProxGeom& g = k.prox[i];
    if (g.node >= 0) {
      const size_t n = static_cast<size_t>(g.node);
      d.prox_pos[i] = d.p[n] + d.R[n] * g.pos_local;
      d.prox_rot[i] = d.R[n] * g.rot_local;
    } else {
      d.prox_pos[i] = Eigen::Vector3d(s->geom_xpos + 3 * g.geom);
      d.prox_rot[i] = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s->geom_xmat + 9 * g.geom);
    }
  }
}

}  // namespace

void ikSyncWorld(const IkModel& k, IkData& d, const mjData* live) {
  const mjModel* m = k.m;
  mjData* s = d.scratch.get();
  for (int j = 0; j < m->njnt; ++j) {
    if (k.view.body_is_robot[static_cast<size_t>(m->jnt_bodyid[j])]) continue;
    const int adr = m->jnt_qposadr[j];
    const int nq = m->jnt_type[j] == mjJNT_FREE ? 7 : (m->jnt_type[j] == mjJNT_BALL ? 4 : 1);
    for (int i = 0; i < nq; ++i) s->qpos[adr + i] = live->qpos[adr + i];
  }
  mj_kinematics(k.check_model.get(), s);  // world geom poses for the prefilter and pairs
}

int ikForbiddenContacts(const IkModel& k, IkData& d, const double* vars, std::vector<IkData::Contact>& out) {
  const mjModel* m = k.check_model.get();
  mjData* s = d.scratch.get();
  varsToQpos(k.view, vars, s->qpos);
  mj_kinematics(m, s);
  mj_collision(m, s);
  out.clear();
  for (int c = 0; c < s->ncon; ++c) {
    const mjContact& con = s->contact[c];
    if (!isForbiddenContact(m, k.view, con.geom1, con.geom2)) continue;
    if (out.size() < out.capacity()) out.push_back({con.geom1, con.geom2, con.dist});
  }
  return static_cast<int>(out.size());
}

bool ikMayCollide(const IkModel& k, IkData& d, const double* vars, double margin_m) {
  ikForward(k, d, vars);
  shapePoses(k, d);
  // The broadphase leaves out only pairs the bounding-sphere test below would skip.
  for (int p : ikBroadPairs(k, d, margin_m)) {
    if (p >= k.n_forbid_pairs) break;  // ascending: the surface pairs come last
    const ProxPair& pr = k.prox_pairs[static_cast<size_t>(p)];
    const size_t a = static_cast<size_t>(pr.a), b = static_cast<size_t>(pr.b);
    const ProxGeom &A = k.prox[a], &B = k.prox[b];
    // proxLowerBound's own first test, inline: most pairs are far apart.
    if (A.kind != ProxGeom::kPlane && B.kind != ProxGeom::kPlane &&
        (d.prox_pos[a] - d.prox_pos[b]).norm() - A.bound - B.bound >= margin_m)
      continue;
    if (proxLowerBound(k.prox[a], d.prox_pos[a], d.prox_rot[a], k.prox[b], d.prox_pos[b], d.prox_rot[b]) < margin_m)
      return true;
  }
  return false;
}

constexpr double kCullSlack_m = 1e-9;
// A witness this close to the closest point adds nothing the closest point's row holds.
constexpr double kWitnessApart_m = 1e-3;

int ikNearPairs(const IkModel& k, IkData& d, const IkSettings& s) {
  shapePoses(k, d);
  int n = 0;
  int farthest = -1;  // index in d.near of the farthest kept pair, once full
  // The broadphase leaves out only pairs the bounding-sphere tests below would drop.
  for (int p : ikBroadPairs(k, d, s.avoid_activation_m)) {
    const ProxPair& pr = k.prox_pairs[static_cast<size_t>(p)];
    const size_t a = static_cast<size_t>(pr.a), b = static_cast<size_t>(pr.b);
    const ProxGeom &A = k.prox[a], &B = k.prox[b];
    // Cheap lower bounds first: a plane's height bound, or the bounding spheres and then
    // the boxes' face normals (the closest points of a segment or box on a box take a search).
    // proxClosest's distance is never below the true one, so a pair culled here would
    // have been dropped below (kCullSlack_m covers the two computations' rounding).
    if (B.kind == ProxGeom::kPlane) {
      // The plane's lower bound is the lowest core point's height less the radius.
      if (proxLowerBound(A, d.prox_pos[a], d.prox_rot[a], B, d.prox_pos[b], d.prox_rot[b]) >
          s.avoid_activation_m + kCullSlack_m)
        continue;
    } else {
      if ((d.prox_pos[a] - d.prox_pos[b]).norm() - A.bound - B.bound > s.avoid_activation_m) continue;
      if ((A.kind == ProxGeom::kBox || B.kind == ProxGeom::kBox) &&
          proxFaceBound(A, d.prox_pos[a], d.prox_rot[a], B, d.prox_pos[b], d.prox_rot[b]) >
              s.avoid_activation_m + kCullSlack_m)
        continue;
    }
    const ProxClosest c = proxClosest(A, d.prox_pos[a], d.prox_rot[a], B, d.prox_pos[b], d.prox_rot[b]);
    if (c.dist >= s.avoid_activation_m) continue;
    const double min_dist = pr.surface ? -s.tip_press_m : s.avoid_min_m;
    auto keep = [&](const ProxClosest& w, int witness) {
      NearPair np;
      np.pair = p;
      np.witness = witness;
      np.dist = w.dist;
      np.min_dist = min_dist;
      np.pa = w.pa;
      np.pb = w.pb;
      np.n = w.n;
      if (n < kMaxNear) {
        d.near[static_cast<size_t>(n++)] = np;
        return;
      }
      if (farthest < 0)
        farthest = static_cast<int>(std::max_element(d.near.begin(), d.near.end(), [](const NearPair& x, const NearPair& y) {
                                      return x.dist < y.dist;
                                    }) - d.near.begin());
      if (np.dist < d.near[static_cast<size_t>(farthest)].dist) {
        d.near[static_cast<size_t>(farthest)] = np;
        farthest = -1;
      }
    };
    keep(c, -1);
    // A segment or box link against a box or plane (the known world's pieces, the palm,
    // the little finger's metacarpal) also keeps its other core ends or corners within
    // the activation distance, so that it cannot turn about its closest point into the
    // other (ik_geometry.h, proxWitnesses).
    if (!pr.surface && s.avoid_witnesses) {
      std::array<ProxClosest, kMaxWitnesses> wit;
      const int nw = proxWitnesses(A, d.prox_pos[a], d.prox_rot[a], B, d.prox_pos[b], d.prox_rot[b], wit);
      for (int w = 0; w < nw; ++w) {
        const ProxClosest& x = wit[static_cast<size_t>(w)];
        if (x.dist < s.avoid_activation_m && (x.pa - c.pa).squaredNorm() > kWitnessApart_m * kWitnessApart_m) keep(x, w);
      }
    }
  }
  d.near_pairs = n;
  return n;
}

}  // namespace sticky::teleop
