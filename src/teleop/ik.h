// Whole-tree inverse kinematics (thesis §3.4): one kinematic tree rooted at the
// shoulder with five finger chains; 1..5 active fingertip position targets (3 rows
// each); coupled J1/J2 pairs are one variable; the palm roll is held level in the
// nullspace (eq. 3.5); joint limits clamp and clamped joints leave the solve; steps
// are bounded by the joints' velocity limits; a step that would make the robot collide
// is not taken.
//
// Own tree forward kinematics and Jacobian (the MuJoCo body tree of the robot, flattened
// into arrays at model build time); MuJoCo is used only for the collision check, on a
// scratch mjData. Nothing allocates after makeIkData.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "teleop/robot.h"
#include "teleop/scene.h"

namespace sticky::teleop {

// Solver settings, with the defaults the tests and `sticky bench ik` use.
struct IkSettings {
  double dt_s = 0.02;            // control period (50 Hz, thesis §3.5.1); bounds each step
                                 // to vmax * dt_s per variable
  int iterations = 2;            // linearised solves per control step
  // Damping schedule (singular-region damping, Maciejewski & Klein / Chiaverini): with
  // sigma the smallest singular value of the free-joint Jacobian J (metres per radian,
  // estimated by a few inverse iterations on the Cholesky factor of J J^T),
  //   lambda^2 = lambda_min^2 + (1 - (sigma / sigma0)^2) (lambda_max^2 - lambda_min^2)
  //                                                       if sigma < sigma0,
  //   lambda^2 = lambda_min^2                             otherwise,
  // and the primary task is J^+ = J^T (J J^T + lambda^2 I)^-1. Away from singularities
  // this is an undamped pseudoinverse to ~1e-8; near them the damping grows smoothly.
  double lambda_min_m = 1e-4;
  double lambda_max_m = 0.02;
  double sigma0_m = 0.01;
  double max_task_step_m = 0.03; // per-tip error clipped to this per iteration (keeps
                                 // the linearisation honest far from a target)
  double roll_gain = 1.0;        // secondary task rate: x2_dot = -roll_gain * roll
  double tol_m = 2e-6;           // every active tip within this and palm level: no motion
  double roll_tol_rad = 1e-5;
  int max_halvings = 4;          // step halvings when a step would raise the tip error
  bool check_collisions = true;  // §3.4 collision check on the scratch mjData
  double penetration_slack_m = 5e-4;  // an existing contact may deepen this much
  bool proximity_prefilter = true;    // skip MuJoCo's collision pass when the conservative
                                      // geometric prefilter proves no checked pair is close
  // Relaxed contact rule for grasps: while a finger's tip touches a movable object in
  // the simulation (ikSyncWorld), the finger's next touching_links links below the
  // distal (1: the middle phalanx; 2: and the proximal) may touch that object too, so
  // an object squashing onto a pinching finger does not stall that finger.
  // 0 = the thesis rule (only fingertips may touch objects), the default: over seeds
  // 0..19, 1 took the 0.4 m pill-bottle carry from 14 to 18 of 20 but the cup
  // pick-and-place from 19 to 17 (fingers pressed onto the rim tilt the cup); see the
  // module README.
  int touching_links = 0;
};

// One geom for the proximity prefilter: a core (point, segment, box or plane) swept by
// a radius, containing the geom (a cylinder is taken as the capsule around it).
struct ProxGeom {
  enum Kind { kPoint, kSegment, kBox, kPlane };
  int geom = -1;
  int node = -1;             // IK node carrying it, -1 = not moved by the IK (world,
                             // objects, pedestal, torso): pose from the scratch data
  Kind kind = kPoint;
  double radius = 0;         // swept radius around the core, m
  double half_len = 0;       // segment half-length along local z, m
  Eigen::Vector3d box_half{0, 0, 0};
  double bound = 0;          // bounding-sphere radius of the whole geom (planes: unused)
};

// The robot tree as flat arrays: nodes in topological order (parent before child).
struct IkModel {
  const mjModel* m = nullptr;    // the scene (not owned; must outlive the IkModel)
  // A copy of the scene for the collision check, with contype/conaffinity set so MuJoCo
  // only generates contacts the §3.4 rule could forbid: no world-world pairs (table,
  // objects), no fingertip-world and no tip-tip pairs, no pairs of neighbouring fingers.
  // Same geoms and ids as m; isForbiddenContact still classifies what it finds.
  ModelPtr check_model;
  RobotView view;
  int nnode = 0;
  std::vector<int> parent;                       // node index, -1 = torso (fixed)
  std::vector<Eigen::Vector3d> pos_local;        // in parent frame, m
  std::vector<Eigen::Matrix3d> rot_local;        // parent <- node
  std::vector<Eigen::Vector3d> axis_local;       // hinge axis in node frame (zero if none)
  std::vector<int> var;                          // variable index, -1 = no joint
  std::vector<int> body;                         // MuJoCo body id of each node
  Eigen::Vector3d base_pos;                      // torso frame in world
  Eigen::Matrix3d base_rot;
  std::array<int, kFingers> tip_node{};          // distal node of each finger
  std::array<Eigen::Vector3d, kFingers> tip_local;  // site position in the distal frame
  int palm_node = -1;
  std::array<std::vector<int>, kFingers> tip_chain;  // joint nodes from root to tip
  std::vector<int> palm_chain;                   // arm joint nodes (vars 0..6) above the palm
  std::array<int, kVars> var_finger{};           // -1 arm/wrist
  std::array<double, kVars> lo{}, hi{}, vmax{};
  std::array<double, kVars> rest{};              // start pose = rest posture of the fingers
  std::vector<int> geom_link;                    // per geom: links between its body and its
                                                 // finger's distal (0 = tip), -1 = not a finger
  std::vector<char> body_movable;                // per body: has its own joint (an object)
  // Proximity prefilter: every geom the check model can collide, and the pairs MuJoCo
  // would test that the §3.4 rule could forbid (after its parent and exclude filters).
  std::vector<ProxGeom> prox;
  std::vector<std::pair<int, int>> prox_pairs;   // indices into prox
};

// Builds the tree from a scene that holds the robot. Throws std::runtime_error if the
// robot's joints are not simple hinges at their body origins.
IkModel makeIkModel(const mjModel* m);

constexpr int kMaxRows = 3 * kFingers;
using MatJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxRows, kVars>;
using MatA = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxRows, kMaxRows>;
using VecR = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxRows, 1>;
using VecV = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kVars, 1>;
using RowV = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kVars>;

struct IkData {
  // ---- inputs
  std::array<double, kVars> q{};                 // current commanded variables, rad
  std::array<bool, kFingers> active{};           // finger has a target
  std::array<Eigen::Vector3d, kFingers> target;  // world, m (active fingers only)
  // ---- outputs of the last ikStep
  std::array<Eigen::Vector3d, kFingers> tip;     // fingertip sites in world at q
  double error_m = 0;        // worst active fingertip error after the step, m
  double rms_error_m = 0;    // RMS over active fingertips, m
  double roll_rad = 0;       // palm roll: asin(palm x . world z)
  bool stalled = false;      // a collision stopped the step
  int clamped = 0;           // variables clamped at a limit during the step
  int iterations_used = 0;
  double lambda_m = 0;       // damping of the last solve
  // ---- kinematics cache (world frame), per node
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Matrix3d> R;
  std::vector<Eigen::Vector3d> axis;             // joint axis in world
  // ---- scratch for the solve (fixed capacity, no allocation)
  MatJ J, Jfree;
  RowV J2, J2free, v2;
  MatA A;
  Eigen::LLT<MatA> llt;
  VecR e, y;
  VecV dq, dq_free;
  std::array<int, kVars> free_vars{};
  std::array<bool, kVars> fixed{};
  // ---- collision scratch
  DataPtr scratch;                               // data of model.check_model
  struct Contact { int g1, g2; double dist; };
  std::vector<Contact> base_contacts;            // forbidden contacts at the current q
  std::vector<Contact> cand_contacts;
  std::vector<Contact> stall_contacts;           // forbidden contacts of the step that stalled
                                                 // the last ikStep (empty when not stalled)
  std::vector<Eigen::Vector3d> prox_pos;         // prefilter scratch: geom centres, world
  std::vector<Eigen::Matrix3d> prox_rot;
  std::vector<std::uint8_t> tip_touch;           // per body: bit f set when finger f's tip
                                                 // touches it in the simulation (ikSyncWorld)
  int prefilter_skips = 0;                       // collision passes the prefilter saved
};

IkData makeIkData(const IkModel& model);

// Forward kinematics at vars: fills d.p, d.R, d.axis and d.tip. vars has kVars entries.
void ikForward(const IkModel& model, IkData& d, const double* vars);
// Palm roll at the last ikForward: asin of the world z component of the palm's x axis.
double ikPalmRoll(const IkModel& model, const IkData& d);
// Full 15 x 27 fingertip Jacobian (rows: tip f, xyz at 3f) at the last ikForward.
void ikJacobian(const IkModel& model, IkData& d, Eigen::Ref<Eigen::MatrixXd> J);
// Palm-roll row J2 over the arm variables 0..6 (zero elsewhere) at the last ikForward.
void ikRollJacobian(const IkModel& model, const IkData& d, Eigen::Ref<Eigen::RowVectorXd> J2);

// Copies the non-robot state (objects) of the live simulation into the scratch data
// used by the collision check, and records which movable bodies each fingertip touches
// in the live contacts (d.tip_touch). Call once per control step before ikStep.
void ikSyncWorld(const IkModel& model, IkData& d, const mjData* live);

// Forbidden contacts for the robot at vars (§3.4): a non-fingertip robot geom touching
// a non-robot geom, or two robot geoms touching (MuJoCo has already dropped parent-child
// and excluded pairs). With touching_links > 0, a link at most that many links below
// the distal of finger f may touch a body whose d.tip_touch has bit f (see IkSettings).
// Fills `out` and returns its size. Uses the scratch data.
int ikForbiddenContacts(const IkModel& model, IkData& d, const double* vars,
                        std::vector<IkData::Contact>& out, int touching_links = 0);

// Conservative proximity test at vars: false only if no prefilter pair is within
// margin_m (then MuJoCo's collision pass cannot report a forbidden contact). Needs the
// scratch data's world geoms current (ikSyncWorld). Runs ikForward at vars.
bool ikMayCollide(const IkModel& model, IkData& d, const double* vars, double margin_m = 1e-4);

// One control step: moves d.q towards the active targets (inactive fingers towards rest),
// at most vmax * dt_s per variable. Fills the outputs. Never produces NaN: non-finite
// targets are ignored (the finger is treated as inactive).
void ikStep(const IkModel& model, IkData& d, const IkSettings& s);

}  // namespace sticky::teleop
