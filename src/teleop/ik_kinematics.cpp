// The IK's own tree kinematics: forward kinematics over the flattened tree, the
// fingertip and palm-roll Jacobians, and the Jacobian row of a point on a link.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "teleop/ik.h"

namespace sticky::teleop {

namespace {

// World pose of node i from its parent's (already computed) and vars.
inline void forwardNode(const IkModel& k, IkData& d, size_t i, const double* vars) {
  const int pn = k.parent[i];
  const Eigen::Matrix3d& Rp = pn < 0 ? k.base_rot : d.R[static_cast<size_t>(pn)];
  const Eigen::Vector3d& pp = pn < 0 ? k.base_pos : d.p[static_cast<size_t>(pn)];
  d.p[i] = pp + Rp * k.pos_local[i];
  const int var = k.var[i];
  if (var >= 0) {
    // The joint's own rotation, from the cache when the angle is the same bits (a locked
    // or inactive finger's joints keep theirs through a step): no sin/cos.
    if (std::memcmp(&d.joint_angle[i], &vars[var], sizeof(double)) != 0) {
      d.joint_angle[i] = vars[var];
      d.joint_rot[i] = Eigen::AngleAxisd(vars[var], k.axis_local[i]).toRotationMatrix();
    }
    const Eigen::Matrix3d& Rj = d.joint_rot[i];
    d.R[i] = Rp * k.rot_local[i] * Rj;
    d.axis[i] = d.R[i] * k.axis_local[i];
  } else {
    d.R[i] = Rp * k.rot_local[i];
  }
}

inline void forwardTip(const IkModel& k, IkData& d, size_t f) {
  const size_t n = static_cast<size_t>(k.tip_node[f]);
  d.tip[f] = d.p[n] + d.R[n] * k.tip_local[f];
}

// Bit for bit: -0 and +0 compare equal but turn the rotations' zero entries' signs.
bool sameVars(const IkData& d, const double* vars) {
  return std::memcmp(d.fk_vars.data(), vars, sizeof(double) * kVars) == 0;
}

void holdVars(IkData& d, const double* vars) {
  for (size_t i = 0; i < kVars; ++i) d.fk_vars[i] = vars[i];
}

}  // namespace

void ikForward(const IkModel& k, IkData& d, const double* vars) {
  const bool same = d.fk_level > 0 && sameVars(d, vars);
  if (same && d.fk_level == 2) return;
  if (same) {  // the chains are there: the rest of the tree
    for (int n : k.other_nodes[static_cast<size_t>(d.fk_fingers)]) forwardNode(k, d, static_cast<size_t>(n), vars);
    for (size_t f = 0; f < kFingers; ++f)
      if (!(d.fk_fingers & (1 << f))) forwardTip(k, d, f);
  } else {
    for (int n = 0; n < k.nnode; ++n) forwardNode(k, d, static_cast<size_t>(n), vars);
    for (size_t f = 0; f < kFingers; ++f) forwardTip(k, d, f);
    holdVars(d, vars);
  }
  d.fk_level = 2;
}

void ikForwardChains(const IkModel& k, IkData& d, const double* vars, int fingers) {
  const bool same = d.fk_level > 0 && sameVars(d, vars);
  if (same && (d.fk_level == 2 || (d.fk_fingers & fingers) == fingers)) return;
  for (int n : k.chain_nodes[static_cast<size_t>(fingers)]) forwardNode(k, d, static_cast<size_t>(n), vars);
  for (size_t f = 0; f < kFingers; ++f)
    if (fingers & (1 << f)) forwardTip(k, d, f);
  if (same) {
    d.fk_fingers |= fingers;
  } else {
    holdVars(d, vars);
    d.fk_level = 1;
    d.fk_fingers = fingers;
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
      J.block<3, 1>(3 * static_cast<Eigen::Index>(f), k.var[i]) += d.axis[i].cross(d.tip[f] - d.p[i]);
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

void ikAddPointRow(const IkModel& k, const IkData& d, int node, const Eigen::Vector3d& p,
                   const Eigen::Vector3d& n, double sign, RowRef row) {
  // d(n . p)/dq_i = n . (axis_i x (p - p_i)) = (p - p_i) . (n x axis_i), over the joints
  // from node up to the root (coupled pairs add into one variable).
  for (int j = node < 0 ? -1 : k.joint_parent[static_cast<size_t>(node)]; j >= 0;) {
    const size_t i = static_cast<size_t>(j);
    row(k.var[i]) += sign * (p - d.p[i]).dot(n.cross(d.axis[i]));
    const int pn = k.parent[i];
    j = pn < 0 ? -1 : k.joint_parent[static_cast<size_t>(pn)];
  }
}

}  // namespace sticky::teleop
