#include "scenario/towel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cloth/anchors.h"
#include "cloth/colliders.h"
#include "cloth/step.h"

namespace sticky::scenario {

namespace {

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Closest distance between segments [p0, p1] and [q0, q1] (standard clamped solve).
double segmentDistance(const V3& p0, const V3& p1, const V3& q0, const V3& q1) {
  const V3 d1 = sub(p1, p0), d2 = sub(q1, q0), r = sub(p0, q0);
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0, t = 0;
  if (a < 1e-12 && e < 1e-12) {
    s = t = 0;
  } else if (a < 1e-12) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e < 1e-12) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2), den = a * e - b * b;
      s = den > 1e-12 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  const V3 cp = {p0[0] + d1[0] * s, p0[1] + d1[1] * s, p0[2] + d1[2] * s};
  const V3 cq = {q0[0] + d2[0] * t, q0[1] + d2[1] * t, q0[2] + d2[2] * t};
  const V3 d = sub(cp, cq);
  return std::sqrt(dot(d, d));
}

// A geom as a capsule in the world: segment a-b and radius. Capsules and cylinders
// along their local z; spheres a point; boxes and ellipsoids along their longest
// axis, with the middle half-extent as radius (an approximation: it over-covers the
// thinnest direction, e.g. the palm's thickness).
void geomCapsule(const mjModel* m, const mjData* d, int g, V3& a, V3& b, double& r) {
  const double* p = d->geom_xpos + 3 * g;
  const double* R = d->geom_xmat + 9 * g;  // row-major: local axis k in world = column k
  const double* s = m->geom_size + 3 * g;
  int axis = 2;
  double half = 0;
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: r = s[0]; break;
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER: r = s[0], half = s[1]; break;
    default: {  // box, ellipsoid, mesh (its bounding box)
      int order[3] = {0, 1, 2};
      std::sort(order, order + 3, [&](int i, int j) { return s[i] > s[j]; });
      axis = order[0];
      r = s[order[1]];
      half = std::max(0.0, s[order[0]] - r);
      break;
    }
  }
  const V3 dir = {R[axis], R[3 + axis], R[6 + axis]};
  a = {p[0] - dir[0] * half, p[1] - dir[1] * half, p[2] - dir[2] * half};
  b = {p[0] + dir[0] * half, p[1] + dir[1] * half, p[2] + dir[2] * half};
}

std::array<float, 3> toF(const V3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

}  // namespace

Towel::Towel(const ClothPiece& piece, const mjModel* m, const teleop::RobotView& view, double control_dt_s,
             const TowelSettings& settings)
    : settings_(settings), dt_s_(control_dt_s) {
  settings_.step.frame_dt_s = control_dt_s;
  settings_.step.substeps = std::max(1, settings.substeps);
  settings_.step.max_substep_dt_s = control_dt_s / settings_.step.substeps;
  settings_.step.tear_only_while_fingers_move = true;
  const int table = mj_name2id(m, mjOBJ_GEOM, "table_top");
  if (table < 0) throw std::runtime_error("a towel needs the table in the scene");
  // The table top as an axis-aligned box collider (the model's table is not rotated).
  const double* tp = m->geom_pos + 3 * table;  // in its body, which sits at z = 0
  const int tb = m->geom_bodyid[table];
  const double* bp = m->body_pos + 3 * tb;
  const double* ts = m->geom_size + 3 * table;
  const V3 c = {bp[0] + tp[0], bp[1] + tp[1], bp[2] + tp[2]};
  table_top_z_ = static_cast<float>(c[2] + ts[2]);
  cloth::Collider top = cloth::boxCollider(toF(c), toF({ts[0], ts[1], ts[2]}));
  top.friction = 0.8f;
  world_.colliders.push_back(top);
  n_static_colliders_ = 1;

  cloth::GridDef g;
  g.cols = piece.particles[0];
  g.rows = piece.particles[1];
  const float z = table_top_z_ + settings_.step.surface_offset_m;
  g.origin = {static_cast<float>(piece.center[0] - piece.size[0] / 2), static_cast<float>(piece.center[1] - piece.size[1] / 2), z};
  g.edge_u = {static_cast<float>(piece.size[0]), 0, 0};
  g.edge_v = {0, static_cast<float>(piece.size[1]), 0};
  g.mass_kg = static_cast<float>(piece.mass_kg);
  if (piece.stiffness)
    for (size_t i = 0; i < 3; ++i) g.material.stiffness[i] = static_cast<float>((*piece.stiffness)[i]);
  if (piece.tear_ratio)
    for (size_t i = 0; i < 3; ++i) g.material.tear_ratio[i] = static_cast<float>((*piece.tear_ratio)[i]);
  else
    g.material.tear_ratio = {0, 0, 0};  // a towel does not tear under a robot hand
  if (!cloth::addGridCloth(world_, g, dt_s_ / settings_.step.substeps).valid())
    throw std::runtime_error("the towel could not be made");

  for (int gi = 0; gi < m->ngeom; ++gi) {
    const int body = m->geom_bodyid[gi];
    if (!view.body_is_robot[static_cast<size_t>(body)]) continue;
    if (m->geom_contype[gi] == 0 && m->geom_conaffinity[gi] == 0) continue;  // visual only
    robot_geoms_.push_back(gi);
    if (view.geom_is_tip[static_cast<size_t>(gi)]) {
      Tip t;
      t.geom = gi;
      tips_.push_back(t);
    }
  }
  world_.colliders.resize(static_cast<size_t>(n_static_colliders_) + robot_geoms_.size());
}

void Towel::buildColliders(const mjModel* m, const mjData* d) {
  for (size_t k = 0; k < robot_geoms_.size(); ++k) {
    V3 a, b;
    double r = 0;
    geomCapsule(m, d, robot_geoms_[k], a, b, r);
    cloth::Collider c = cloth::capsuleCollider(toF(a), toF(b), static_cast<float>(r));
    c.friction = 0.9f;
    world_.colliders[static_cast<size_t>(n_static_colliders_) + k] = c;
  }
}

void Towel::updateSqueezes(const mjModel* m, const mjData* d) {
  const float surface = table_top_z_ + settings_.step.surface_offset_m;
  for (Tip& t : tips_) {
    V3 a, b;
    double r = 0;
    geomCapsule(m, d, t.geom, a, b, r);
    const V3& low = a[2] < b[2] ? a : b;
    t.p = toF({low[0], low[1], low[2] - r});
  }
  for (size_t i = 0; i < tips_.size(); ++i) {
    Tip& t = tips_[i];
    const bool holding = cloth::anchorAlive(world_.anchors, t.anchor);
    const double gap = holding ? settings_.release_gap_m : settings_.squeeze_gap_m;
    // Squeezed against the surface: the tip's lowest point within gap of the cloth
    // lying on the table.
    bool squeezed = t.p[2] < surface + gap;
    // ...or between two fingertips: another tip's capsule within gap of this one's.
    if (!squeezed && holding) {
      V3 a1, b1, a2, b2;
      double r1 = 0, r2 = 0;
      geomCapsule(m, d, t.geom, a1, b1, r1);
      for (size_t j = 0; j < tips_.size() && !squeezed; ++j) {
        if (j == i) continue;
        geomCapsule(m, d, tips_[j].geom, a2, b2, r2);
        squeezed = segmentDistance(a1, b1, a2, b2) < r1 + r2 + 2 * settings_.step.surface_offset_m + gap;
      }
    }
    if (holding && !squeezed) {
      cloth::releaseAnchor(world_.model, world_.state, world_.anchors, t.anchor);
      t.anchor = {};
    } else if (holding) {
      cloth::moveAnchor(world_.anchors, t.anchor, t.p);
    } else if (squeezed) {
      t.anchor = cloth::createAnchor(world_.anchors, cloth::AnchorKind::Finger, t.p,
                                     static_cast<float>(settings_.capture_radius_m));
      if (cloth::stickParticles(world_.model, world_.state, world_.anchors, t.anchor,
                                cloth::StickSelect::AllLayers) == 0) {
        cloth::releaseAnchor(world_.model, world_.state, world_.anchors, t.anchor);  // nothing under it
        t.anchor = {};
      }
    }
  }
}

void Towel::step(const mjModel* m, const mjData* d) {
  buildColliders(m, d);
  updateSqueezes(m, d);
  cloth::stepWorld(world_, settings_.step, dt_s_);
}

int Towel::heldParticles() const {
  int n = 0;
  for (const Tip& t : tips_)
    if (const cloth::Anchor* a = cloth::findAnchor(world_.anchors, t.anchor)) n += a->stuck;
  return n;
}

int Towel::squeezes() const {
  int n = 0;
  for (const Tip& t : tips_) n += cloth::anchorAlive(world_.anchors, t.anchor) ? 1 : 0;
  return n;
}

}  // namespace sticky::scenario
