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
  d.base_contacts.reserve(static_cast<size_t>(model.m->nconmax));
  d.cand_contacts.reserve(static_cast<size_t>(model.m->nconmax));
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
}

int ikForbiddenContacts(const IkModel& k, IkData& d, const double* vars,
                        std::vector<IkData::Contact>& out) {
  const mjModel* m = k.check_model.get();
  mjData* s = d.scratch.get();
  varsToQpos(k.view, vars, s->qpos);
  mj_kinematics(m, s);
  mj_collision(m, s);
  out.clear();
  for (int c = 0; c < s->ncon; ++c) {
    const mjContact& con = s->contact[c];
    if (isForbiddenContact(m, k.view, con.geom1, con.geom2) && out.size() < out.capacity())
      out.push_back({con.geom1, con.geom2, con.dist});
  }
  return static_cast<int>(out.size());
}

namespace {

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

void ikStep(const IkModel& k, IkData& d, const IkSettings& s) {
  d.stalled = false;
  d.clamped = 0;
  d.iterations_used = 0;
  std::array<bool, kFingers> act{};
  int nact = 0;
  for (size_t f = 0; f < kFingers; ++f) {
    act[f] = d.active[f] && finite3(d.target[f]);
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
    } else if (f >= 0 && !act[static_cast<size_t>(f)]) {  // inactive finger: back to rest
      q[i] = q0[i] + std::max(-step[i], std::min(step[i], k.rest[i] - q0[i]));
      d.fixed[i] = true;
    }
  }
  ikForward(k, d, q.data());
  double worst = 0;
  double E = tipErrorSq(d, act, &worst);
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
        double logdet = 0;
        for (Eigen::Index r = 0; r < m; ++r) logdet += std::log(d.llt.matrixLLT()(r, r));
        const double mu = std::exp(logdet / static_cast<double>(m));
        lambda = s.lambda_min_m;
        if (mu < s.mu0_m) {
          const double t = 1.0 - mu / s.mu0_m;
          lambda = s.lambda_min_m + (s.lambda_max_m - s.lambda_min_m) * t * t;
          d.A.diagonal().array() += lambda * lambda - s.lambda_min_m * s.lambda_min_m;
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

  // ---- stage 3: collision check of the whole step (§3.4) on the scratch data
  if (s.check_collisions && q != q0) {
    if (ikForbiddenContacts(k, d, q.data(), d.cand_contacts) > 0) {
      ikForbiddenContacts(k, d, q0.data(), d.base_contacts);
      if (newCollision(d.cand_contacts, d.base_contacts, s.penetration_slack_m)) {
        d.stalled = true;
        q = q0;
      }
    }
  }
  d.q = q;
  ikForward(k, d, d.q.data());
  E = tipErrorSq(d, act, &worst);
  d.error_m = worst;
  d.rms_error_m = nact > 0 ? std::sqrt(E / nact) : 0.0;
  d.roll_rad = ikPalmRoll(k, d);
}

}  // namespace sticky::teleop
