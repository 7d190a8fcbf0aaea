#include "teleop/ik.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sticky::teleop {

namespace {

Eigen::Matrix3d quatToMat(const double* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

bool finite3(const Eigen::Vector3d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

IkModel makeIkModel(const mjModel* m) {
  IkModel k;
  k.m = m;
  k.view = makeRobotView(m);
  const RobotView& v = k.view;
  const int root = mj_name2id(m, mjOBJ_BODY, "arm_right_link_1_s");
  if (root < 0) throw std::runtime_error("scene has no body \"arm_right_link_1_s\"");
  // Torso frame in the world: static, so any qpos gives it.
  {
    DataPtr d(mj_makeData(m));
    mj_kinematics(m, d.get());
    const int torso = m->body_parentid[root];
    k.base_pos = Eigen::Vector3d(d->xpos + 3 * torso);
    k.base_rot = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * torso);
  }
  std::vector<int> node_of(static_cast<size_t>(m->nbody), -1);
  for (int b = root; b < m->nbody; ++b) {
    const int pb = m->body_parentid[b];
    if (b != root && node_of[static_cast<size_t>(pb)] < 0) continue;  // not in the arm's subtree
    const int n = k.nnode++;
    node_of[static_cast<size_t>(b)] = n;
    k.body.push_back(b);
    k.parent.push_back(b == root ? -1 : node_of[static_cast<size_t>(pb)]);
    k.pos_local.emplace_back(m->body_pos + 3 * b);
    k.rot_local.push_back(quatToMat(m->body_quat + 4 * b));
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    int var = -1;
    const std::string bname = mj_id2name(m, mjOBJ_BODY, b);
    if (m->body_jntnum[b] > 1) throw std::runtime_error(bname + ": more than one joint");
    if (m->body_jntnum[b] == 1) {
      const int j = m->body_jntadr[b];
      if (m->jnt_type[j] != mjJNT_HINGE) throw std::runtime_error(bname + ": joint is not a hinge");
      if (Eigen::Vector3d(m->jnt_pos + 3 * j).norm() > 0 || m->qpos0[m->jnt_qposadr[j]] != 0)
        throw std::runtime_error(bname + ": hinge off the body origin or with a ref");
      axis = Eigen::Vector3d(m->jnt_axis + 3 * j).normalized();
      for (int i = 0; i < kVars; ++i)
        if (v.joint1[static_cast<size_t>(i)] == j || v.joint2[static_cast<size_t>(i)] == j) var = i;
      if (var < 0) throw std::runtime_error(bname + ": joint is not an IK variable");
    }
    k.axis_local.push_back(axis);
    k.var.push_back(var);
  }
  for (int f = 0; f < kFingers; ++f) {
    const size_t fi = static_cast<size_t>(f);
    const int site = v.tip_site[fi];
    k.tip_node[fi] = node_of[static_cast<size_t>(m->site_bodyid[site])];
    k.tip_local[fi] = Eigen::Vector3d(m->site_pos + 3 * site);
    if (k.tip_node[fi] < 0) throw std::runtime_error("fingertip site outside the arm tree");
    std::vector<int> chain;
    for (int n = k.tip_node[fi]; n >= 0; n = k.parent[static_cast<size_t>(n)])
      if (k.var[static_cast<size_t>(n)] >= 0) chain.push_back(n);
    std::reverse(chain.begin(), chain.end());
    k.tip_chain[fi] = chain;
  }
  k.palm_node = node_of[static_cast<size_t>(v.palm_body)];
  for (int n = k.palm_node; n >= 0; n = k.parent[static_cast<size_t>(n)]) {
    const int var = k.var[static_cast<size_t>(n)];
    if (var >= 0 && var < kArmVars) k.palm_chain.push_back(n);
  }
  // Collision classes as contype bits; a pair collides iff one's class is in the
  // other's conaffinity. World (table, objects, floor) W; arm, forearm, wrist, palm and
  // thumb links A; fingertips T; links of finger i (index..little) F_i.
  k.check_model.reset(mj_copyModel(nullptr, m));
  {
    mjModel* c = k.check_model.get();
    const int W = 1, A = 2, T = 4;
    auto F = [](int finger) { return 8 << (finger - kIndex); };
    const int allF = F(kIndex) | F(kMiddle) | F(kRing) | F(kLittle);
    for (int g = 0; g < c->ngeom; ++g) {
      const size_t gi = static_cast<size_t>(g);
      if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual only
      const bool robot = v.body_is_robot[static_cast<size_t>(m->geom_bodyid[g])];
      const int f = v.geom_finger[gi];
      int own = W, aff = 0;
      if (robot && v.geom_is_tip[gi]) {
        own = T;
        aff = A | allF;
      } else if (robot && f >= kIndex) {
        own = F(f);
        aff = W | A | T;
        for (int o = kIndex; o <= kLittle; ++o)
          if (std::abs(o - f) > 1) aff |= F(o);
      } else if (robot) {
        own = A;
        aff = W | A | T | allF;
      }
      c->geom_contype[g] = own;
      c->geom_conaffinity[g] = aff;
    }
  }
  // Proximity prefilter geoms and pairs.
  {
    const mjModel* c = k.check_model.get();
    std::vector<int> prox_of(static_cast<size_t>(c->ngeom), -1);
    for (int g = 0; g < c->ngeom; ++g) {
      if (c->geom_contype[g] == 0 && c->geom_conaffinity[g] == 0) continue;
      ProxGeom pg;
      pg.geom = g;
      pg.node = node_of[static_cast<size_t>(c->geom_bodyid[g])];
      const double* sz = c->geom_size + 3 * g;
      switch (c->geom_type[g]) {
        case mjGEOM_SPHERE: pg.kind = ProxGeom::kPoint; pg.radius = sz[0]; break;
        case mjGEOM_CAPSULE:
        case mjGEOM_CYLINDER: pg.kind = ProxGeom::kSegment; pg.radius = sz[0]; pg.half_len = sz[1]; break;
        case mjGEOM_BOX: pg.kind = ProxGeom::kBox; pg.box_half = Eigen::Vector3d(sz[0], sz[1], sz[2]); break;
        case mjGEOM_PLANE: pg.kind = ProxGeom::kPlane; break;
        default: pg.kind = ProxGeom::kPoint; pg.radius = c->geom_rbound[g]; break;  // ellipsoid, mesh...
      }
      pg.bound = pg.kind == ProxGeom::kBox ? pg.box_half.norm() : pg.radius + pg.half_len;
      prox_of[static_cast<size_t>(g)] = static_cast<int>(k.prox.size());
      k.prox.push_back(pg);
    }
    auto weld = [&](int b) { return c->body_weldid[b]; };
    auto excluded = [&](int b1, int b2) {
      for (int e = 0; e < c->nexclude; ++e) {
        // MuJoCo 2.2.2 signature: ((lower body id + 1) << 16) + higher body id + 1.
        const int sig = c->exclude_signature[e];
        const int lo = std::min(b1, b2) + 1, hi = std::max(b1, b2) + 1;
        if (sig == ((lo << 16) + hi)) return true;
      }
      return false;
    };
    const bool filterparent = !(c->opt.disableflags & mjDSBL_FILTERPARENT);
    for (size_t a = 0; a < k.prox.size(); ++a)
      for (size_t b = a + 1; b < k.prox.size(); ++b) {
        const ProxGeom &A = k.prox[a], &B = k.prox[b];
        if (A.node < 0 && B.node < 0) continue;  // the IK moves neither
        const int g1 = A.geom, g2 = B.geom;
        if (!((c->geom_contype[g1] & c->geom_conaffinity[g2]) || (c->geom_contype[g2] & c->geom_conaffinity[g1])))
          continue;
        const int b1 = c->geom_bodyid[g1], b2 = c->geom_bodyid[g2];
        const int w1 = weld(b1), w2 = weld(b2);
        if (w1 == w2) continue;
        if (filterparent) {
          const int p1 = weld(c->body_parentid[w1]), p2 = weld(c->body_parentid[w2]);
          if ((w1 != 0 && p2 == w1) || (w2 != 0 && p1 == w2)) continue;
        }
        if (excluded(b1, b2)) continue;
        if (!isForbiddenContact(m, v, g1, g2)) continue;  // allowed even if touching
        k.prox_pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
      }
  }
  const auto& defs = varDefs();
  for (size_t i = 0; i < kVars; ++i) {
    k.var_finger[i] = defs[i].finger;
    k.lo[i] = v.lo[i];
    k.hi[i] = v.hi[i];
    k.vmax[i] = defs[i].vmax_rad_s;
    k.rest[i] = startPose()[i];
  }
  k.geom_link.assign(static_cast<size_t>(m->ngeom), -1);
  for (int g = 0; g < m->ngeom; ++g) {
    const int f = v.geom_finger[static_cast<size_t>(g)];
    if (f < 0) continue;
    int links = 0;
    for (int b = v.tip_body[static_cast<size_t>(f)]; b > 0 && b != m->geom_bodyid[g]; b = m->body_parentid[b]) ++links;
    k.geom_link[static_cast<size_t>(g)] = links;
  }
  k.body_movable.assign(static_cast<size_t>(m->nbody), 0);
  for (int b = 1; b < m->nbody; ++b)
    k.body_movable[static_cast<size_t>(b)] = m->body_jntnum[b] > 0 && !v.body_is_robot[static_cast<size_t>(b)];
  return k;
}

IkData makeIkData(const IkModel& model) {
  IkData d;
  const size_t n = static_cast<size_t>(model.nnode);
  d.p.assign(n, Eigen::Vector3d::Zero());
  d.R.assign(n, Eigen::Matrix3d::Identity());
  d.axis.assign(n, Eigen::Vector3d::Zero());
  d.q = startPose();
  for (auto& t : d.target) t.setZero();
  d.J.resize(kMaxRows, kVars);
  d.Jfree.resize(kMaxRows, kVars);
  d.J2.resize(1, kVars);
  d.J2free.resize(1, kVars);
  d.v2.resize(1, kVars);
  d.A.resize(kMaxRows, kMaxRows);
  d.e.resize(kMaxRows);
  d.y.resize(kMaxRows);
  d.dq.resize(kVars);
  d.dq_free.resize(kVars);
  d.scratch.reset(mj_makeData(model.check_model.get()));
  mj_forward(model.check_model.get(), d.scratch.get());
  d.prox_pos.assign(model.prox.size(), Eigen::Vector3d::Zero());
  d.prox_rot.assign(model.prox.size(), Eigen::Matrix3d::Identity());
  d.base_contacts.reserve(static_cast<size_t>(model.m->nconmax));
  d.cand_contacts.reserve(static_cast<size_t>(model.m->nconmax));
  d.stall_contacts.reserve(static_cast<size_t>(model.m->nconmax));
  d.tip_touch.assign(static_cast<size_t>(model.m->nbody), 0);
  ikForward(model, d, d.q.data());
  return d;
}

void ikForward(const IkModel& k, IkData& d, const double* vars) {
  for (int n = 0; n < k.nnode; ++n) {
    const size_t i = static_cast<size_t>(n);
    const int pn = k.parent[i];
    const Eigen::Matrix3d& Rp = pn < 0 ? k.base_rot : d.R[static_cast<size_t>(pn)];
    const Eigen::Vector3d& pp = pn < 0 ? k.base_pos : d.p[static_cast<size_t>(pn)];
    d.p[i] = pp + Rp * k.pos_local[i];
    const int var = k.var[i];
    if (var >= 0) {
      const Eigen::Matrix3d Rj = Eigen::AngleAxisd(vars[var], k.axis_local[i]).toRotationMatrix();
      d.R[i] = Rp * k.rot_local[i] * Rj;
      d.axis[i] = d.R[i] * k.axis_local[i];
    } else {
      d.R[i] = Rp * k.rot_local[i];
    }
  }
  for (size_t f = 0; f < kFingers; ++f) {
    const size_t n = static_cast<size_t>(k.tip_node[f]);
    d.tip[f] = d.p[n] + d.R[n] * k.tip_local[f];
  }
}

double ikPalmRoll(const IkModel& k, const IkData& d) {
  const double s = d.R[static_cast<size_t>(k.palm_node)](2, 0);
  return std::asin(std::max(-1.0, std::min(1.0, s)));
}

void ikJacobian(const IkModel& k, IkData& d, Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  for (size_t f = 0; f < kFingers; ++f)
    for (int n : k.tip_chain[f]) {
      const size_t i = static_cast<size_t>(n);
      J.block<3, 1>(3 * static_cast<Eigen::Index>(f), k.var[i]) +=
          d.axis[i].cross(d.tip[f] - d.p[i]);
    }
}

void ikRollJacobian(const IkModel& k, const IkData& d, Eigen::Ref<Eigen::RowVectorXd> J2) {
  J2.setZero();
  const Eigen::Vector3d x = d.R[static_cast<size_t>(k.palm_node)].col(0);
  for (int n : k.palm_chain) {
    const size_t i = static_cast<size_t>(n);
    J2(k.var[i]) += d.axis[i].cross(x).z();
  }
}

void ikSyncWorld(const IkModel& k, IkData& d, const mjData* live) {
  const mjModel* m = k.m;
  mjData* s = d.scratch.get();
  for (int j = 0; j < m->njnt; ++j) {
    if (k.view.body_is_robot[static_cast<size_t>(m->jnt_bodyid[j])]) continue;
    const int adr = m->jnt_qposadr[j];
    const int nq = m->jnt_type[j] == mjJNT_FREE ? 7 : (m->jnt_type[j] == mjJNT_BALL ? 4 : 1);
    for (int i = 0; i < nq; ++i) s->qpos[adr + i] = live->qpos[adr + i];
  }
  mj_kinematics(m, s);  // world geom poses for the prefilter
  std::fill(d.tip_touch.begin(), d.tip_touch.end(), 0);
  for (int c = 0; c < live->ncon; ++c) {
    const mjContact& con = live->contact[c];
    if (con.dist > 0) continue;  // within the margin but not touching
    for (int side = 0; side < 2; ++side) {
      const int gt = side ? con.geom2 : con.geom1, go = side ? con.geom1 : con.geom2;
      if (!k.view.geom_is_tip[static_cast<size_t>(gt)]) continue;
      const int b = m->geom_bodyid[go];
      if (!k.body_movable[static_cast<size_t>(b)]) continue;
      const int f = k.view.geom_finger[static_cast<size_t>(gt)];
      d.tip_touch[static_cast<size_t>(b)] = static_cast<std::uint8_t>(d.tip_touch[static_cast<size_t>(b)] | (1u << f));
    }
  }
}

int ikForbiddenContacts(const IkModel& k, IkData& d, const double* vars,
                        std::vector<IkData::Contact>& out, int touching_links) {
  const mjModel* m = k.check_model.get();
  mjData* s = d.scratch.get();
  varsToQpos(k.view, vars, s->qpos);
  mj_kinematics(m, s);
  mj_collision(m, s);
  out.clear();
  for (int c = 0; c < s->ncon; ++c) {
    const mjContact& con = s->contact[c];
    if (!isForbiddenContact(m, k.view, con.geom1, con.geom2)) continue;
    if (touching_links > 0) {  // a link of a finger whose tip touches this object
      bool allowed = false;
      for (int side = 0; side < 2; ++side) {
        const size_t gr = static_cast<size_t>(side ? con.geom2 : con.geom1);
        const int bo = m->geom_bodyid[side ? con.geom1 : con.geom2];
        const int link = k.geom_link[gr];
        if (link < 1 || link > touching_links) continue;
        const int f = k.view.geom_finger[gr];
        if (d.tip_touch[static_cast<size_t>(bo)] & (1u << f)) allowed = true;
      }
      if (allowed) continue;
    }
    if (out.size() < out.capacity()) out.push_back({con.geom1, con.geom2, con.dist});
  }
  return static_cast<int>(out.size());
}

namespace {

// (prefilter helpers below)
// Sum of squared errors over active tips at the last ikForward; worst error in *worst.
double tipErrorSq(const IkData& d, const std::array<bool, kFingers>& act, double* worst) {
  double sum = 0, w = 0;
  for (size_t f = 0; f < kFingers; ++f)
    if (act[f]) {
      const double e2 = (d.target[f] - d.tip[f]).squaredNorm();
      sum += e2;
      w = std::max(w, e2);
    }
  if (worst) *worst = std::sqrt(w);
  return sum;
}

// ---- proximity prefilter geometry
double segSegDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                      const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double sc = 0, tc = 0;
  if (a <= 1e-18 && e <= 1e-18) return r.norm();
  if (a <= 1e-18) {
    tc = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-18) {
      sc = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      sc = den > 1e-18 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      tc = (b * sc + f) / e;
      if (tc < 0) { tc = 0; sc = std::clamp(-c / a, 0.0, 1.0); }
      else if (tc > 1) { tc = 1; sc = std::clamp((b - c) / a, 0.0, 1.0); }
    }
  }
  return (p1 + sc * d1 - (p2 + tc * d2)).norm();
}

double pointBoxDistance(const Eigen::Vector3d& p_box, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p_box.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm();
}

// Distance from a segment (box frame) to the box: convex along the segment, so a golden
// section search; its tolerance is subtracted, keeping the result a lower bound.
double segBoxDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& half) {
  double lo = 0, hi = 1;
  const double g = 0.6180339887498949;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = pointBoxDistance(a + x1 * (b - a), half), f2 = pointBoxDistance(a + x2 * (b - a), half);
  for (int i = 0; i < 30; ++i) {
    if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = pointBoxDistance(a + x1 * (b - a), half); }
    else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = pointBoxDistance(a + x2 * (b - a), half); }
  }
  const double best = std::min({f1, f2, pointBoxDistance(a, half), pointBoxDistance(b, half)});
  return best - (b - a).norm() * 1e-5;  // 0.618^30 < 1e-6 of the segment
}

// Lower bound on the distance between two prefilter geoms (negative: overlapping).
double proxDistance(const ProxGeom& A, const Eigen::Vector3d& pa, const Eigen::Matrix3d& Ra,
                    const ProxGeom& B, const Eigen::Vector3d& pb, const Eigen::Matrix3d& Rb) {
  if (A.kind == ProxGeom::kPlane || B.kind == ProxGeom::kPlane) {
    const bool a_plane = A.kind == ProxGeom::kPlane;
    const ProxGeom& G = a_plane ? B : A;
    const Eigen::Vector3d& pg = a_plane ? pb : pa;
    const Eigen::Matrix3d& Rg = a_plane ? Rb : Ra;
    const Eigen::Vector3d n = (a_plane ? Ra : Rb).col(2), p0 = a_plane ? pa : pb;
    double h = n.dot(pg - p0);
    if (G.kind == ProxGeom::kSegment) h -= std::abs(n.dot(Rg.col(2))) * G.half_len;
    if (G.kind == ProxGeom::kBox) h -= (Rg.transpose() * n).cwiseAbs().dot(G.box_half);
    return h - G.radius;
  }
  const double centre = (pa - pb).norm();
  if (centre > A.bound + B.bound) return centre - A.bound - B.bound;  // quick reject
  auto ends = [](const ProxGeom& G, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                 Eigen::Vector3d& e0, Eigen::Vector3d& e1) {
    const Eigen::Vector3d ax = R.col(2) * G.half_len;
    e0 = p - ax;
    e1 = p + ax;
  };
  if (A.kind != ProxGeom::kBox && B.kind != ProxGeom::kBox) {
    Eigen::Vector3d a0, a1, b0, b1;
    ends(A, pa, Ra, a0, a1);
    ends(B, pb, Rb, b0, b1);
    return segSegDistance(a0, a1, b0, b1) - A.radius - B.radius;
  }
  // One box at least: the other as a segment (a box by its bounding sphere), in the
  // first box's frame.
  const bool a_box = A.kind == ProxGeom::kBox;
  const ProxGeom& X = a_box ? A : B;
  const ProxGeom& O = a_box ? B : A;
  const Eigen::Vector3d& px = a_box ? pa : pb;
  const Eigen::Matrix3d& Rx = a_box ? Ra : Rb;
  const Eigen::Vector3d& po = a_box ? pb : pa;
  const Eigen::Matrix3d& Ro = a_box ? Rb : Ra;
  if (O.kind == ProxGeom::kBox)
    return pointBoxDistance(Rx.transpose() * (po - px), X.box_half) - O.bound;
  const Eigen::Vector3d po_box = Rx.transpose() * (po - px);
  const double sphere = pointBoxDistance(po_box, X.box_half) - O.bound;  // lower bound
  if (sphere > 0 || O.kind == ProxGeom::kPoint) return sphere;
  Eigen::Vector3d o0, o1;
  ends(O, po, Ro, o0, o1);
  return segBoxDistance(Rx.transpose() * (o0 - px), Rx.transpose() * (o1 - px), X.box_half) - O.radius;
}

bool newCollision(const std::vector<IkData::Contact>& cand, const std::vector<IkData::Contact>& base,
                  double slack) {
  for (const auto& c : cand) {
    bool known = false;
    for (const auto& b : base)
      if ((b.g1 == c.g1 && b.g2 == c.g2) || (b.g1 == c.g2 && b.g2 == c.g1)) {
        known = c.dist >= b.dist - slack;  // existing contact, not deepened beyond slack
        break;
      }
    if (!known) return true;
  }
  return false;
}

}  // namespace

bool ikMayCollide(const IkModel& k, IkData& d, const double* vars, double margin_m) {
  ikForward(k, d, vars);
  const mjData* s = d.scratch.get();
  for (size_t i = 0; i < k.prox.size(); ++i) {
    const ProxGeom& g = k.prox[i];
    const Eigen::Vector3d gp(k.check_model->geom_pos + 3 * g.geom);
    if (g.node >= 0) {
      const size_t n = static_cast<size_t>(g.node);
      d.prox_pos[i] = d.p[n] + d.R[n] * gp;
      d.prox_rot[i] = d.R[n] * quatToMat(k.check_model->geom_quat + 4 * g.geom);
    } else {
      d.prox_pos[i] = Eigen::Vector3d(s->geom_xpos + 3 * g.geom);
      d.prox_rot[i] = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(s->geom_xmat + 9 * g.geom);
    }
  }
  for (const auto& pr : k.prox_pairs) {
    const size_t a = static_cast<size_t>(pr.first), b = static_cast<size_t>(pr.second);
    if (proxDistance(k.prox[a], d.prox_pos[a], d.prox_rot[a], k.prox[b], d.prox_pos[b], d.prox_rot[b]) < margin_m)
      return true;
  }
  return false;
}

namespace {

// One control step. Fingers in `hold` keep their pose and their targets are dropped
// (the collision fallback's re-solve); allow_resolve is false inside that re-solve.
void stepImpl(const IkModel& k, IkData& d, const IkSettings& s, const std::array<bool, kFingers>& hold,
              bool allow_resolve) {
  d.stalled = false;
  d.clamped = 0;
  d.iterations_used = 0;
  std::array<bool, kFingers> act{};
  int nact = 0;
  for (size_t f = 0; f < kFingers; ++f) {
    act[f] = d.active[f] && finite3(d.target[f]) && !hold[f];
    nact += act[f] ? 1 : 0;
  }
  std::array<double, kVars> q0 = d.q, step{};
  for (size_t i = 0; i < kVars; ++i) {
    if (!std::isfinite(q0[i])) q0[i] = k.rest[i];  // never propagate a NaN from outside
    step[i] = k.vmax[i] * s.dt_s;
  }
  // ---- stage 1: variables the solve does not own this step
  std::array<double, kVars> q = q0;
  for (size_t i = 0; i < kVars; ++i) {
    d.fixed[i] = false;
    const int f = k.var_finger[i];
    if (q0[i] < k.lo[i]) {          // started below a limit: recover at full speed
      q[i] = std::min(k.lo[i], q0[i] + step[i]);
      d.fixed[i] = true;
    } else if (q0[i] > k.hi[i]) {
      q[i] = std::max(k.hi[i], q0[i] - step[i]);
      d.fixed[i] = true;
    } else if (f >= 0 && hold[static_cast<size_t>(f)]) {  // held where it is
      d.fixed[i] = true;
    } else if (f >= 0 && !act[static_cast<size_t>(f)]) {  // inactive finger: back to rest
      q[i] = q0[i] + std::max(-step[i], std::min(step[i], k.rest[i] - q0[i]));
      d.fixed[i] = true;
    }
  }
  const std::array<double, kVars> q_stage1 = q;
  ikForward(k, d, q.data());
  double worst = 0;
  double E = tipErrorSq(d, act, &worst);
  const double E_stage1 = E;
  const Eigen::Index m = 3 * nact;

  // ---- stage 2: damped least squares with the palm-roll task in the nullspace
  for (int it = 0; it < s.iterations; ++it) {
    const double roll_s = d.R[static_cast<size_t>(k.palm_node)](2, 0);  // sin(roll)
    if (worst < s.tol_m && std::abs(roll_s) < s.roll_tol_rad) break;
    d.iterations_used = it + 1;
    // Error vector of active tips, each clipped to max_task_step_m.
    d.e.resize(m);
    {
      Eigen::Index r = 0;
      for (size_t f = 0; f < kFingers; ++f)
        if (act[f]) {
          Eigen::Vector3d e = d.target[f] - d.tip[f];
          const double n = e.norm();
          if (n > s.max_task_step_m) e *= s.max_task_step_m / n;
          d.e.segment<3>(r) = e;
          r += 3;
        }
    }
    const double x2dot = -s.roll_gain * roll_s;
    // Full Jacobians at the current linearisation point.
    d.J.setZero(kMaxRows, kVars);
    {
      Eigen::Index r = 0;
      for (size_t f = 0; f < kFingers; ++f) {
        if (!act[f]) continue;
        for (int n : k.tip_chain[f]) {
          const size_t i = static_cast<size_t>(n);
          d.J.block<3, 1>(r, k.var[i]) += d.axis[i].cross(d.tip[f] - d.p[i]);
        }
        r += 3;
      }
    }
    d.J2.setZero(1, kVars);
    {
      const Eigen::Vector3d x = d.R[static_cast<size_t>(k.palm_node)].col(0);
      for (int n : k.palm_chain) {
        const size_t i = static_cast<size_t>(n);
        d.J2(k.var[i]) += d.axis[i].cross(x).z();
      }
    }
    std::array<bool, kVars> lock = d.fixed;  // fixed for this iteration (stage 1 + clamps)
    for (size_t i = 0; i < kVars; ++i) {
      const int f = k.var_finger[i];
      if (f >= 0 && !act[static_cast<size_t>(f)]) lock[i] = true;
    }
    d.dq.setZero(kVars);
    for (int round = 0; round < 4; ++round) {
      // Free variables and their columns.
      int nf = 0;
      for (size_t i = 0; i < kVars; ++i)
        if (!lock[i]) d.free_vars[static_cast<size_t>(nf++)] = static_cast<int>(i);
      if (nf == 0) break;
      d.Jfree.resize(m, nf);
      d.J2free.resize(1, nf);
      for (int c = 0; c < nf; ++c) {
        const int i = d.free_vars[static_cast<size_t>(c)];
        d.Jfree.col(c) = d.J.col(i).head(m);
        d.J2free(c) = d.J2(i);
      }
      // Residual task after the moves already fixed this iteration (clamped joints).
      VecR e = d.e;
      if (m > 0) e.noalias() -= d.J.topRows(m) * d.dq;
      const double x2res = x2dot - (d.J2 * d.dq)(0);
      d.dq_free.resize(nf);
      double lambda = 0;
      if (m > 0) {
        d.A.resize(m, m);
        d.A.noalias() = d.Jfree * d.Jfree.transpose();
        d.A.diagonal().array() += s.lambda_min_m * s.lambda_min_m;
        d.llt.compute(d.A);
        // Smallest singular value of Jfree: inverse iteration on A = J J^T + lmin^2 I.
        VecR x = VecR::Constant(m, 1.0 / std::sqrt(static_cast<double>(m)));
        double rho = 0;
        for (int k_it = 0; k_it < 6; ++k_it) {
          x = d.llt.solve(x);
          rho = x.norm();
          if (!(rho > 0) || !std::isfinite(rho)) break;
          x /= rho;
        }
        const double lmin2 = s.lambda_min_m * s.lambda_min_m;
        const double sigma2 = rho > 0 && std::isfinite(rho) ? std::max(0.0, 1.0 / rho - lmin2) : 0.0;
        const double s02 = s.sigma0_m * s.sigma0_m;
        lambda = s.lambda_min_m;
        if (sigma2 < s02) {
          const double lambda2 = lmin2 + (1.0 - sigma2 / s02) * (s.lambda_max_m * s.lambda_max_m - lmin2);
          lambda = std::sqrt(lambda2);
          d.A.diagonal().array() += lambda2 - lmin2;
          d.llt.compute(d.A);
        }
        d.y = d.llt.solve(e);
        d.dq_free.noalias() = d.Jfree.transpose() * d.y;  // J+ x_dot
        // Eq. 3.5 secondary term: [J2 (I - J+J)]^+ (x2_dot - J2 J+ x_dot).
        // J2 (I - J+J) = J2 - (J2 J^T A^-1) J, computed as a row without forming I - J+J.
        VecR w = d.llt.solve(d.Jfree * d.J2free.transpose());
        d.v2.resize(1, nf);
        d.v2.noalias() = d.J2free - w.transpose() * d.Jfree;
      } else {
        d.dq_free.setZero();
        d.v2 = d.J2free;
      }
      d.lambda_m = lambda;
      const double vv = d.v2.squaredNorm();
      if (vv > 1e-12) {
        const double r2 = x2res - (d.J2free * d.dq_free)(0);
        d.dq_free.noalias() += d.v2.transpose() * (r2 / vv);
      }
      // Clamp at joint limits; clamped variables leave the next solve of this iteration.
      bool clamped_any = false;
      for (int c = 0; c < nf; ++c) {
        const size_t i = static_cast<size_t>(d.free_vars[static_cast<size_t>(c)]);
        const double qn = q[i] + d.dq(static_cast<Eigen::Index>(i)) + d.dq_free(c);
        if (qn > k.hi[i] || qn < k.lo[i]) {
          d.dq(static_cast<Eigen::Index>(i)) = (qn > k.hi[i] ? k.hi[i] : k.lo[i]) - q[i];
          lock[i] = true;
          clamped_any = true;
          ++d.clamped;
        }
      }
      if (!clamped_any) {
        for (int c = 0; c < nf; ++c) d.dq(d.free_vars[static_cast<size_t>(c)]) += d.dq_free(c);
        break;
      }
    }
    // Velocity bound: scale the whole step so every variable stays within vmax * dt of
    // where the control step started (uniform scaling keeps the step's direction).
    double scale = 1.0;
    for (size_t i = 0; i < kVars; ++i) {
      const double dqi = d.dq(static_cast<Eigen::Index>(i));
      if (!std::isfinite(dqi)) { scale = 0; break; }
      const double room = dqi > 0 ? q0[i] + step[i] - q[i] : q[i] - (q0[i] - step[i]);
      if (std::abs(dqi) > 1e-15 && std::abs(dqi) * scale > room)
        scale = std::max(0.0, room / std::abs(dqi));
    }
    if (scale <= 0) break;
    // Never raise the fingertip error: halve the step until it does not.
    std::array<double, kVars> qc{};
    bool accepted = false;
    double Ec = E, worst_c = worst;
    for (int h = 0; h <= s.max_halvings; ++h) {
      for (size_t i = 0; i < kVars; ++i) {
        qc[i] = q[i] + scale * d.dq(static_cast<Eigen::Index>(i));
        qc[i] = std::max(std::min(qc[i], std::max(k.hi[i], q[i])), std::min(k.lo[i], q[i]));
      }
      ikForward(k, d, qc.data());
      Ec = tipErrorSq(d, act, &worst_c);
      if (Ec <= E || nact == 0) { accepted = true; break; }
      scale *= 0.5;
    }
    if (!accepted) { ikForward(k, d, q.data()); break; }
    q = qc;
    E = Ec;
    worst = worst_c;
  }

  // ---- stage 3: collision check of the whole step (§3.4) on the scratch data. A step
  // that makes a forbidden contact (new, or deeper than at q0 by the slack) is not
  // taken; we then try a re-solve with the fingers in the new contacts held (their
  // targets dropped), the step with those fingers held, half of the solver's step, and
  // only stage 1 (limit recovery, released fingers going to rest), so the free fingers
  // carry on and a robot that starts in contact can still back out; failing all it
  // holds q0. Any rejection reports a stall.
  if (s.check_collisions && q != q0) {
    bool base_ready = false;
    auto collides = [&](const std::array<double, kVars>& cand) {
      const bool close = !s.proximity_prefilter || ikMayCollide(k, d, cand.data());
      if (!close) {
        ++d.prefilter_skips;
        return false;
      }
      if (ikForbiddenContacts(k, d, cand.data(), d.cand_contacts, s.touching_links) == 0) return false;
      if (!base_ready) {
        ikForbiddenContacts(k, d, q0.data(), d.base_contacts, s.touching_links);
        base_ready = true;
      }
      return newCollision(d.cand_contacts, d.base_contacts, s.penetration_slack_m);
    };
    if (collides(q)) {
      d.stalled = true;
      if (allow_resolve) d.stall_contacts = d.cand_contacts;  // within reserved capacity
      // Fingers in the new forbidden contacts keep their pose; the rest takes the step.
      std::array<bool, kFingers> frozen{};
      bool any_frozen = false;
      for (const auto& c : d.cand_contacts) {
        bool known = false;
        for (const auto& b : d.base_contacts)
          if ((b.g1 == c.g1 && b.g2 == c.g2) || (b.g1 == c.g2 && b.g2 == c.g1)) known = c.dist >= b.dist - s.penetration_slack_m;
        if (known) continue;
        for (int g : {c.g1, c.g2}) {
          const int f = k.view.geom_finger[static_cast<size_t>(g)];
          if (f >= 0) frozen[static_cast<size_t>(f)] = any_frozen = true;
        }
      }
      std::array<double, kVars> part = q;
      for (size_t i = 0; i < kVars; ++i) {
        const int f = k.var_finger[i];
        if (f >= 0 && frozen[static_cast<size_t>(f)]) part[i] = q_stage1[i];
      }
      ikForward(k, d, part.data());
      const bool part_ok = any_frozen && tipErrorSq(d, act, nullptr) <= E_stage1;
      std::array<double, kVars> half{};
      for (size_t i = 0; i < kVars; ++i) half[i] = q_stage1[i] + 0.5 * (q[i] - q_stage1[i]);
      ikForward(k, d, half.data());
      const bool half_ok = tipErrorSq(d, act, nullptr) <= E_stage1;  // keep the error monotone
      bool resolved = false;
      if (any_frozen && allow_resolve) {
        // Re-solve without the stalled fingers' targets, those fingers held.
        d.q = q0;
        stepImpl(k, d, s, frozen, false);
        resolved = !d.stalled && d.q != q0;
        if (resolved) q = d.q;
        d.stalled = true;
      }
      if (resolved) {
      } else if (part_ok && !collides(part)) q = part;
      else if (half_ok && !collides(half)) q = half;
      else if (q_stage1 != q0 && !collides(q_stage1)) q = q_stage1;
      else q = q0;
    }
  }
  d.q = q;
  ikForward(k, d, d.q.data());
  E = tipErrorSq(d, act, &worst);
  d.error_m = worst;
  d.rms_error_m = nact > 0 ? std::sqrt(E / nact) : 0.0;
  d.roll_rad = ikPalmRoll(k, d);
}

}  // namespace

void ikStep(const IkModel& k, IkData& d, const IkSettings& s) {
  d.stall_contacts.clear();
  stepImpl(k, d, s, std::array<bool, kFingers>{}, true);
  // Outputs over the caller's active set (a re-solve may have dropped fingers).
  std::array<bool, kFingers> act{};
  int nact = 0;
  for (size_t f = 0; f < kFingers; ++f) {
    act[f] = d.active[f] && finite3(d.target[f]);
    nact += act[f] ? 1 : 0;
  }
  ikForward(k, d, d.q.data());
  double worst = 0;
  const double E = tipErrorSq(d, act, &worst);
  d.error_m = worst;
  d.rms_error_m = nact > 0 ? std::sqrt(E / nact) : 0.0;
}

}  // namespace sticky::teleop
