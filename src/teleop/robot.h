// The robot as the teleop code sees it: the 27 controlled variables of the SDA10 right
// arm + Shadow Hand (7 arm joints, 2 wrist joints, 18 finger variables where each
// coupled J1/J2 pair is one variable J0/2 = J1 = J2), their joints, limits, velocity
// limits and actuators, the five fingertip sites, and the hand-set start pose.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace sticky::teleop {

// Fingers in registration order (thesis §3.3.1): thumb, index, middle, ring, little.
enum Finger : int { kThumb = 0, kIndex = 1, kMiddle = 2, kRing = 3, kLittle = 4 };
constexpr int kFingers = 5;
constexpr int kArmVars = 7;     // S L E U R B T
constexpr int kWristVars = 2;   // WRJ2 WRJ1
constexpr int kVars = 27;       // arm 7 + wrist 2 + thumb 5 + FF 3 + MF 3 + RF 3 + LF 4
const char* fingerName(int finger);  // "thumb", "index", "middle", "ring", "little"

// One controlled variable. Coupled pairs drive two joints with the same value.
struct VarDef {
  const char* joint1;      // MuJoCo joint name
  const char* joint2;      // second joint of a coupled pair (J1), or nullptr
  const char* actuator;    // position actuator name
  double ctrl_per_var;     // ctrl = ctrl_per_var * value (2 for a J1+J2 tendon)
  int finger;              // owning finger, or -1 for arm and wrist
  double vmax_rad_s;       // velocity limit (reference 1.5, 2.2)
};
const std::array<VarDef, kVars>& varDefs();

// Ids into one compiled scene. Built by makeRobotView; throws std::runtime_error naming
// any element the scene lacks.
struct RobotView {
  std::array<int, kVars> joint1{};           // joint ids
  std::array<int, kVars> joint2{};           // -1 if uncoupled
  std::array<int, kVars> qadr1{}, qadr2{};   // qpos addresses (-1 if none)
  std::array<int, kVars> actuator{};
  std::array<double, kVars> lo{}, hi{};      // variable limits, rad
  std::array<int, kFingers> tip_site{};      // contact-point sites, registration order
  std::array<int, kFingers> tip_body{};      // distal bodies
  int palm_body = -1;
  int first_robot_body = -1;                 // base_link: robot bodies are its subtree
  std::vector<char> body_is_robot;           // nbody
  std::vector<char> geom_is_tip;             // ngeom: fingertip (distal) geoms
  std::vector<int> geom_finger;              // ngeom: finger of a finger-link geom
                                             // (knuckle..distal, LF metacarpal, thumb), else -1
  std::vector<int> robot_dofs;               // dof addresses of the robot joints
};
RobotView makeRobotView(const mjModel* m);

// The collision rule of the IK (thesis §3.4), for a contact MuJoCo reports (so not a
// parent-child or MJCF-excluded pair):
//  - a robot geom on a non-robot geom (table, object, floor) is forbidden unless the
//    robot geom is a fingertip;
//  - two robot geoms are forbidden unless they are adjacent: besides MuJoCo's
//    parent-child and excluded pairs, we count as adjacent (a) links of neighbouring
//    fingers FF-MF, MF-RF, RF-LF, which lie side by side by construction and touch
//    whenever the fingers close together, as on the real hand, and (b) two fingertips,
//    which meet in every pinch. Everything else (arm, forearm, palm, thumb against a
//    finger's proximal links...) is forbidden.
bool isForbiddenContact(const mjModel* m, const RobotView& v, int geom1, int geom2);

// The hand-set start pose (thesis §3.4): palm level and down, fingers forward (+x),
// thumb towards +y, palm 9 cm over the table top, fingertip sites 1.4 to 2.6 cm above it,
// arm clear of its limits. Found once with an offline palm-pose IK; values in varDefs order.
const std::array<double, kVars>& startPose();
// Rest posture of each finger's variables (the start pose's finger values).
// Copies of a full variable vector from a scene's qpos and back.
void varsFromQpos(const RobotView& v, const double* qpos, double* vars);
void varsToQpos(const RobotView& v, const double* vars, double* qpos);
// Writes position targets for every actuator of the robot from a variable vector.
void varsToCtrl(const RobotView& v, const double* vars, double* ctrl);

// Gravity compensation in code (MuJoCo 2.2.2 has no gravcomp): qfrc_applied = bias
// (gravity + Coriolis) on every robot dof. Call between mj_step1 and mj_step2.
void compensateGravity(const mjModel* m, mjData* d, const RobotView& v);

// One physics step with gravity compensation: mj_step1, compensate, mj_step2.
void stepPhysics(const mjModel* m, mjData* d, const RobotView& v);

// Puts the robot at vars (qpos and ctrl), zero velocity, and runs mj_forward.
void setRobotPose(const mjModel* m, mjData* d, const RobotView& v, const double* vars);

}  // namespace sticky::teleop
