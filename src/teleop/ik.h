// Whole-tree inverse kinematics (thesis §3.4, with the avoidance task of its ch. 4): one
// kinematic tree rooted at the shoulder with five finger chains; 1..5 active fingertip
// position targets (3 rows each); coupled J1/J2 pairs are one variable. Tasks in strict
// priority order, each in the nullspace of all above it (recursive formulation,
// Siciliano & Slotine 1991):
//   0. constraints: a link pair that this step would bring closer than its minimum
//      distance (a fingertip into a known surface, any other link near the table, a
//      fixture or a link it must not touch) is held at that distance, and the palm
//      roll within its limit;
//   1. fingertip targets (damped least squares, singular-region damping);
//   2. palm roll held level (eq. 3.5);
//   3. collision avoidance: a pair within an activation distance may approach only
//      ever more slowly as it closes in (a velocity damper; Maciejewski & Klein 1985
//      put avoidance in the nullspace, Faverjon & Tournassoud 1987 the damper);
//   4. posture (optional, off by default): arm and wrist joints drift towards the start
//      pose.
// Joint limits clamp and clamped joints leave the solve; steps are bounded by the
// joints' velocity limits; a step whose result would make a forbidden contact with the
// IK's known world is not executed at all (the thesis's rule).
//
// The IK's world is what the thesis's robot knew: its own links, and the known
// environment: static scene pieces (table, floor) and bodies the scene names as known
// fixtures. Objects being handled are not in it (MuJoCo's contacts handle them).
//
// Files: ik_model.cpp builds IkModel/IkData; ik_kinematics.cpp the tree FK and
// Jacobians; ik_geometry.cpp distances between the IK's simple shapes; ik_broadphase.cpp
// the list of pairs that may be close; ik_collision.cpp the §3.4 check, the prefilter
// and the near pairs; ik_priority.h the nullspace stack; ik_solve.cpp the control step.
// Nothing allocates after makeIkData.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "teleop/ik_priority.h"
#include "teleop/robot.h"
#include "teleop/scene.h"

namespace sticky::teleop {

// Solver settings, with the defaults the tests, the scenarios and `sticky bench ik` use.
struct IkSettings {
  double dt_s = 0.02;            // control period (50 Hz, thesis §3.5.1); bounds each step
                                 // to vmax * dt_s per variable
  int iterations = 2;            // linearised solves per control step
  // Damping schedule of the fingertip task (singular-region damping, Maciejewski & Klein /
  // Chiaverini): with sigma the smallest singular value of the fingertip Jacobian in the
  // nullspace of level 0 (metres per radian, a few inverse iterations on the Cholesky
  // factor of J J^T),
  //   lambda^2 = lambda_min^2 + (1 - (sigma / sigma0)^2) (lambda_max^2 - lambda_min^2)
  //                                                       if sigma < sigma0,
  //   lambda^2 = lambda_min^2                             otherwise,
  // and J^+ = J^T (J J^T + lambda^2 I)^-1. Away from singularities this is an undamped
  // pseudoinverse to ~1e-8; near them the damping grows smoothly.
  double lambda_min_m = 1e-4;
  double lambda_max_m = 0.02;
  double sigma0_m = 0.01;
  double max_task_step_m = 0.03; // per-tip error clipped to this per iteration (keeps
                                 // the linearisation honest far from a target)
  double roll_gain = 1.0;        // level 2 rate: x2_dot = -roll_gain * roll (per step)
  double tol_m = 2e-6;           // every active tip within this and palm level: no motion
  double roll_tol_rad = 1e-5;
  double roll_limit_rad = 0.3;   // the tips may tip the palm (level 1 is above level 2),
                                 // but never beyond this: a level-0 constraint. Without it
                                 // the hand rolls ~1 rad at the arm's full outward stretch
                                 // to gain 2-5 cm (test_ik_hard "edge of reach");
                                 // >= pi/2: no limit
  int max_halvings = 4;          // step halvings when a step would raise the tip error

  // ---- the known world and the §3.4 rule
  bool check_collisions = true;  // §3.4: a step whose result makes a forbidden contact
                                 // with the known world or between links is not taken
  double penetration_slack_m = 5e-4;  // an existing contact may deepen this much
  bool proximity_prefilter = true;    // skip MuJoCo's collision pass when the conservative
                                      // geometric prefilter proves no checked pair is close
  // Before this wave a refused step was replaced by fallbacks (re-solve with the fingers
  // of the new contact held and their targets dropped; the step with those fingers
  // held; half the step; stage 1 only), so a stalled step still moved the hand, against
  // the thesis's rule. Measured on main ff98d13 with objects in the IK's world: the
  // fallbacks kept the 0.4 m carries going while 83-91% of their steps "stalled"; with
  // objects out of the IK's world and the avoidance task they are not needed (see the
  // module README). Off by default; kept to compare.
  bool stall_fallback = false;
  // Levels 2-4 never move a variable by more than its velocity bound on their own (a
  // nearly vanishing row in the nullspace of the levels above asks for a huge move, and
  // the uniform bound scaling would then shrink the fingertips' step). The pre-wave
  // solver had no such bound (false reproduces it).
  bool bound_each_level = true;
  // An iteration whose every halved trial raises the tip error is solved once more
  // without the palm-roll level (ik_solve.cpp stageSolve): with the roll held at its
  // limit by level 0, that level's leakage made every trial fail, and the hand froze at
  // full reach with no stall (test_ik_avoid). false: no retry, so that freeze comes
  // back (every trial still keeps the roll within its limit).
  bool retry_without_roll = true;
  // An iteration still refused, after a solve in which level 0 held a pair just inside
  // its minimum distance (held at its distance: an equality, which also forbids moving
  // it apart), is solved once more with such pairs (not fingertips on the known world)
  // joining level 0 only if the step would take them deeper; its trials must take no
  // pair over 0.25 mm deeper (ik_solve.cpp nearDeepened). Only after such a refusal: as
  // the rule for every solve it failed other cases (src/teleop/README.md). false: no
  // such retry, and a thumb wedged under the palm stays frozen (test_ik_avoid).
  bool retry_release_held = true;

  // ---- level 0 and 3: contact constraints and avoidance (distances between the IK's
  // simple shapes: capsules, boxes, spheres, planes; see ik_geometry.h)
  bool avoidance = true;          // levels 0 and 3 on (off: the pre-wave solver's tasks)
  double avoid_activation_m = 0.02;  // level 3 acts on pairs closer than this
  double avoid_min_m = 0.0005;    // level 0 keeps a forbidden-capable pair this far apart
  bool avoid_witnesses = true;    // a segment or box link against a box or plane (the
                                  // table, floor, pedestal, torso, palm, little finger's
                                  // metacarpal) keeps, besides its closest point, its core's
                                  // ends or corners within the activation distance as pairs
                                  // of their own (false: the closest point only, about
                                  // which it can turn into the other; proxWitnesses)
  double tip_press_m = 0.0;       // level 0 lets a fingertip go this deep into a known
                                  // surface (0: it settles on the surface)
  double avoid_speed_m = 0.002;   // level 3 (a velocity damper): the approach a pair may
                                  // make per control step at the activation distance (0.1
                                  // m/s at 50 Hz), falling linearly to 0 at its minimum
  double avoid_lambda_m = 1e-3;   // damping of level 0 (rows are metres per radian)
  double avoid_soft_lambda_m = 0.02;  // damping of level 3: its rows are what the levels
                                  // above leave of them, often nearly nothing; heavier
                                  // damping keeps them from asking for large moves
  // ---- level 4: posture
  double posture_gain = 0.0;      // fraction of the arm's and wrist's offset from the start
                                  // pose removed per step in the nullspace of levels 0-3
                                  // (0: off, the default: acting only while the tips move,
                                  // 0.02 left the arm creeping 0.08 rad over 500 s of a
                                  // repeated stroke, test_long_run)
};

// One geom as the IK sees it: a core (point, segment, box or plane) swept by a radius,
// containing the geom (a cylinder is taken as the capsule around it).
struct ProxGeom {
  enum Kind { kPoint, kSegment, kBox, kPlane };
  int geom = -1;
  int node = -1;             // IK node carrying it, -1 = not moved by the IK (world,
                             // known fixtures, pedestal, torso): pose from the scratch data
  Kind kind = kPoint;
  double radius = 0;         // swept radius around the core, m
  double half_len = 0;       // segment half-length along local z, m
  Eigen::Vector3d box_half{0, 0, 0};
  double bound = 0;          // bounding-sphere radius of the whole geom (planes: unused)
  Eigen::Vector3d pos_local{0, 0, 0};       // pose in the node's frame (node >= 0), from
  Eigen::Matrix3d rot_local = Eigen::Matrix3d::Identity();  // the check model, once
};

// A pair of ProxGeoms (indices into IkModel::prox) the IK keeps apart. `surface`: a
// fingertip on the known world (allowed to touch, not to go deeper than tip_press_m);
// otherwise a pair the §3.4 rule forbids to touch.
struct ProxPair {
  int a = -1, b = -1;        // a is moved by the IK (node >= 0)
  bool surface = false;
};

// What the scene tells the IK beyond its geometry.
struct IkWorldSpec {
  // Bodies with joints (objects) that belong to the IK's known world all the same, as
  // fixtures the robot knows (scenario field `known: true`). Static bodies (table,
  // floor, anything welded to the world) are always known; other objects never are.
  std::vector<std::string> known_bodies;
  // Every body in the known world, objects too: the pre-wave world (before issue 11),
  // in which a finger's middle phalanx touching the object it squeezes stalls the IK.
  bool objects_known = false;
};

// The robot tree as flat arrays: nodes in topological order (parent before child).
struct IkModel {
  const mjModel* m = nullptr;    // the scene (not owned; must outlive the IkModel)
  // A copy of the scene for the collision check, with contype/conaffinity set so MuJoCo
  // only generates contacts the §3.4 rule could forbid: no world-world pairs, no
  // fingertip-world and no tip-tip pairs, no pairs of neighbouring fingers, and no geom
  // of a body outside the known world. Same geoms and ids as m.
  mj::ModelPtr check_model;
  RobotView view;
  int nnode = 0;
  std::vector<int> parent;                       // node index, -1 = torso (fixed)
  std::vector<Eigen::Vector3d> pos_local;        // in parent frame, m
  std::vector<Eigen::Matrix3d> rot_local;        // parent <- node
  std::vector<Eigen::Vector3d> axis_local;       // hinge axis in node frame (zero if none)
  std::vector<int> var;                          // variable index, -1 = no joint
  std::vector<int> body;                         // MuJoCo body id of each node
  std::vector<int> joint_parent;                 // nearest ancestor-or-self node with a
                                                 // joint (-1: none); walks a point's chain
  std::vector<uint64_t> chain_joints;            // per node: bit j set for each joint node
                                                 // j on the path root..node (nnode <= 64)
  Eigen::Vector3d base_pos;                      // torso frame in world
  Eigen::Matrix3d base_rot;
  std::array<int, kFingers> tip_node{};          // distal node of each finger
  std::array<Eigen::Vector3d, kFingers> tip_local;  // site position in the distal frame
  int palm_node = -1;
  std::array<std::vector<int>, kFingers> tip_chain;  // joint nodes from root to tip
  // Per set of fingers (bit f: finger f), every node on the paths from the root to the
  // palm and to those fingers' tips, in topological order, and the other nodes (also in
  // topological order): ikForwardChains computes the first, ikForward adds the second.
  std::array<std::vector<int>, 1 << kFingers> chain_nodes, other_nodes;
  std::vector<int> palm_chain;                   // arm joint nodes (vars 0..6) above the palm
  std::array<int, kVars> var_finger{};           // -1 arm/wrist
  std::array<double, kVars> lo{}, hi{}, vmax{};
  std::array<double, kVars> rest{};              // start pose = rest posture
  std::vector<char> body_known;                  // per body: in the IK's known world
                                                 // (robot bodies: 1)
  // Every geom the check model can collide, and the pairs kept apart: the ones MuJoCo
  // would test that the §3.4 rule could forbid (after its parent and exclude filters),
  // then the fingertip-on-known-world pairs (surface).
  std::vector<ProxGeom> prox;
  std::vector<ProxPair> prox_pairs;
  int n_forbid_pairs = 0;                        // prox_pairs[0, n) are forbidden-capable
  std::vector<double> pair_bound;                // per pair: the bounding-sphere radii of
                                                 // a and b summed (b a plane: a's), m
};

// Builds the tree from a scene that holds the robot. Throws std::runtime_error if the
// robot's joints are not simple hinges at their body origins, or a known body is missing.
IkModel makeIkModel(const mjModel* m, const IkWorldSpec& world = {});

constexpr int kMaxRows = 3 * kFingers;
constexpr int kMaxNear = 64;                     // near pairs kept per solve (closest first)
constexpr int kMaxLevelRows = kMaxNear + 1;      // rows of a level: level 0 holds every near
                                                 // pair and the palm roll
using MatJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxRows, kVars>;
using MatA = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxRows, kMaxRows>;
using MatN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxLevelRows, kVars>;
using VecR = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxRows, 1>;
using VecV = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kVars, 1>;
using RowV = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kVars>;
// A writable row of any matrix (a row of a column-major matrix has a stride).
using RowRef = Eigen::Ref<Eigen::Matrix<double, 1, Eigen::Dynamic>, 0, Eigen::InnerStride<>>;

// A pair within the activation distance at the current linearisation point.
struct NearPair {
  int pair = -1;                                 // index into IkModel::prox_pairs
  int witness = -1;                              // -1: the pair's closest points; k >= 0:
                                                 // its k-th core end or box corner
                                                 // (proxWitnesses)
  double dist = 0;                               // signed distance, m (< 0: overlap)
  double min_dist = 0;                           // level 0 keeps it at least this far
  Eigen::Vector3d pa, pb;                        // closest points on a and b, world
  Eigen::Vector3d n;                             // unit normal from b to a, world
  bool inert = false;                            // a and b move as one body this solve (every
                                                 // joint between them locked) and the pair
                                                 // is clear of its minimum: its row is zero
};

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
  bool stalled = false;      // the step was refused: it would make a forbidden contact
  bool constrained = false;  // level 0 pushed apart a pair that was closer than its
                             // minimum distance (only then may the tip error rise: a
                             // target lies inside the known world or beyond a link)
  int clamped = 0;           // variables clamped at a limit during the step
  int iterations_used = 0;
  int refused = 0;           // 1 if an iteration ended the step because every trial of
                             // every solve tried (with the palm-roll level; without it,
                             // where level 0 held the roll; with the holds released,
                             // where level 0 held a shallow pair) raised the tip error,
                             // took the palm roll past its limit or (released) a pair
                             // deeper: the step keeps what the earlier iterations gave,
                             // and the tips may stay off target; else 0
  int roll_dropped = 0;      // iterations taken without the palm-roll level: with it every
                             // trial raised the tip error (ik_solve.cpp, stageSolve)
  int held_released = 0;     // iterations taken with level 0's holds of pairs just inside
                             // their minimum released (joining only if the step would
                             // take them deeper): with the holds every trial failed
  int release_tries = 0;     // solves with the holds released (taken or refused)
  int near_pairs = 0;        // pairs within the activation distance at the last solve (or
                             // the last trial the released retry checked)
  double lambda_m = 0;       // damping of the last fingertip solve
  // ---- kinematics cache (world frame), per node
  std::vector<Eigen::Vector3d> p;
  std::vector<Eigen::Matrix3d> R;
  std::vector<Eigen::Vector3d> axis;             // joint axis in world
  // What the cache holds: the variables it was computed at, and how much of the tree
  // (0 nothing, 1 the nodes of IkModel::chain_nodes[fk_fingers] and those fingers'
  // tips, 2 every node and tip). ikForward and ikForwardChains at the same variables
  // reuse it; computing a node is the same arithmetic either way, so a cache hit gives
  // the same bits as a recomputation.
  std::array<double, kVars> fk_vars{};
  int fk_level = 0;
  int fk_fingers = 0;
  // Per node with a hinge: its rotation at joint_angle (rad), so a joint whose angle
  // is the same bits as last time costs no sin/cos (the same matrix either way).
  std::vector<double> joint_angle;
  std::vector<Eigen::Matrix3d> joint_rot;
  // ---- scratch for the solve (fixed capacity, no allocation)
  MatJ J, Jfree;
  RowV J2, J2free;
  MatN Anear, Afree;                             // near-pair rows, all / free variables
  VecR e;
  VecV dq, dq_free;
  std::array<int, kVars> free_vars{};
  std::array<bool, kVars> fixed{};
  std::array<NearPair, kMaxNear> near{};
  PriorityStack<kMaxLevelRows, kVars> stack;          // the levels of the current solve
  // ---- collision scratch
  mj::DataPtr scratch;                               // data of model.check_model
  struct Contact { int g1, g2; double dist; };
  std::vector<Contact> base_contacts;            // forbidden contacts at the current q
  std::vector<Contact> cand_contacts;
  std::vector<Contact> stall_contacts;           // forbidden contacts of the step that stalled
                                                 // the last ikStep (empty when not stalled)
  std::vector<Eigen::Vector3d> prox_pos;         // shape centres, world (per IkModel::prox)
  std::vector<Eigen::Matrix3d> prox_rot;
  // The broadphase's list of pairs that may be close (ik_broadphase.h).
  struct Broadphase {
    std::vector<int> pairs;                      // prox_pairs indices, ascending
    std::vector<Eigen::Vector3d> at;             // prox_pos when the list was built
    std::vector<Eigen::Vector3d> plane_n;        // prox_rot z axes then (planes: normal)
    double reach_m = 0;                          // distance the list was built for, m
    double want_m = 0;                           // largest distance asked since, m
    bool built = false;                          // false: the next ask builds it
    int builds = 0;                              // lists built so far
  } broad;
  int prefilter_skips = 0;                       // collision passes the prefilter saved
};

IkData makeIkData(const IkModel& model);

// Forward kinematics at vars: fills d.p, d.R, d.axis and d.tip. vars has kVars entries.
// Nothing is recomputed if the cache already holds vars (IkData::fk_level).
void ikForward(const IkModel& model, IkData& d, const double* vars);
// Forward kinematics of the nodes on the paths to the palm and to the tips of the
// fingers in `fingers` (bit f: finger f) only: d.p, d.R, d.axis of those nodes and
// d.tip of those fingers; everything else in the cache is stale until ikForward.
void ikForwardChains(const IkModel& model, IkData& d, const double* vars, int fingers);
// Palm roll at the last ikForward: asin of the world z component of the palm's x axis.
double ikPalmRoll(const IkModel& model, const IkData& d);
// Full 15 x 27 fingertip Jacobian (rows: tip f, xyz at 3f) at the last ikForward.
void ikJacobian(const IkModel& model, IkData& d, Eigen::Ref<Eigen::MatrixXd> J);
// Palm-roll row J2 over the arm variables 0..6 (zero elsewhere) at the last ikForward.
void ikRollJacobian(const IkModel& model, const IkData& d, Eigen::Ref<Eigen::RowVectorXd> J2);
// Adds sign * n^T dp/dvars of the world point p rigidly attached to node (-1: the world,
// nothing added) to row (1 x kVars), at the last ikForward.
void ikAddPointRow(const IkModel& model, const IkData& d, int node, const Eigen::Vector3d& p,
                   const Eigen::Vector3d& n, double sign, RowRef row);

// Copies the non-robot state (objects, known or not) of the live simulation into the
// scratch data used by the collision check. Call once per control step before ikStep.
void ikSyncWorld(const IkModel& model, IkData& d, const mjData* live);

// Forbidden contacts for the robot at vars (§3.4): a non-fingertip robot geom touching
// a geom of the known world, or two robot geoms touching (MuJoCo has already dropped
// parent-child and excluded pairs). Fills `out` and returns its size. Uses the scratch.
int ikForbiddenContacts(const IkModel& model, IkData& d, const double* vars,
                        std::vector<IkData::Contact>& out);

// Conservative proximity test at vars: false only if no forbidden-capable pair is within
// margin_m (then MuJoCo's collision pass cannot report a forbidden contact). Needs the
// scratch data's world geoms current (ikSyncWorld). Runs ikForward at vars.
bool ikMayCollide(const IkModel& model, IkData& d, const double* vars, double margin_m = 1e-4);

// Pairs within activation_m at the last ikForward (closest kMaxNear), into d.near;
// returns how many. Fills d.prox_pos / d.prox_rot.
int ikNearPairs(const IkModel& model, IkData& d, const IkSettings& s);

// One control step: moves d.q towards the active targets (inactive fingers towards rest),
// at most vmax * dt_s per variable. Fills the outputs. Never produces NaN: non-finite
// targets are ignored (the finger is treated as inactive).
void ikStep(const IkModel& model, IkData& d, const IkSettings& s);

}  // namespace sticky::teleop
