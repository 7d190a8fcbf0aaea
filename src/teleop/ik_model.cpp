// IkModel and IkData: the robot tree flattened into arrays, the IK's known world, the
// collision-check copy of the scene and the pairs the IK keeps apart.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "teleop/ik.h"

namespace sticky::teleop {

namespace {

Eigen::Matrix3d quatToMat(const double* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

// Per body: in the IK's known world. Robot bodies, static bodies (welded to the world:
// table, floor) and the bodies named in world.known_bodies are; every other body with
// a joint (an object being handled) is not.
std::vector<char> knownBodies(const mjModel* m, const RobotView& v, const IkWorldSpec& world) {
  std::vector<char> known(static_cast<size_t>(m->nbody), 0);
  for (int b = 0; b < m->nbody; ++b)
    known[static_cast<size_t>(b)] =
        world.objects_known || v.body_is_robot[static_cast<size_t>(b)] || m->body_weldid[b] == 0;
  for (const std::string& name : world.known_bodies) {
    const int b = mj_name2id(m, mjOBJ_BODY, name.c_str());
    if (b < 0) throw std::runtime_error("known fixture \"" + name + "\" is not a body of the scene");
    // The body and its subtree (an object's parts).
    for (int c = b; c < m->nbody; ++c) {
      int a = c;
      while (a > 0 && a != b) a = m->body_parentid[a];
      if (a == b) known[static_cast<size_t>(c)] = 1;
    }
  }
  return known;
}

// Collision classes as contype bits; a pair collides iff one's class is in the other's
// conaffinity. Known world W; arm, forearm, wrist, palm and thumb links A; fingertips T;
// links of finger i (index..little) F_i. Geoms outside the known world collide with
// nothing: the IK does not know them.
void setCheckClasses(mjModel* c, const mjModel* m, const RobotView& v, const std::vector<char>& known) {
  const int W = 1, A = 2, T = 4;
  auto F = [](int finger) { return 8 << (finger - kIndex); };
  const int allF = F(kIndex) | F(kMiddle) | F(kRing) | F(kLittle);
  for (int g = 0; g < c->ngeom; ++g) {
    const size_t gi = static_cast<size_t>(g);
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual only
    const int body = m->geom_bodyid[g];
    const bool robot = v.body_is_robot[static_cast<size_t>(body)];
    const int f = v.geom_finger[gi];
    int own = W, aff = 0;
    if (!known[static_cast<size_t>(body)]) {
      own = 0;
    } else if (robot && v.geom_is_tip[gi]) {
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

ProxGeom proxGeomOf(const mjModel* c, int g, int node) {
  ProxGeom pg;
  pg.geom = g;
  pg.node = node;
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
  pg.pos_local = Eigen::Vector3d(c->geom_pos + 3 * g);
  pg.rot_local = quatToMat(c->geom_quat + 4 * g);
  return pg;
}

// Every collidable geom of the check model, and the pairs the IK keeps apart: first the
// pairs MuJoCo would test that the §3.4 rule forbids (after its parent and exclude
// filters), then each fingertip with each known-world geom (surface pairs).
void buildProxPairs(IkModel& k, const std::vector<int>& node_of) {
  const mjModel* c = k.check_model.get();
  for (int g = 0; g < c->ngeom; ++g) {
    if (c->geom_contype[g] == 0 && c->geom_conaffinity[g] == 0) continue;
    k.prox.push_back(proxGeomOf(c, g, node_of[static_cast<size_t>(c->geom_bodyid[g])]));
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
  auto add = [&](size_t a, size_t b, bool surface) {
    // The side the IK moves first (if both move, either).
    if (k.prox[a].node < 0) std::swap(a, b);
    k.prox_pairs.push_back({static_cast<int>(a), static_cast<int>(b), surface});
  };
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
      if (!isForbiddenContact(k.m, k.view, g1, g2)) continue;  // allowed even if touching
      add(a, b, false);
    }
  k.n_forbid_pairs = static_cast<int>(k.prox_pairs.size());
  for (size_t a = 0; a < k.prox.size(); ++a) {
    if (k.prox[a].node < 0 || !k.view.geom_is_tip[static_cast<size_t>(k.prox[a].geom)]) continue;
    for (size_t b = 0; b < k.prox.size(); ++b)
      if (!k.view.body_is_robot[static_cast<size_t>(c->geom_bodyid[k.prox[b].geom])]) add(a, b, true);
  }
  for (const ProxPair& pr : k.prox_pairs) {
    const ProxGeom &A = k.prox[static_cast<size_t>(pr.a)], &B = k.prox[static_cast<size_t>(pr.b)];
    k.pair_bound.push_back(B.kind == ProxGeom::kPlane ? A.bound : A.bound + B.bound);
  }
}

}  // namespace

IkModel makeIkModel(const mjModel* m, const IkWorldSpec& world) {
  IkModel k;
  k.m = m;
  k.view = makeRobotView(m);
  const RobotView& v = k.view;
  const int root = mj_name2id(m, mjOBJ_BODY, "arm_right_link_1_s");
  if (root < 0) throw std::runtime_error("scene has no body \"arm_right_link_1_s\"");
  // Torso frame in the world: static, so any qpos gives it.
  {
    mj::DataPtr d(mj_makeData(m));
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
    const int pn = k.parent.back();
    k.joint_parent.push_back(var >= 0 ? n : (pn < 0 ? -1 : k.joint_parent[static_cast<size_t>(pn)]));
    if (n >= 64) throw std::runtime_error("IK tree: more than 64 nodes");
    k.chain_joints.push_back((pn < 0 ? 0 : k.chain_joints[static_cast<size_t>(pn)]) | (var >= 0 ? uint64_t{1} << n : 0));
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
  for (size_t set = 0; set < k.chain_nodes.size(); ++set) {
    std::vector<char> on(static_cast<size_t>(k.nnode), 0);
    auto mark = [&](int n) {
      for (; n >= 0; n = k.parent[static_cast<size_t>(n)]) on[static_cast<size_t>(n)] = 1;
    };
    mark(k.palm_node);
    for (size_t f = 0; f < kFingers; ++f)
      if (set & (1u << f)) mark(k.tip_node[f]);
    for (int n = 0; n < k.nnode; ++n) (on[static_cast<size_t>(n)] ? k.chain_nodes : k.other_nodes)[set].push_back(n);
  }
  k.body_known = knownBodies(m, v, world);
  k.check_model.reset(mj_copyModel(nullptr, m));
  setCheckClasses(k.check_model.get(), m, v, k.body_known);
  buildProxPairs(k, node_of);
  const auto& defs = varDefs();
  for (size_t i = 0; i < kVars; ++i) {
    k.var_finger[i] = defs[i].finger;
    k.lo[i] = v.lo[i];
    k.hi[i] = v.hi[i];
    k.vmax[i] = defs[i].vmax_rad_s;
    k.rest[i] = startPose()[i];
  }
  return k;
}

IkData makeIkData(const IkModel& model) {
  IkData d;
  const size_t n = static_cast<size_t>(model.nnode);
  d.p.assign(n, Eigen::Vector3d::Zero());
  d.R.assign(n, Eigen::Matrix3d::Identity());
  d.axis.assign(n, Eigen::Vector3d::Zero());
  d.joint_angle.assign(n, 0.0);
  d.joint_rot.resize(n);
  for (size_t i = 0; i < n; ++i) d.joint_rot[i] = Eigen::AngleAxisd(0.0, model.axis_local[i]).toRotationMatrix();
  d.q = startPose();
  for (auto& t : d.target) t.setZero();
  d.J.resize(kMaxRows, kVars);
  d.Jfree.resize(kMaxRows, kVars);
  d.J2.resize(1, kVars);
  d.J2free.resize(1, kVars);
  d.Anear.resize(kMaxNear, kVars);
  d.Afree.resize(kMaxNear, kVars);
  d.e.resize(kMaxRows);
  d.dq.resize(kVars);
  d.dq_free.resize(kVars);
  d.scratch.reset(mj_makeData(model.check_model.get()));
  mj_forward(model.check_model.get(), d.scratch.get());
  d.prox_pos.assign(model.prox.size(), Eigen::Vector3d::Zero());
  d.prox_rot.assign(model.prox.size(), Eigen::Matrix3d::Identity());
  d.broad.pairs.reserve(model.prox_pairs.size());
  d.broad.at.assign(model.prox.size(), Eigen::Vector3d::Zero());
  d.broad.plane_n.assign(model.prox.size(), Eigen::Vector3d::Zero());
  d.base_contacts.reserve(static_cast<size_t>(model.m->nconmax));
  d.cand_contacts.reserve(static_cast<size_t>(model.m->nconmax));
  d.stall_contacts.reserve(static_cast<size_t>(model.m->nconmax));
  ikForward(model, d, d.q.data());
  return d;
}

}  // namespace sticky::teleop
