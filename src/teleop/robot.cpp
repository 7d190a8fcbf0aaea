#include "teleop/robot.h"

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <stdexcept>
#include <string>

namespace sticky::teleop {

const char* fingerName(int finger) {
  static const char* names[kFingers] = {"thumb", "index", "middle", "ring", "little"};
  return finger >= 0 && finger < kFingers ? names[finger] : "?";
}

const std::array<VarDef, kVars>& varDefs() {
  // Velocity limits: SDA10F URDF (S..U 2.9671, R B 3.4907, T 6.9813 rad/s) and
  // sr_description (wrist and finger joints 2.0; THJ5, THJ4, THJ3, THJ1 4.0; THJ2 2.0).
  static const std::array<VarDef, kVars> defs = {{
      {"arm_right_joint_1_s", nullptr, "arm_right_1_s", 1, -1, 2.9671},
      {"arm_right_joint_2_l", nullptr, "arm_right_2_l", 1, -1, 2.9671},
      {"arm_right_joint_3_e", nullptr, "arm_right_3_e", 1, -1, 2.9671},
      {"arm_right_joint_4_u", nullptr, "arm_right_4_u", 1, -1, 2.9671},
      {"arm_right_joint_5_r", nullptr, "arm_right_5_r", 1, -1, 3.4907},
      {"arm_right_joint_6_b", nullptr, "arm_right_6_b", 1, -1, 3.4907},
      {"arm_right_joint_7_t", nullptr, "arm_right_7_t", 1, -1, 6.9813},
      {"rh_WRJ2", nullptr, "rh_A_WRJ2", 1, -1, 2.0},
      {"rh_WRJ1", nullptr, "rh_A_WRJ1", 1, -1, 2.0},
      {"rh_THJ5", nullptr, "rh_A_THJ5", 1, kThumb, 4.0},
      {"rh_THJ4", nullptr, "rh_A_THJ4", 1, kThumb, 4.0},
      {"rh_THJ3", nullptr, "rh_A_THJ3", 1, kThumb, 4.0},
      {"rh_THJ2", nullptr, "rh_A_THJ2", 1, kThumb, 2.0},
      {"rh_THJ1", nullptr, "rh_A_THJ1", 1, kThumb, 4.0},
      {"rh_FFJ4", nullptr, "rh_A_FFJ4", 1, kIndex, 2.0},
      {"rh_FFJ3", nullptr, "rh_A_FFJ3", 1, kIndex, 2.0},
      {"rh_FFJ2", "rh_FFJ1", "rh_A_FFJ0", 2, kIndex, 2.0},
      {"rh_MFJ4", nullptr, "rh_A_MFJ4", 1, kMiddle, 2.0},
      {"rh_MFJ3", nullptr, "rh_A_MFJ3", 1, kMiddle, 2.0},
      {"rh_MFJ2", "rh_MFJ1", "rh_A_MFJ0", 2, kMiddle, 2.0},
      {"rh_RFJ4", nullptr, "rh_A_RFJ4", 1, kRing, 2.0},
      {"rh_RFJ3", nullptr, "rh_A_RFJ3", 1, kRing, 2.0},
      {"rh_RFJ2", "rh_RFJ1", "rh_A_RFJ0", 2, kRing, 2.0},
      {"rh_LFJ5", nullptr, "rh_A_LFJ5", 1, kLittle, 2.0},
      {"rh_LFJ4", nullptr, "rh_A_LFJ4", 1, kLittle, 2.0},
      {"rh_LFJ3", nullptr, "rh_A_LFJ3", 1, kLittle, 2.0},
      {"rh_LFJ2", "rh_LFJ1", "rh_A_LFJ0", 2, kLittle, 2.0},
  }};
  return defs;
}

const std::array<double, kVars>& startPose() {
  static const std::array<double, kVars> q = {{
      1.0720, 0.3803, -0.2154, -1.9665, -0.7134, 0.8617, 0.4216,  // arm S L E U R B T
      0.0, -0.35,                                                 // WRJ2, WRJ1 (forearm tilted
                                                                  // 20 deg down, palm level)
      0.2, 0.6, 0.0, 0.0, 0.2,                                    // THJ5..THJ1
      0.0, 0.45, 0.2,                                             // FF J4 J3 J1=J2
      0.0, 0.45, 0.2,                                             // MF   (distal 49 deg
      0.0, 0.45, 0.2,                                             // RF    down: the tip
      0.0, 0.0, 0.45, 0.2,                                        // LF    site meets the table)
  }};
  return q;
}

namespace {
int need(const mjModel* m, mjtObj type, const char* name, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("scene has no ") + what + " \"" + name + "\"");
  return id;
}
}  // namespace

RobotView makeRobotView(const mjModel* m) {
  RobotView v;
  const auto& defs = varDefs();
  for (int i = 0; i < kVars; ++i) {
    const VarDef& d = defs[static_cast<size_t>(i)];
    const size_t k = static_cast<size_t>(i);
    v.joint1[k] = need(m, mjOBJ_JOINT, d.joint1, "joint");
    v.qadr1[k] = m->jnt_qposadr[v.joint1[k]];
    v.joint2[k] = d.joint2 ? need(m, mjOBJ_JOINT, d.joint2, "joint") : -1;
    v.qadr2[k] = d.joint2 ? m->jnt_qposadr[v.joint2[k]] : -1;
    v.actuator[k] = need(m, mjOBJ_ACTUATOR, d.actuator, "actuator");
    v.lo[k] = m->jnt_range[2 * v.joint1[k]];
    v.hi[k] = m->jnt_range[2 * v.joint1[k] + 1];
    if (d.joint2) {  // coupled: the variable stays inside both joints' ranges
      v.lo[k] = std::max(v.lo[k], m->jnt_range[2 * v.joint2[k]]);
      v.hi[k] = std::min(v.hi[k], m->jnt_range[2 * v.joint2[k] + 1]);
    }
  }
  static const char* tips[kFingers] = {"rh_thtip", "rh_fftip", "rh_mftip", "rh_rftip", "rh_lftip"};
  for (int f = 0; f < kFingers; ++f) {
    v.tip_site[static_cast<size_t>(f)] = need(m, mjOBJ_SITE, tips[f], "site");
    v.tip_body[static_cast<size_t>(f)] = m->site_bodyid[v.tip_site[static_cast<size_t>(f)]];
  }
  v.palm_body = need(m, mjOBJ_BODY, "rh_palm", "body");
  v.first_robot_body = need(m, mjOBJ_BODY, "base_link", "body");
  v.body_is_robot.assign(static_cast<size_t>(m->nbody), 0);
  for (int b = 0; b < m->nbody; ++b) {
    for (int a = b; a > 0; a = m->body_parentid[a])
      if (a == v.first_robot_body) { v.body_is_robot[static_cast<size_t>(b)] = 1; break; }
  }
  v.geom_is_tip.assign(static_cast<size_t>(m->ngeom), 0);
  for (int g = 0; g < m->ngeom; ++g)
    for (int f = 0; f < kFingers; ++f)
      if (m->geom_bodyid[g] == v.tip_body[static_cast<size_t>(f)]) v.geom_is_tip[static_cast<size_t>(g)] = 1;
  // Finger of each body: the body's nearest ancestor that is a finger's first link.
  static const std::pair<const char*, int> roots[] = {
      {"rh_thbase", kThumb}, {"rh_ffknuckle", kIndex}, {"rh_mfknuckle", kMiddle},
      {"rh_rfknuckle", kRing}, {"rh_lfmetacarpal", kLittle}};
  std::vector<int> body_finger(static_cast<size_t>(m->nbody), -1);
  for (const auto& r : roots) {
    const int root = need(m, mjOBJ_BODY, r.first, "body");
    for (int b = 0; b < m->nbody; ++b)
      for (int a = b; a > 0; a = m->body_parentid[a])
        if (a == root) { body_finger[static_cast<size_t>(b)] = r.second; break; }
  }
  v.geom_finger.assign(static_cast<size_t>(m->ngeom), -1);
  for (int g = 0; g < m->ngeom; ++g)
    v.geom_finger[static_cast<size_t>(g)] = body_finger[static_cast<size_t>(m->geom_bodyid[g])];
  for (int j = 0; j < m->njnt; ++j)
    if (v.body_is_robot[static_cast<size_t>(m->jnt_bodyid[j])]) v.robot_dofs.push_back(m->jnt_dofadr[j]);
  return v;
}

bool isForbiddenContact(const mjModel* m, const RobotView& v, int geom1, int geom2) {
  const size_t g1 = static_cast<size_t>(geom1), g2 = static_cast<size_t>(geom2);
  const bool r1 = v.body_is_robot[static_cast<size_t>(m->geom_bodyid[geom1])];
  const bool r2 = v.body_is_robot[static_cast<size_t>(m->geom_bodyid[geom2])];
  if (!r1 && !r2) return false;
  if (r1 != r2) return !(r1 ? v.geom_is_tip[g1] : v.geom_is_tip[g2]);
  if (v.geom_is_tip[g1] && v.geom_is_tip[g2]) return false;
  const int f1 = v.geom_finger[g1], f2 = v.geom_finger[g2];
  if (f1 >= kIndex && f2 >= kIndex && std::abs(f1 - f2) == 1) return false;
  return true;
}

void varsFromQpos(const RobotView& v, const double* qpos, double* vars) {
  for (size_t i = 0; i < kVars; ++i) vars[i] = qpos[v.qadr1[i]];
}

void varsToQpos(const RobotView& v, const double* vars, double* qpos) {
  for (size_t i = 0; i < kVars; ++i) {
    qpos[v.qadr1[i]] = vars[i];
    if (v.qadr2[i] >= 0) qpos[v.qadr2[i]] = vars[i];
  }
}

void varsToCtrl(const RobotView& v, const double* vars, double* ctrl) {
  const auto& defs = varDefs();
  for (size_t i = 0; i < kVars; ++i) ctrl[v.actuator[i]] = defs[i].ctrl_per_var * vars[i];
}

void compensateGravity(const mjModel* m, mjData* d, const RobotView& v) {
  (void)m;
  for (int dof : v.robot_dofs) d->qfrc_applied[dof] = d->qfrc_bias[dof];
}

void stepPhysics(const mjModel* m, mjData* d, const RobotView& v) {
  mj_step1(m, d);
  compensateGravity(m, d, v);
  mj_step2(m, d);
}

void setRobotPose(const mjModel* m, mjData* d, const RobotView& v, const double* vars) {
  varsToQpos(v, vars, d->qpos);
  for (int dof : v.robot_dofs) d->qvel[dof] = 0;
  varsToCtrl(v, vars, d->ctrl);
  mj_forward(m, d);
}

}  // namespace sticky::teleop
