// A scenario: one task, as read from a YAML file (docs/scenarios.md). It says which
// application runs, what the scene holds (only what the task needs), what the
// scripted operator does, what success means, the time limit and the camera.
// Values may be drawn from the seed: `random:` names uniform ranges, and any number
// in the operator script or the criteria may be written `$name` to use one.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "render/scene_renderer.h"
#include "touch/region.h"
#include "touch/track.h"

namespace sticky::scenario {

using Vec3 = std::array<double, 3>;

// A number that may refer to a random variable ($name); resolved at load time.
struct Number {
  double value = 0;
};

// ---- scene pieces ----
struct ClothPiece {            // a rectangular cloth lying on the floor (or over things)
  std::array<double, 2> center{0, 0};  // world xy of its centre, m
  std::array<double, 2> size{0.4, 0.4};  // extent along x and y, m
  std::array<int, 2> particles{24, 24};  // grid columns (along x) and rows (along y)
  double z = 0.002;                      // height of the cloth plane, m
  double mass_kg = 0.1;
  std::optional<std::array<double, 3>> tear_ratio;  // stretch, shear, bend; default material
  std::optional<std::array<double, 3>> stiffness;
  std::array<double, 2> wrinkles{0, 0};  // [amplitude m, waves across x]: a rippled rest shape
  bool fixed = false;                    // every particle fixed in space (a laundry line of particles)
  // [x, y, z, angle_deg]: the cloth turned about its centre (center, z) by angle_deg
  // about the axis (x, y, z), e.g. laid on a ramp; none = flat (the thesis's).
  std::optional<std::array<double, 4>> axisangle;
};

struct ShapePiece {            // a scene shape the cloth collides with
  std::string type = "box";    // sphere | box | capsule
  Vec3 center{0, 0, 0};        // sphere/box centre; capsule: segment start
  Vec3 end{0, 0, 0};           // capsule segment end
  Vec3 half{0.1, 0.1, 0.1};    // box half extents, m
  double radius = 0.1;         // sphere/capsule radius, m
  double friction = 0.9;
  double static_friction = 0;  // Coulomb's static coefficient (colliders.h); 0 = off
  std::optional<std::array<double, 4>> axisangle;  // box: [x, y, z, angle_deg] about its centre; none = axis-aligned
};

struct ObjectPiece {           // a MuJoCo object piece (models/objects/NAME.xml)
  std::string name;
  Vec3 pos{0, 0, 0};           // world position of its origin: its footprint centre (the ball: its centre)
  double yaw_rad = 0;
  bool known = false;          // a known fixture: in the IK's collision world (teleop/ik.h),
                               // which otherwise holds only the robot, table and floor
};

struct SceneDef {
  std::vector<ClothPiece> cloths;      // oldest first; later cloths lie on top
  std::vector<ShapePiece> shapes;
  bool robot = false;                  // teleop: the SDA10 + Shadow Hand
  bool table = false;
  std::vector<ObjectPiece> objects;
  std::optional<ClothPiece> towel;     // teleop: a Verlet towel on the table (towel.h)
  std::optional<touch::Region> region; // capture / control region (default: the app's)
  std::string tear = "remove";         // cloth: remove (§2.3.5) | split (area kept, ch. 4)
  std::optional<int> iterations, substeps;  // cloth solver (default: the thesis's 5 x 1)
  std::optional<double> repulsion_m;        // cloth: particle-particle repulsion thickness (ch. 4); none = off
  std::optional<double> finger_radius_m;    // cloth: sticky / smoothing finger radius
  std::string create = "rectangle";    // cloth: rectangle (§2.2.1) | outline (any closed shape, ch. 4)
  std::string contact = "disc";        // cloth: disc (§2.4.1) | ellipse (a touch's 2Dblb ellipse, ch. 4)
  // cloth: floor (the thesis's plane z = region z, pad x/y = world x/y) | camera (ch. 4:
  // the plane through the camera's lookat facing the camera, pad x/y = the camera's
  // right/up; see touch/region.h viewPlaneAxes)
  std::string touch_plane = "floor";
};

// ---- the operator ----
// One step of the scripted operator. Steps run one after another; each lasts
// `duration_s` (0 for instantaneous ones). Finger names are the script's own.
struct Step {
  enum Kind {
    Down,      // fingers touch down at world points (at: name -> point)
    Move,      // fingers slide to world points over duration (to: name -> point)
    Raise,     // fingers slide up (dz > 0) or down on the pad, in world metres of lift
    Rotate,    // fingers turn about a world point by angle over duration
    Up,        // fingers lift off
    Wait,      // nothing for duration
    Tap,       // one finger down and up at a world point (pins)
    Stroke,    // one finger draws a path (creation)
    Mode,      // application mode (cloth: create|manipulate|pin|delete_pin|cut|stitch|smooth)
    Hotkey,    // toggles: lift (cloth), stick_to_top (cloth)
    Tilt,      // device pitch ramps to pitch_rad over duration
  } kind = Wait;
  double duration_s = 0;
  std::map<std::string, std::array<double, 2>> points;  // Down: at; Move: to (world xy)
  // Points given relative to an object ({on: NAME, offset: [dx, dy]}): finger -> object;
  // the finger's entry in `points` is then the offset, resolved when the step starts.
  std::map<std::string, std::string> on_object;
  std::vector<std::string> fingers;                     // Raise, Rotate, Up
  double dz_m = 0;                                      // Raise
  std::array<double, 2> about{0, 0};                    // Rotate centre (world xy)
  double angle_rad = 0;                                 // Rotate, counter-clockwise
  std::vector<std::array<double, 2>> path;              // Stroke (world xy); Tap: path[0]
  std::string mode;                                     // Mode
  std::string hotkey;                                   // Hotkey name
  bool on = true;                                       // Hotkey state
  double pitch_rad = 0;                                 // Tilt
  int line = 0;                                         // source line, for messages
  std::string field;                                    // its path in the file, e.g. operator[2].down
};

// ---- success ----
struct Criterion {
  std::string measure;             // see docs/scenarios.md for the list
  std::optional<double> min, max;  // pass if min <= value <= max
  std::optional<double> at_s;      // evaluate at this time (default: the end)
  // Evaluate over a time window: the worst value in it (the smallest if min is
  // given, else the largest), e.g. "lifted above 5 cm for the whole transport".
  std::optional<std::array<double, 2>> during_s;
  std::string object;              // teleop object measures: which object
  int cloth = -1;                  // cloth measures: which cloth (-1 all)
  std::array<double, 2> goal{0, 0};  // centroid_error: the commanded displacement
  std::array<double, 3> along{0, 0, 0};  // centroid_shift: the direction (world; made unit)
  std::string name;                // label in results (default: measure)
};

// The name under which a teleop scene's towel is a task's and a hidden draw's object,
// and what the watching operator sees of it (its centroid and middle row's turn).
inline constexpr const char* kTowelObject = "towel";

// ---- hidden conditions (issue 12) ----
// What a slide or pick-and-place task draws from the seed and never tells the
// operator: where the object starts, its mass and friction, the fingertips' friction,
// and whether an errant touch lands. The goal is drawn too, but it is shown (a person
// sees the target marked on the table). The drawn values are in ScenarioDef::values
// (start_x, start_y, start_yaw_deg, goal_x, goal_y) for the scene and the criteria,
// and in ScenarioDef::hidden for the runner; results record them.
struct HiddenDef {
  std::string object;                         // the task's object (a scene object, or kTowelObject)
  std::array<double, 2> start{0, 0};          // nominal start, world xy, m
  double start_yaw_deg = 0;                   // nominal heading
  double start_xy_m = 0.02;                   // start drawn within +-this on x and y
  double heading_deg = 20;                    // heading drawn within +-this
  double goal_distance_m = 0.2;               // the thesis's: 0.2 m slides, 0.4 m carries
  std::array<double, 2> goal_heading_deg{-180, 180};  // directions drawn from, world
  std::array<double, 2> reach_x{-100, 100}, reach_y{-100, 100};  // goals must lie inside
  std::array<double, 2> mass_scale{0.7, 1.4};
  std::array<double, 2> friction_scale{0.7, 1.3};   // the object's geoms' sliding friction
  std::array<double, 2> tip_friction{0.8, 1.2};     // the fingertips' sliding friction
  int errant_every = 5;                       // one seed in N has an errant touch (0: none)
};

struct HiddenDraw {            // one seed's draw of a HiddenDef
  double mass_scale = 1, friction_scale = 1, tip_friction = 1.2;
  bool errant = false;         // an errant touch: a brief extra contact on the pad
  double errant_t_s = 0, errant_duration_s = 0, errant_u = 0, errant_v = 0;
};

// ---- the watching operator (issue 12) ----
// A task-level operator that sees the scene only through an observation channel with
// a person's rate and delay, places fingers relative to the object it sees, checks
// progress and corrects (watching_operator.h).
struct ObserveSettings {
  double rate_hz = 10;         // how often a pose is seen
  double delay_s = 0.15;       // how late it is seen
};

struct TaskDef {
  std::string kind;            // slide | pick_place
  std::string grip = "push";   // slide: push (fingers behind it) | pinch (dragged along the table)
                               // | pin (fingertips on its top press it to the table and drag
                               // it by friction, thesis fig. 3.8: a pinch with squeeze and
                               // open 0 unless given)
  std::string object;
  std::array<double, 2> goal{0, 0};           // world xy: where the object should end
  // Contact points: finger name -> offset from the object's centre, world xy, in the
  // frame of a push along +x (slides: turned to the push direction; pick_place: as given).
  std::map<std::string, std::array<double, 2>> fingers;
  // Pinches (pick_place, pinch slides): true = `fingers` are in the object's own frame,
  // turned by the yaw the operator sees (until the fingers close; from then on by the
  // yaw seen as they closed, so a turn in the grip does not swing the hand); false =
  // world axes. Push slides keep the push direction's frame.
  bool fingers_in_object_frame = false;
  // Pinches: where on the object the pinch closes, from the object's origin in the
  // frame of `fingers` (the object's own with fingers_frame object). `fingers` are
  // offsets from it, and each finger opens and closes along its offset's direction.
  std::array<double, 2> grasp_center{0, 0};
  double approach_m = 0.03;    // slide: fingers touch down this far behind their contact points
  double lead_m = 0.012;       // slide: fingers aim this far past the seen contact points
  double speed_m_s = 0.06;     // finger speed over the table (push, carry)
  double stop_m = 0.008;       // stop pushing / carrying when the seen object is this near the goal
  double done_m = 0.025;       // after letting go: retry when the object is farther than this
  double clear_z_m = 0.12;     // pick_place: a region this high above the table clears the object
  double open_m = 0.015;       // pick_place: fingers open this far outside their contact points
  double squeeze_m = 0.009;    // pick_place: fingers close this far inside them
  double squeeze_step_m = 0.003;  // pick_place: deeper by this after each slip
  double grasp_z_m = 0.03;     // fingertip height above the table to grasp (push) at, found by
                               // tilt (slides: 0 unless given)
  double lift_m = 0.05;        // pick_place: how far to lift before carrying
  double table_z_m = 0.66;     // the table top (a person sees it)
  int retries = 3;             // corrections per phase before giving up
  ObserveSettings observe;
};

struct ScenarioDef {
  std::string file;                // where it was read from
  std::string name;
  std::string app;                 // cloth | teleop
  std::string description;
  long seed = 0;
  std::map<std::string, std::array<double, 2>> random;  // name -> [lo, hi]
  std::map<std::string, double> values;                 // the drawn values, by name
  double time_limit_s = 10;
  SceneDef scene;
  std::vector<Step> steps;
  std::optional<touch::TrackDef> track;  // raw keyframes instead of (or before) steps
  std::vector<Criterion> criteria;
  render::CameraDef camera;
  double pad_rate_hz = 60;          // the simulated pad's sampling rate
  // teleop: the IK's rule set. Defaults are the thesis's (ik.h); `ik: {pre_wave: true}`
  // asks for the solver before issue 11 (objects in the IK's world, no avoidance, the
  // stall fallbacks), for scripts tuned on it; their headers say so.
  bool ik_pre_wave = false;
  std::optional<HiddenDef> hidden_def;   // teleop slide / pick-and-place tasks
  HiddenDraw hidden;                     // drawn from the seed (defaults without hidden_def)
  std::optional<TaskDef> task;           // the watching operator, instead of steps
  std::string region_half_reason;        // why the scene widens the pad-sized region
};

}  // namespace sticky::scenario
