#include "scenario/scenario_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <cctype>
#include <fstream>
#include <set>

#include "cloth/cloth_mode.h"
#include "scenario/expression.h"
#include "scenario/measure_registry.h"
#include "teleop/scene.h"
#include "touch/input_error.h"
#include "touch/text.h"
#include "touch/io/track_yaml.h"
#include "touch/io/yaml_read.h"

namespace sticky::scenario {

using namespace sticky::yamlread;

namespace {

// x in at most 7 significant digits ("1e+300", not 301 digits).
std::string shortNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", x);
  return buf;
}

// Reads scenario numbers: plain numbers or expressions over the drawn values.
struct Reader {
  const std::map<std::string, double>& values;

  double num(const Ctx& c, const YAML::Node& n) const {
    if (!n.IsDefined() || !n.IsScalar()) fail(c, n, "expected a number");
    double x = 0;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      try {
        x = evaluate(n.Scalar(), values);
      } catch (const std::invalid_argument& e) {
        fail(c, n, text::printable(e.what()));
      }
    }
    if (!std::isfinite(x)) fail(c, n, "must be finite");
    return x;
  }
  double numIn(const Ctx& c, const YAML::Node& n, double lo, double hi) const {
    const double x = num(c, n);
    if (x < lo || x > hi)
      fail(c, n, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + shortNumber(x));
    return x;
  }
  double positive(const Ctx& c, const YAML::Node& n) const {
    const double x = num(c, n);
    if (!(x > 0)) fail(c, n, "must be > 0");
    return x;
  }
  template <size_t N>
  std::array<double, N> vec(const Ctx& c, const YAML::Node& n) const {
    if (!n.IsDefined() || !n.IsSequence() || n.size() != N)
      fail(c, n, "expected a list of " + std::to_string(N) + " numbers");
    std::array<double, N> v{};
    for (size_t i = 0; i < N; ++i) v[i] = num(c[i], n[i]);
    return v;
  }
  // A list of N numbers each in [lo, hi] (world coordinates: within kWorld_m).
  template <size_t N>
  std::array<double, N> vecIn(const Ctx& c, const YAML::Node& n, double lo, double hi) const {
    std::array<double, N> v = vec<N>(c, n);
    for (size_t i = 0; i < N; ++i)
      if (v[i] < lo || v[i] > hi) numIn(c[i], n[i], lo, hi);  // throws, naming the element
    return v;
  }
};

// Every length, position and size in a scene lies within this many metres of the
// origin: large enough for any table-top task, small enough that float arithmetic
// in the solvers stays finite (1e300 would become inf as a float).
constexpr double kWorld_m = 100;

// A name printed in verdicts and written to results: no control characters (they
// would reach a terminal), at most 200 bytes. (UTF-8 is checked by the pre-pass.)
std::string label(const Ctx& c, const YAML::Node& n) {
  const std::string s = string(c, n);
  if (s.empty() || s.size() > 200) fail(c, n, "must be 1 to 200 characters");
  for (unsigned char ch : s)
    if (ch < 0x20 || ch == 0x7f) fail(c, n, "must not hold control characters: '" + text::printable(s, 60) + "'");
  return s;
}

// An object name names models/objects/NAME.xml: letters, digits and '_' only (no
// path, nothing a regex or XML would read), and the model must exist.
std::string objectName(const Ctx& c, const YAML::Node& n) {
  const std::string s = string(c, n);
  bool ok = !s.empty() && s.size() <= 64;
  for (char ch : s) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
  if (!ok) fail(c, n, "an object name is 1 to 64 letters, digits or '_', got '" + text::printable(s, 60) + "'");
  const std::string model = teleop::defaultModelsDir() + "/objects/" + s + ".xml";
  if (!std::ifstream(model)) fail(c, n, "no object model '" + s + "' (models/objects/" + s + ".xml)");
  return s;
}

// What a task or a hidden draw is about: an object (as objectName; no model is named
// towel, so no object can be) or the scene's towel (kTowelObject).
std::string taskObjectName(const Ctx& c, const YAML::Node& n) {
  if (n.IsScalar() && n.Scalar() == kTowelObject) return kTowelObject;
  return objectName(c, n);
}

const YAML::Node& need(const Ctx& c, const YAML::Node& parent, const YAML::Node& n, const std::string& key) {
  if (!n.IsDefined()) fail(c, parent, "missing required key '" + key + "'");
  return n;
}

// [x, y, z, angle_deg]: a rotation about a non-zero axis by at most one turn either way.
std::array<double, 4> readAxisAngle(const Reader& r, const Ctx& c, const YAML::Node& n) {
  const auto a = r.vec<4>(c, n);
  if (!(std::fabs(a[3]) <= 360)) fail(c, n, "the angle must be in [-360, 360] degrees");
  if (!(std::hypot(a[0], a[1], a[2]) > 1e-9) || !std::isfinite(std::hypot(a[0], a[1], a[2])))
    fail(c, n, "expected [x, y, z, angle_deg] with a non-zero axis");
  return a;
}

// A cloth of the cloth application, or (towel) the teleop towel, which lies flat on the
// table and takes only its size, resolution, mass, stiffness and tear ratio (towel.cpp).
ClothPiece readCloth(const Reader& r, const Ctx& c, const YAML::Node& n, bool towel = false) {
  if (towel)
    checkKeys(c, n, {"center", "size", "particles", "mass", "tear_ratio", "stiffness"});
  else
    checkKeys(c, n, {"center", "size", "particles", "z", "mass", "tear_ratio", "stiffness", "wrinkles", "fixed", "axisangle"});
  ClothPiece p;
  if (n["center"]) p.center = r.vecIn<2>(c / "center", n["center"], -kWorld_m, kWorld_m);
  if (n["size"]) {
    p.size = r.vec<2>(c / "size", n["size"]);
    if (!(p.size[0] > 0.01 && p.size[1] > 0.01 && p.size[0] <= 20 && p.size[1] <= 20))
      fail(c / "size", n["size"], "sizes must be in (0.01, 20] m");
  }
  if (n["particles"]) {
    const YAML::Node q = n["particles"];
    if (!q.IsSequence() || q.size() != 2) fail(c / "particles", q, "expected [columns, rows]");
    for (size_t i = 0; i < 2; ++i) {
      const long k = integer((c / "particles")[i], q[i]);
      if (k < 2 || k > 512) fail((c / "particles")[i], q[i], "must be in 2..512");
      p.particles[i] = static_cast<int>(k);
    }
  }
  if (n["z"]) p.z = r.numIn(c / "z", n["z"], 0, 10);
  if (n["mass"]) p.mass_kg = r.numIn(c / "mass", n["mass"], 1e-6, 1e3);
  if (n["fixed"]) p.fixed = boolean(c / "fixed", n["fixed"]);
  if (n["axisangle"]) {
    p.axisangle = readAxisAngle(r, c / "axisangle", n["axisangle"]);
    if (n["wrinkles"]) fail(c / "axisangle", n["axisangle"], "a turned cloth cannot have wrinkles (they rise along world z)");
  }
  if (n["tear_ratio"]) p.tear_ratio = r.vecIn<3>(c / "tear_ratio", n["tear_ratio"], 1e-3, 1e6);
  if (n["wrinkles"]) {
    p.wrinkles = r.vec<2>(c / "wrinkles", n["wrinkles"]);
    if (!(p.wrinkles[0] >= 0 && p.wrinkles[0] <= 0.2) || !(p.wrinkles[1] >= 0 && p.wrinkles[1] <= 64) ||
        p.wrinkles[1] != std::floor(p.wrinkles[1]))
      fail(c / "wrinkles", n["wrinkles"], "expected [amplitude in [0, 0.2] m, whole waves in 0..64]");
  }
  if (n["stiffness"]) {
    p.stiffness = r.vec<3>(c / "stiffness", n["stiffness"]);
    for (double s : *p.stiffness)
      if (s < 0 || s > 1) fail(c / "stiffness", n["stiffness"], "each stiffness must be in [0, 1]");
  }
  return p;
}

ShapePiece readShape(const Reader& r, const Ctx& c, const YAML::Node& n) {
  checkKeys(c, n, {"type", "center", "end", "half", "radius", "friction", "static_friction", "axisangle"});
  ShapePiece s;
  s.type = string(c / "type", need(c, n, n["type"], "type"));
  if (s.type != "sphere" && s.type != "box" && s.type != "capsule")
    fail(c / "type", n["type"], "must be sphere, box or capsule");
  s.center = r.vecIn<3>(c / "center", need(c, n, n["center"], "center"), -kWorld_m, kWorld_m);
  if (s.type == "box") {
    s.half = r.vecIn<3>(c / "half", need(c, n, n["half"], "half"), 0, kWorld_m);
    for (double h : s.half)
      if (!(h > 0)) fail(c / "half", n["half"], "half extents must be > 0");
  } else {
    s.radius = r.positive(c / "radius", need(c, n, n["radius"], "radius"));
    if (s.radius > kWorld_m) r.numIn(c / "radius", n["radius"], 0, kWorld_m);
  }
  if (s.type == "capsule") s.end = r.vecIn<3>(c / "end", need(c, n, n["end"], "end"), -kWorld_m, kWorld_m);
  if (n["friction"]) s.friction = r.numIn(c / "friction", n["friction"], 0, 1);
  if (n["static_friction"]) s.static_friction = r.numIn(c / "static_friction", n["static_friction"], 0, 10);
  if (n["axisangle"]) {
    if (s.type != "box") fail(c / "axisangle", n["axisangle"], "only a box is turned (a sphere is round, a capsule has its end)");
    s.axisangle = readAxisAngle(r, c / "axisangle", n["axisangle"]);
  }
  return s;
}

// A map of finger name -> world xy, or -> {on: OBJECT, offset: [dx, dy]}.
void readPoints(const Reader& r, const Ctx& c, const YAML::Node& n, Step& s) {
  if (!n.IsMap() || n.size() == 0) fail(c, n, "expected finger: [x, y] pairs");
  for (const auto& kv : n) {
    const std::string f = key(c, kv.first);
    if (kv.second.IsMap()) {
      checkKeys(c / f, kv.second, {"on", "offset"});
      s.on_object[f] = objectName(c / f / "on", need(c / f, kv.second, kv.second["on"], "on"));
      s.points[f] = kv.second["offset"] ? r.vecIn<2>(c / f / "offset", kv.second["offset"], -kWorld_m, kWorld_m)
                                        : std::array<double, 2>{0, 0};
    } else {
      s.points[f] = r.vecIn<2>(c / f, kv.second, -kWorld_m, kWorld_m);
    }
  }
}

std::vector<std::string> readFingers(const Ctx& c, const YAML::Node& n) {
  std::vector<std::string> out;
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence() || n.size() == 0) fail(c, n, "expected a finger name or a list of them");
  for (size_t i = 0; i < n.size(); ++i) out.push_back(string(c[i], n[i]));
  return out;
}

// A pinch: N fingers touch down around a point (or an object), the first at angle_deg
// and the others spread over an arc of spread_deg centred opposite it (by default
// evenly round the circle), `width` apart across; with close_to they then close to
// that width over `duration`. Read as a `down` step and, when closing, a `move`.
std::vector<Step> readPinch(const Reader& r, const Ctx& ca, const YAML::Node& a, int line) {
  checkKeys(ca, a, {"fingers", "on", "at", "width", "close_to", "angle_deg", "spread_deg", "duration"});
  const std::vector<std::string> fingers = readFingers(ca / "fingers", need(ca, a, a["fingers"], "fingers"));
  if (fingers.size() < 2) fail(ca / "fingers", a["fingers"], "a pinch needs at least two fingers");
  if (std::set<std::string>(fingers.begin(), fingers.end()).size() != fingers.size())
    fail(ca / "fingers", a["fingers"], "a finger is named twice");
  if (a["on"].IsDefined() == a["at"].IsDefined()) fail(ca, a, "give exactly one of 'on' (an object) or 'at' (a point)");
  std::string object;
  std::array<double, 2> at{0, 0};
  if (a["on"]) object = objectName(ca / "on", a["on"]);
  else at = r.vecIn<2>(ca / "at", a["at"], -kWorld_m, kWorld_m);
  const double width = r.numIn(ca / "width", need(ca, a, a["width"], "width"), 1e-3, 2);
  const size_t n = fingers.size();
  const double angle = (a["angle_deg"] ? r.numIn(ca / "angle_deg", a["angle_deg"], -360, 360) : 0) * M_PI / 180;
  const double even = 360.0 * static_cast<double>(n - 2) / static_cast<double>(n);
  const double spread = (a["spread_deg"] ? r.numIn(ca / "spread_deg", a["spread_deg"], 0, 359) : even) * M_PI / 180;
  // Finger k's direction from the centre.
  auto direction = [&](size_t k) {
    double t = angle;
    if (k > 0) t += M_PI + (n > 2 ? spread * (static_cast<double>(k - 1) / static_cast<double>(n - 2) - 0.5) : 0);
    return std::array<double, 2>{std::cos(t), std::sin(t)};
  };
  auto place = [&](Step& s, double w) {
    for (size_t k = 0; k < n; ++k) {
      const auto d = direction(k);
      const std::array<double, 2> off{0.5 * w * d[0], 0.5 * w * d[1]};
      if (object.empty()) {
        s.points[fingers[k]] = {at[0] + off[0], at[1] + off[1]};
      } else {
        s.points[fingers[k]] = off;
        s.on_object[fingers[k]] = object;
      }
    }
  };
  std::vector<Step> out(1);
  out[0].kind = Step::Down;
  out[0].line = line;
  out[0].field = ca.field;
  place(out[0], width);
  if (a["close_to"]) {
    const double to = r.numIn(ca / "close_to", a["close_to"], 0, 2);
    Step close;
    close.kind = Step::Move;
    close.line = line;
    close.field = ca.field;
    close.duration_s = r.numIn(ca / "duration", need(ca, a, a["duration"], "duration"), 0, 3600);
    place(close, to);
    out.push_back(close);
  } else if (a["duration"]) {
    fail(ca / "duration", a["duration"], "a duration needs close_to (how far the pinch closes)");
  }
  return out;
}

Step readStep(const Reader& r, const Ctx& c, const YAML::Node& n) {
  if (!n.IsMap() || n.size() != 1) fail(c, n, "a step is one 'kind: arguments' pair");
  const std::string kind = key(c, n.begin()->first);
  const YAML::Node a = n.begin()->second;
  const Ctx ca = c / kind;
  Step s;
  s.line = n.Mark().line + 1;
  s.field = ca.field;
  auto duration = [&](bool required) {
    if (a["duration"]) s.duration_s = r.numIn(ca / "duration", a["duration"], 0, 3600);
    else if (required) fail(ca, a, "missing required key 'duration'");
  };
  if (kind == "down") {
    s.kind = Step::Down;
    readPoints(r, ca, a, s);
  } else if (kind == "move") {
    s.kind = Step::Move;
    checkKeys(ca, a, {"to", "duration"});
    readPoints(r, ca / "to", need(ca, a, a["to"], "to"), s);
    duration(true);
  } else if (kind == "raise") {
    s.kind = Step::Raise;
    checkKeys(ca, a, {"fingers", "dz", "duration"});
    s.fingers = readFingers(ca / "fingers", need(ca, a, a["fingers"], "fingers"));
    s.dz_m = r.numIn(ca / "dz", need(ca, a, a["dz"], "dz"), -5, 5);
    duration(true);
  } else if (kind == "rotate") {
    s.kind = Step::Rotate;
    checkKeys(ca, a, {"fingers", "about", "angle_deg", "duration"});
    s.fingers = readFingers(ca / "fingers", need(ca, a, a["fingers"], "fingers"));
    s.about = r.vecIn<2>(ca / "about", need(ca, a, a["about"], "about"), -kWorld_m, kWorld_m);
    s.angle_rad = r.numIn(ca / "angle_deg", need(ca, a, a["angle_deg"], "angle_deg"), -720, 720) * M_PI / 180;
    duration(true);
  } else if (kind == "up") {
    s.kind = Step::Up;
    s.fingers = readFingers(ca, a);
  } else if (kind == "wait") {
    s.kind = Step::Wait;
    s.duration_s = r.numIn(ca, a, 0, 3600);
  } else if (kind == "tap") {
    s.kind = Step::Tap;
    s.path = {r.vecIn<2>(ca, a, -kWorld_m, kWorld_m)};
    s.duration_s = 0.1;
  } else if (kind == "stroke") {
    s.kind = Step::Stroke;
    checkKeys(ca, a, {"path", "duration"});
    const YAML::Node p = sequence(ca / "path", need(ca, a, a["path"], "path"));
    if (p.size() < 2) fail(ca / "path", p, "a stroke needs at least two points");
    if (p.size() > 10000) fail(ca / "path", p, "a stroke of more than 10000 points");
    for (size_t i = 0; i < p.size(); ++i) s.path.push_back(r.vecIn<2>((ca / "path")[i], p[i], -kWorld_m, kWorld_m));
    duration(true);
  } else if (kind == "mode") {
    s.kind = Step::Mode;
    s.mode = string(ca, a);
    if (!cloth::clothModeFromName(s.mode)) fail(ca, a, "must be one of " + cloth::clothModeNames());
  } else if (kind == "hotkey") {
    s.kind = Step::Hotkey;
    if (!a.IsMap() || a.size() != 1) fail(ca, a, "expected one 'name: true|false'");
    s.hotkey = key(ca, a.begin()->first);
    if (s.hotkey != "lift" && s.hotkey != "stick_to_top")
      fail(ca / text::printable(s.hotkey, 60), a, "unknown hot-key (known: lift, stick_to_top)");
    s.on = boolean(ca / s.hotkey, a.begin()->second);
  } else if (kind == "tilt") {
    s.kind = Step::Tilt;
    checkKeys(ca, a, {"pitch_deg", "duration"});
    s.pitch_rad = r.numIn(ca / "pitch_deg", need(ca, a, a["pitch_deg"], "pitch_deg"), -90, 90) * M_PI / 180;
    duration(true);
  } else {
    fail(c / text::printable(kind, 60), n, "unknown step '" + text::printable(kind, 60) +
                          "' (known: down, pinch, move, raise, rotate, up, wait, tap, stroke, mode, hotkey, tilt)");
  }
  return s;
}

Criterion readCriterion(const Reader& r, const Ctx& c, const YAML::Node& n, const Budgets& b, const std::string& app) {
  checkKeys(c, n, {"measure", "min", "max", "at", "during", "cloth", "object", "goal", "along", "name"});
  Criterion k;
  k.measure = string(c / "measure", need(c, n, n["measure"], "measure"));
  const MeasureInfo* info = findMeasure(k.measure);
  if (!info)
    fail(c / "measure", n["measure"], "unknown measure '" + text::printable(k.measure, 60) + "' (known: " + measureNames() + ")");
  if (info->app == MeasureApp::Teleop && app != "teleop")
    fail(c / "measure", n["measure"], "'" + k.measure + "' is a measure of app: teleop");
  if (n["min"]) k.min = r.num(c / "min", n["min"]);
  if (n["max"]) k.max = r.num(c / "max", n["max"]);
  if (!k.min && !k.max) fail(c, n, "a criterion needs min or max");
  if (k.min && k.max && *k.min > *k.max) fail(c / "min", n["min"], "min is larger than max");
  if (n["at"]) k.at_s = r.numIn(c / "at", n["at"], 0, 3600);
  if (n["during"]) {
    k.during_s = r.vecIn<2>(c / "during", n["during"], 0, 1e5);
    if ((*k.during_s)[0] > (*k.during_s)[1]) fail(c / "during", n["during"], "the window ends before it starts");
    if (k.at_s) fail(c / "during", n["during"], "give at or during, not both");
  }
  if (n["object"]) k.object = string(c / "object", n["object"]);
  if (info->needs_object && k.object.empty()) fail(c, n, "measure '" + k.measure + "' needs object: NAME");
  if (n["cloth"]) {
    const long i = integer(c / "cloth", n["cloth"]);
    if (i < -1 || i >= b.max_cloths)
      fail(c / "cloth", n["cloth"], "must be -1 (all) or a cloth index below " + std::to_string(b.max_cloths));
    k.cloth = static_cast<int>(i);
  }
  if (n["goal"]) k.goal = r.vecIn<2>(c / "goal", n["goal"], -kWorld_m, kWorld_m);
  else if (info->needs_goal) fail(c, n, "measure '" + k.measure + "' needs goal: [x, y]");
  if (info->needs_along) {
    k.along = r.vec<3>(c / "along", need(c, n, n["along"], "along"));
    const double l = std::hypot(k.along[0], k.along[1], k.along[2]);
    if (!(l > 1e-9) || !std::isfinite(l)) fail(c / "along", n["along"], "expected a non-zero direction [x, y, z]");
    for (double& x : k.along) x /= l;
  } else if (n["along"]) {
    fail(c / "along", n["along"], "along: is for measures with a direction (centroid_shift)");
  }
  k.name = n["name"] ? label(c / "name", n["name"]) : k.measure;
  return k;
}

// Uniform in [lo, hi] from a 64-bit draw: the same on every platform.
double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + (hi - lo) * u;
}

// Fingers must be down before they move, raise, rotate or lift: a script that moves
// a finger it never put down is a mistake, not a no-op.
void checkFingerOrder(const std::string& path, const std::vector<Step>& steps) {
  std::set<std::string> down;
  for (const Step& s : steps) {
    std::vector<std::string> used = s.fingers;
    if (s.kind == Step::Move)
      for (const auto& kv : s.points) used.push_back(kv.first);
    if (s.kind == Step::Move || s.kind == Step::Raise || s.kind == Step::Rotate || s.kind == Step::Up)
      for (const std::string& f : used)
        if (!down.count(f))
          throw InputError(path, s.line, s.field, "finger '" + text::printable(f, 60) + "' is not down (no earlier down or pinch)");
    if (s.kind == Step::Down)
      for (const auto& kv : s.points) down.insert(kv.first);
    if (s.kind == Step::Up)
      for (const std::string& f : s.fingers) down.erase(f);
  }
}

// Samples a raw track asks for, checked against the budget before it is sampled.
void checkTrackBudget(const Ctx& c, const YAML::Node& n, const touch::TrackDef& t, const Budgets& b) {
  const double samples = touch::trackSamples(t);
  if (samples > static_cast<double>(b.max_track_samples))
  {
    char count[32];
    std::snprintf(count, sizeof count, "%.3g", samples);
    fail(c, n, std::string("the track needs ") + count +
                   " samples (rate_hz x length, with the tilt filter's settling), more than the budget of " +
                   std::to_string(b.max_track_samples) + " (--max-samples)");
  }
}

// [lo, hi] with lo <= hi, each in [min, max].
std::array<double, 2> rangeIn(const Reader& r, const Ctx& c, const YAML::Node& n, double min, double max) {
  const auto v = r.vecIn<2>(c, n, min, max);
  if (v[0] > v[1]) fail(c, n, "lo is larger than hi");
  return v;
}

// The hidden conditions' ranges (scenario_def.h HiddenDef); the defaults are issue 12's.
HiddenDef readHidden(const Reader& r, const Ctx& c, const YAML::Node& n) {
  checkKeys(c, n, {"object", "start", "start_yaw_deg", "start_xy", "heading_deg", "goal_distance",
                   "goal_heading_deg", "reach", "mass_scale", "friction_scale", "tip_friction", "errant_every"});
  HiddenDef h;
  h.object = taskObjectName(c / "object", need(c, n, n["object"], "object"));
  h.start = r.vecIn<2>(c / "start", need(c, n, n["start"], "start"), -kWorld_m, kWorld_m);
  if (n["start_yaw_deg"]) h.start_yaw_deg = r.numIn(c / "start_yaw_deg", n["start_yaw_deg"], -360, 360);
  if (n["start_xy"]) h.start_xy_m = r.numIn(c / "start_xy", n["start_xy"], 0, 1);
  if (n["heading_deg"]) h.heading_deg = r.numIn(c / "heading_deg", n["heading_deg"], 0, 180);
  h.goal_distance_m = r.numIn(c / "goal_distance", need(c, n, n["goal_distance"], "goal_distance"), 0, 10);
  if (n["goal_heading_deg"]) h.goal_heading_deg = rangeIn(r, c / "goal_heading_deg", n["goal_heading_deg"], -360, 360);
  if (n["reach"]) {
    const Ctx cr = c / "reach";
    checkKeys(cr, n["reach"], {"x", "y"});
    h.reach_x = rangeIn(r, cr / "x", need(cr, n["reach"], n["reach"]["x"], "x"), -kWorld_m, kWorld_m);
    h.reach_y = rangeIn(r, cr / "y", need(cr, n["reach"], n["reach"]["y"], "y"), -kWorld_m, kWorld_m);
  }
  if (n["mass_scale"]) h.mass_scale = rangeIn(r, c / "mass_scale", n["mass_scale"], 0.01, 100);
  if (n["friction_scale"]) h.friction_scale = rangeIn(r, c / "friction_scale", n["friction_scale"], 0.01, 100);
  if (n["tip_friction"]) h.tip_friction = rangeIn(r, c / "tip_friction", n["tip_friction"], 0.01, 10);
  if (n["errant_every"]) {
    const long k = integer(c / "errant_every", n["errant_every"]);
    if (k < 0 || k > 1000000) fail(c / "errant_every", n["errant_every"], "must be in 0..1000000 (0: no errant touch)");
    h.errant_every = static_cast<int>(k);
  }
  // The towel is laid along +x and has no friction of its own to scale (a contact takes
  // the larger of the two materials'): a draw of either would be recorded but act on
  // nothing, so a file may not ask for one, and the heading drawn is 0.
  if (h.object == kTowelObject) {
    for (const char* k : {"start_yaw_deg", "heading_deg", "friction_scale"})
      if (n[k]) fail(c / k, n[k], std::string(k) + " does not apply to the towel (it is laid along +x; its friction is not drawn)");
    h.heading_deg = 0;
    h.friction_scale = {1, 1};
  }
  return h;
}

// Draws one seed's hidden conditions from their own stream (so adding them leaves the
// file's `random:` draws as they were). The start, heading and goal go into `values`;
// a goal direction is drawn until the goal lies in the reachable area (at most 1000
// draws; then the reader says the area is out of reach).
HiddenDraw drawHidden(const Ctx& c, const YAML::Node& n, const HiddenDef& h, long seed, double time_limit_s,
                      std::map<std::string, double>& values) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed) ^ 0x9e3779b97f4a7c15ull);
  for (const char* name : {"start_x", "start_y", "start_yaw_deg", "goal_x", "goal_y"})
    if (values.count(name)) fail(c, n, std::string("the hidden conditions draw '") + name + "': the random: block must not name it");
  const double x = h.start[0] + uniform(rng, -h.start_xy_m, h.start_xy_m);
  const double y = h.start[1] + uniform(rng, -h.start_xy_m, h.start_xy_m);
  values["start_x"] = x;
  values["start_y"] = y;
  values["start_yaw_deg"] = h.start_yaw_deg + uniform(rng, -h.heading_deg, h.heading_deg);
  bool found = false;
  for (int k = 0; k < 1000 && !found; ++k) {
    const double a = uniform(rng, h.goal_heading_deg[0], h.goal_heading_deg[1]) * M_PI / 180;
    const double gx = x + h.goal_distance_m * std::cos(a), gy = y + h.goal_distance_m * std::sin(a);
    if (gx < h.reach_x[0] || gx > h.reach_x[1] || gy < h.reach_y[0] || gy > h.reach_y[1]) continue;
    values["goal_x"] = gx;
    values["goal_y"] = gy;
    found = true;
  }
  if (!found) fail(c / "reach", n["reach"] ? n["reach"] : n, "no goal at goal_distance in goal_heading_deg lies inside reach");
  HiddenDraw d;
  d.mass_scale = uniform(rng, h.mass_scale[0], h.mass_scale[1]);
  d.friction_scale = uniform(rng, h.friction_scale[0], h.friction_scale[1]);
  d.tip_friction = uniform(rng, h.tip_friction[0], h.tip_friction[1]);
  const double errant_draw = uniform(rng, 0, 1);
  d.errant = h.errant_every > 0 && errant_draw < 1.0 / h.errant_every;
  // Drawn on every seed, so a seed's other draws do not depend on whether it lands.
  d.errant_t_s = uniform(rng, 1.0, std::max(1.0, time_limit_s - 2.0));
  d.errant_duration_s = uniform(rng, 0.1, 0.3);
  d.errant_u = uniform(rng, 0.1, 0.9);
  d.errant_v = uniform(rng, 0.1, 0.9);
  return d;
}

// The operator is never told the hidden start: no `$start_...` in its steps or task.
void checkNotTold(const Ctx& c, const YAML::Node& n) {
  if (n.IsScalar()) {
    if (n.Scalar().find("$start_") != std::string::npos)
      fail(c, n, "the operator is not told the hidden start ('" + text::printable(n.Scalar(), 60) +
                     "'): place fingers relative to the object it sees (on:, or task:)");
    return;
  }
  if (n.IsSequence())
    for (size_t i = 0; i < n.size(); ++i) checkNotTold(c[i], n[i]);
  if (n.IsMap())
    for (const auto& kv : n) checkNotTold(c / (kv.first.IsScalar() ? kv.first.Scalar() : std::string("?")), kv.second);
}

// The watching operator's task (scenario_def.h TaskDef).
TaskDef readTask(const Reader& r, const Ctx& c, const YAML::Node& n) {
  checkKeys(c, n, {"kind", "grip", "object", "goal", "fingers", "fingers_frame", "grasp_center", "approach", "lead",
                   "speed", "stop", "done", "open", "squeeze", "squeeze_step", "grasp_z", "lift", "clear_z", "table_z",
                   "retries", "observe"});
  TaskDef t;
  t.kind = string(c / "kind", need(c, n, n["kind"], "kind"));
  if (t.kind != "slide" && t.kind != "pick_place") fail(c / "kind", n["kind"], "must be slide or pick_place");
  t.object = taskObjectName(c / "object", need(c, n, n["object"], "object"));
  if (t.kind == "slide") t.grasp_z_m = 0;  // slides push at the table unless told
  if (n["grip"]) {
    t.grip = string(c / "grip", n["grip"]);
    if (t.grip != "push" && t.grip != "pinch" && t.grip != "pin")
      fail(c / "grip", n["grip"], "must be push, pinch or pin");
    if (t.kind != "slide") fail(c / "grip", n["grip"], "grip is for slides (a pick_place always pinches)");
  }
  t.goal = r.vecIn<2>(c / "goal", need(c, n, n["goal"], "goal"), -kWorld_m, kWorld_m);
  const YAML::Node f = need(c, n, n["fingers"], "fingers");
  if (!f.IsMap() || f.size() == 0) fail(c / "fingers", f, "expected finger: [dx, dy] pairs");
  const std::vector<std::string> order = {"thumb", "index", "middle", "ring", "little"};
  for (const auto& kv : f) {
    const std::string name = key(c / "fingers", kv.first);
    if (std::find(order.begin(), order.end(), name) == order.end())
      fail(c / "fingers" / name, kv.first, "a finger is thumb, index, middle, ring or little");
    t.fingers[name] = r.vecIn<2>(c / "fingers" / name, kv.second, -1, 1);
  }
  // Registration gives the k-th touch the k-th finger (thumb first, §3.3.1): the task
  // names the first N fingers, so each touch drives the finger it is named after.
  for (size_t k = 0; k < t.fingers.size(); ++k)
    if (!t.fingers.count(order[k]))
      fail(c / "fingers", f, "name the first " + std::to_string(t.fingers.size()) + " of thumb, index, middle, ring, little (touches register in that order)");
  if (n["fingers_frame"]) {
    const std::string frame = string(c / "fingers_frame", n["fingers_frame"]);
    if (frame != "world" && frame != "object") fail(c / "fingers_frame", n["fingers_frame"], "must be world or object");
    t.fingers_in_object_frame = frame == "object";
  }
  if (n["grasp_center"]) {
    if (t.kind == "slide" && t.grip == "push")
      fail(c / "grasp_center", n["grasp_center"],
           "grasp_center is for pinches (pick_place, grip: pinch or pin)");
    t.grasp_center = r.vecIn<2>(c / "grasp_center", n["grasp_center"], -1, 1);
  }
  auto len = [&](const char* k, double& v, double lo, double hi) {
    if (n[k]) v = r.numIn(c / k, n[k], lo, hi);
  };
  if (t.grip == "pin") t.squeeze_m = t.open_m = 0;  // pressed on the top: nothing to close on
  len("approach", t.approach_m, 0, 0.5);
  len("lead", t.lead_m, 0, 0.1);
  len("speed", t.speed_m_s, 0.001, 1);
  len("stop", t.stop_m, 0, 0.5);
  len("done", t.done_m, 0, 0.5);
  len("open", t.open_m, 0, 0.2);
  len("squeeze", t.squeeze_m, 0, 0.1);
  len("squeeze_step", t.squeeze_step_m, 0, 0.05);
  len("grasp_z", t.grasp_z_m, 0, 0.5);
  len("lift", t.lift_m, 0, 0.5);
  len("clear_z", t.clear_z_m, 0, 0.5);
  len("table_z", t.table_z_m, -kWorld_m, kWorld_m);
  if (n["retries"]) {
    const long k = integer(c / "retries", n["retries"]);
    if (k < 0 || k > 100) fail(c / "retries", n["retries"], "must be in 0..100");
    t.retries = static_cast<int>(k);
  }
  if (n["observe"]) {
    const Ctx co = c / "observe";
    checkKeys(co, n["observe"], {"rate_hz", "delay_s"});
    if (n["observe"]["rate_hz"]) t.observe.rate_hz = r.numIn(co / "rate_hz", n["observe"]["rate_hz"], 0.1, 1000);
    if (n["observe"]["delay_s"]) t.observe.delay_s = r.numIn(co / "delay_s", n["observe"]["delay_s"], 0, 10);
  }
  return t;
}

// A task's or hidden draw's object: a scene object by name, or the towel (kTowelObject,
// what the watching operator sees of it: teleop_session.cpp observe).
bool hasTaskObject(const ScenarioDef& d, const std::string& name) {
  if (name == kTowelObject) return d.scene.towel.has_value();
  for (const auto& o : d.scene.objects)
    if (o.name == name) return true;
  return false;
}

}  // namespace

ScenarioDef loadScenario(const std::string& path, std::optional<long> seed, const Budgets& b) {
  const YAML::Node root = loadFile(path, b.yaml);
  const Ctx c{path, ""};
  if (!root.IsMap())
    throw InputError(path, std::max(1, root.Mark().line + 1), "top level",
                     "expected a mapping (name:, app:, scene:, operator:, success: ...)");
  checkKeys(c, root, {"name", "app", "description", "seed", "random", "time_limit", "scene",
                      "operator", "track", "success", "camera", "pad_rate_hz", "ik", "hidden", "task"});
  ScenarioDef d;
  d.file = path;
  d.name = label(c / "name", need(c, root, root["name"], "name"));
  d.app = string(c / "app", need(c, root, root["app"], "app"));
  if (d.app != "cloth" && d.app != "teleop") fail(c / "app", root["app"], "must be cloth or teleop");
  if (root["description"]) d.description = string(c / "description", root["description"]);
  if (root["seed"]) d.seed = integer(c / "seed", root["seed"]);
  if (seed) d.seed = *seed;
  if (d.seed < 0) fail(c / "seed", root["seed"], "must be >= 0");

  // Random values first: everything after may refer to them.
  if (root["random"]) {
    const YAML::Node rn = root["random"];
    if (!rn.IsMap()) fail(c / "random", rn, "expected name: [lo, hi] pairs");
    std::mt19937_64 rng(static_cast<std::uint64_t>(d.seed));
    for (const auto& kv : rn) {  // in file order: adding a value later keeps earlier draws
      const std::string name = key(c / "random", kv.first);
      const Ctx cv = c / "random" / name;
      if (!kv.second.IsSequence() || kv.second.size() != 2) fail(cv, kv.second, "expected [lo, hi]");
      const double lo = number(cv[0], kv.second[0]), hi = number(cv[1], kv.second[1]);
      if (lo > hi) fail(cv, kv.second, "lo is larger than hi");
      d.random[name] = {lo, hi};
      d.values[name] = uniform(rng, lo, hi);
    }
  }
  const Reader r{d.values};
  if (root["time_limit"]) {
    d.time_limit_s = r.numIn(c / "time_limit", root["time_limit"], 0.01, 36000);
    if (d.time_limit_s > b.max_time_limit_s)
      fail(c / "time_limit", root["time_limit"], "more than the budget of " + std::to_string(b.max_time_limit_s) +
                                                     " s (--max-time-limit)");
  }
  // Hidden conditions next: the scene and the criteria refer to their draws.
  if (root["hidden"]) {
    if (d.app != "teleop") fail(c / "hidden", root["hidden"], "hidden conditions are for app: teleop");
    d.hidden_def = readHidden(r, c / "hidden", root["hidden"]);
    d.hidden = drawHidden(c / "hidden", root["hidden"], *d.hidden_def, d.seed, d.time_limit_s, d.values);
  }
  if (root["pad_rate_hz"]) d.pad_rate_hz = r.numIn(c / "pad_rate_hz", root["pad_rate_hz"], 1, 1000);

  if (root["scene"]) {
    const YAML::Node s = root["scene"];
    const Ctx cs = c / "scene";
    checkKeys(cs, s, {"cloths", "shapes", "robot", "table", "objects", "towel", "region", "tear", "contact", "create", "solver", "finger_radius", "touch_plane"});
    if (s["solver"]) {
      const YAML::Node g = s["solver"];
      checkKeys(cs / "solver", g, {"iterations", "substeps", "repulsion"});
      // The thickness, m: at least 0.5 mm (finer than any cloth here), at most 5 cm.
      if (g["repulsion"]) d.scene.repulsion_m = r.numIn(cs / "solver" / "repulsion", g["repulsion"], 5e-4, 0.05);
      if (g["iterations"]) {
        const long k = integer(cs / "solver" / "iterations", g["iterations"]);
        if (k < 1 || k > 1000) fail(cs / "solver" / "iterations", g["iterations"], "must be in 1..1000");
        d.scene.iterations = static_cast<int>(k);
      }
      if (g["substeps"]) {
        const long k = integer(cs / "solver" / "substeps", g["substeps"]);
        if (k < 1 || k > 64) fail(cs / "solver" / "substeps", g["substeps"], "must be in 1..64");
        d.scene.substeps = static_cast<int>(k);
      }
    }
    if (s["finger_radius"]) d.scene.finger_radius_m = r.numIn(cs / "finger_radius", s["finger_radius"], 1e-3, 0.5);
    if (s["create"]) {
      d.scene.create = string(cs / "create", s["create"]);
      if (d.scene.create != "rectangle" && d.scene.create != "outline") fail(cs / "create", s["create"], "must be rectangle or outline");
    }
    if (s["contact"]) {
      d.scene.contact = string(cs / "contact", s["contact"]);
      if (d.scene.contact != "disc" && d.scene.contact != "ellipse") fail(cs / "contact", s["contact"], "must be disc or ellipse");
    }
    if (s["touch_plane"]) {
      d.scene.touch_plane = string(cs / "touch_plane", s["touch_plane"]);
      if (d.scene.touch_plane != "floor" && d.scene.touch_plane != "camera")
        fail(cs / "touch_plane", s["touch_plane"], "must be floor or camera");
      if (d.app != "cloth") fail(cs / "touch_plane", s["touch_plane"], "the touch plane is the cloth app's");
      // The camera plane passes through the camera's lookat: a region centre would be ignored.
      if (d.scene.touch_plane == "camera" && s["region"] && s["region"]["center"])
        fail(cs / "region" / "center", s["region"]["center"],
             "with touch_plane: camera the region is centred on camera.lookat; give the point there");
    }
    if (s["tear"]) {
      d.scene.tear = string(cs / "tear", s["tear"]);
      if (d.scene.tear != "remove" && d.scene.tear != "split") fail(cs / "tear", s["tear"], "must be remove or split");
    }
    // Particles of every cloth and the towel, counted before any is made.
    long particles = 0;
    auto count = [&](const ClothPiece& p, const Ctx& cp, const YAML::Node& n) {
      particles += static_cast<long>(p.particles[0]) * p.particles[1];
      if (particles > b.max_particles)
        fail(cp / "particles", n["particles"] ? n["particles"] : n,
             std::to_string(particles) + " particles so far, more than the budget of " +
                 std::to_string(b.max_particles) + " (--max-particles)");
    };
    if (s["towel"]) {
      d.scene.towel = readCloth(r, cs / "towel", s["towel"], true);
      count(*d.scene.towel, cs / "towel", s["towel"]);
    }
    if (s["cloths"]) {
      const YAML::Node l = sequence(cs / "cloths", s["cloths"]);
      if (static_cast<long>(l.size()) > b.max_cloths)
        fail(cs / "cloths", l, std::to_string(l.size()) + " cloths, more than the budget of " +
                                   std::to_string(b.max_cloths) + " (--max-cloths)");
      for (size_t i = 0; i < l.size(); ++i) {
        d.scene.cloths.push_back(readCloth(r, (cs / "cloths")[i], l[i]));
        count(d.scene.cloths.back(), (cs / "cloths")[i], l[i]);
      }
    }

    if (s["shapes"]) {
      const YAML::Node l = sequence(cs / "shapes", s["shapes"]);
      for (size_t i = 0; i < l.size(); ++i) d.scene.shapes.push_back(readShape(r, (cs / "shapes")[i], l[i]));
    }
    if (s["robot"]) d.scene.robot = boolean(cs / "robot", s["robot"]);
    if (s["table"]) d.scene.table = boolean(cs / "table", s["table"]);
    if (s["objects"]) {
      const YAML::Node l = sequence(cs / "objects", s["objects"]);
      for (size_t i = 0; i < l.size(); ++i) {
        const Ctx co = (cs / "objects")[i];
        checkKeys(co, l[i], {"name", "pos", "yaw_deg", "known"});
        ObjectPiece o;
        o.name = objectName(co / "name", need(co, l[i], l[i]["name"], "name"));
        if (l[i]["pos"]) o.pos = r.vecIn<3>(co / "pos", l[i]["pos"], -kWorld_m, kWorld_m);
        if (l[i]["yaw_deg"]) o.yaw_rad = r.numIn(co / "yaw_deg", l[i]["yaw_deg"], -3600, 3600) * M_PI / 180;
        if (l[i]["known"]) o.known = boolean(co / "known", l[i]["known"]);
        d.scene.objects.push_back(o);
      }
    }
    if (s["region"]) {
      const YAML::Node g = s["region"];
      const Ctx cg = cs / "region";
      checkKeys(cg, g, {"center", "half", "half_reason"});
      touch::Region reg;
      if (g["center"]) reg.center = r.vecIn<3>(cg / "center", g["center"], -kWorld_m, kWorld_m);
      if (g["half"]) {
        const auto h = r.vecIn<2>(cg / "half", g["half"], 0, kWorld_m);
        if (!(h[0] > 0 && h[1] > 0)) fail(cg / "half", g["half"], "half sizes must be > 0");
        reg.half_x = h[0];
        reg.half_y = h[1];
        // Teleop: the region is the pad's active area at 1:1 (control_region.h); a
        // scene that widens it says why, and the results and header carry the reason.
        if (d.app == "teleop") {
          if (!g["half_reason"])
            fail(cg / "half", g["half"], "a teleop region is the pad's size (thesis §3.3.2); give half_reason: to widen it");
          d.region_half_reason = label(cg / "half_reason", g["half_reason"]);
        }
      }
      d.scene.region = reg;
    }
  }
  if (d.app == "cloth" && d.scene.robot) fail(c / "scene" / "robot", root["scene"]["robot"], "a cloth scenario has no robot");
  if (d.app == "teleop" && !d.scene.robot)
    fail(c / "scene", root["scene"] ? root["scene"] : root["app"], "a teleop scenario needs robot: true");
  if (d.scene.towel && !(d.app == "teleop" && d.scene.table))
    fail(c / "scene" / "towel", root["scene"]["towel"], "a towel lies on the table of a teleop scene (table: true)");

  if (root["operator"]) {
    const YAML::Node l = sequence(c / "operator", root["operator"]);
    if (static_cast<long>(l.size()) > b.max_steps)
      fail(c / "operator", l, std::to_string(l.size()) + " steps, more than the budget of " +
                                  std::to_string(b.max_steps) + " (--max-steps)");
    for (size_t i = 0; i < l.size(); ++i) {
      const Ctx ci = (c / "operator")[i];
      if (l[i].IsMap() && l[i].size() == 1 && l[i].begin()->first.IsScalar() &&
          l[i].begin()->first.Scalar() == "pinch") {
        for (Step& s : readPinch(r, ci / "pinch", l[i].begin()->second, l[i].Mark().line + 1))
          d.steps.push_back(s);
      } else {
        d.steps.push_back(readStep(r, ci, l[i]));
      }
    }
  }
  if (static_cast<long>(d.steps.size()) > b.max_steps)
    fail(c / "operator", root["operator"], std::to_string(d.steps.size()) + " steps (pinches count twice), more than the budget of " +
                                               std::to_string(b.max_steps) + " (--max-steps)");
  checkFingerOrder(path, d.steps);
  for (size_t i = 0; i < d.steps.size(); ++i)
    for (const auto& [finger, obj] : d.steps[i].on_object) {
      bool found = false;
      for (const auto& o : d.scene.objects) found = found || o.name == obj;
      if (!found)
        throw InputError(path, d.steps[i].line, d.steps[i].field + (d.steps[i].kind == Step::Down ? "." : ".to.") + finger + ".on",
                         "no object '" + obj + "' in the scene");
    }
  if (root["track"] && root["operator"]) fail(c / "track", root["track"], "give track or operator, not both");
  if (root["task"]) {
    if (d.app != "teleop") fail(c / "task", root["task"], "a watching operator's task is for app: teleop");
    if (root["operator"] || root["track"]) fail(c / "task", root["task"], "give task or operator (or track), not both");
    d.task = readTask(r, c / "task", root["task"]);
    if (!hasTaskObject(d, d.task->object))
      fail(c / "task" / "object", root["task"]["object"], "no object '" + d.task->object + "' in the scene");
    if (d.task->object == kTowelObject && d.task->kind != "slide")
      fail(c / "task" / "object", root["task"]["object"], "the towel is a slide's object (kind: slide)");
  }
  if (d.hidden_def) {
    if (!hasTaskObject(d, d.hidden_def->object))
      fail(c / "hidden" / "object", root["hidden"]["object"], "no object '" + d.hidden_def->object + "' in the scene");
    // The towel's hidden mass is its own (readHidden: it draws no heading or friction).
    if (d.hidden_def->object == kTowelObject) {
      d.scene.towel->mass_kg *= d.hidden.mass_scale;
      if (!(d.scene.towel->mass_kg >= 1e-6 && d.scene.towel->mass_kg <= 1e3))
        fail(c / "hidden" / "mass_scale", root["hidden"]["mass_scale"] ? root["hidden"]["mass_scale"] : root["hidden"],
             "the towel's mass times the drawn scale must stay in 1e-6..1e3 kg");
    }
    if (root["operator"]) checkNotTold(c / "operator", root["operator"]);
    if (root["task"]) checkNotTold(c / "task", root["task"]);
  }
  if (root["track"]) {
    try {
      d.track = touch::trackFromYaml(c / "track", root["track"]);
    } catch (const std::invalid_argument& e) {
      fail(c / "track", root["track"], e.what());
    }
    checkTrackBudget(c / "track", root["track"], *d.track, b);
  }
  if (root["success"]) {
    const YAML::Node l = sequence(c / "success", root["success"]);
    if (l.size() > 1000) fail(c / "success", l, "more than 1000 criteria");
    for (size_t i = 0; i < l.size(); ++i) d.criteria.push_back(readCriterion(r, (c / "success")[i], l[i], b, d.app));
  }
  if (d.criteria.empty()) fail(c / "success", root, "a scenario needs at least one success criterion");
  for (size_t i = 0; i < d.criteria.size(); ++i) {
    const std::string& obj = d.criteria[i].object;
    bool found = obj.empty();
    for (const auto& o : d.scene.objects) found = found || o.name == obj;
    if (!found) fail((c / "success")[i] / "object", root["success"][i]["object"], "no object '" + obj + "' in the scene");
  }

  if (root["ik"]) {
    const YAML::Node g = root["ik"];
    const Ctx ci = c / "ik";
    checkKeys(ci, g, {"pre_wave"});
    if (g["pre_wave"]) d.ik_pre_wave = boolean(ci / "pre_wave", g["pre_wave"]);
    if (d.ik_pre_wave && d.app != "teleop") fail(ci / "pre_wave", g["pre_wave"], "ik settings are for app: teleop");
  }
  if (root["camera"]) {
    const YAML::Node g = root["camera"];
    const Ctx cg = c / "camera";
    checkKeys(cg, g, {"lookat", "distance", "azimuth", "elevation"});
    if (g["lookat"]) d.camera.lookat = r.vecIn<3>(cg / "lookat", g["lookat"], -kWorld_m, kWorld_m);
    if (g["distance"]) d.camera.distance = r.numIn(cg / "distance", g["distance"], 1e-3, 10 * kWorld_m);
    if (g["azimuth"]) d.camera.azimuth_deg = r.numIn(cg / "azimuth", g["azimuth"], -3600, 3600);
    if (g["elevation"]) d.camera.elevation_deg = r.numIn(cg / "elevation", g["elevation"], -90, 90);
  }
  return d;
}

}  // namespace sticky::scenario
