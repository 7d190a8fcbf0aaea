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
};

struct ShapePiece {            // a scene shape the cloth collides with
  std::string type = "box";    // sphere | box | capsule
  Vec3 center{0, 0, 0};        // sphere/box centre; capsule: segment start
  Vec3 end{0, 0, 0};           // capsule segment end
  Vec3 half{0.1, 0.1, 0.1};    // box half extents, m
  double radius = 0.1;         // sphere/capsule radius, m
  double friction = 0.9;
};

struct ObjectPiece {           // a MuJoCo object piece (models/objects/NAME.xml)
  std::string name;
  Vec3 pos{0, 0, 0};           // world position of its footprint centre on the table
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
  std::optional<double> finger_radius_m;    // cloth: sticky / smoothing finger radius
  std::string create = "rectangle";    // cloth: rectangle (§2.2.1) | outline (any closed shape, ch. 4)
  std::string contact = "disc";        // cloth: disc (§2.4.1) | ellipse (a touch's 2Dblb ellipse, ch. 4)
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
  std::string name;                // label in results (default: measure)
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
};

}  // namespace sticky::scenario
