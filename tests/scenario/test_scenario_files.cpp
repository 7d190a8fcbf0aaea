// Scenario files: expressions, seeded values, and malformed files rejected with the
// file, line and field named.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "scenario/expression.h"
#include "scenario/scenario_file.h"
#include "test_files.h"
#include "touch/input_error.h"

using namespace sticky;
using namespace sticky::scenario;

namespace {
std::string tempName() { return tempPath("test_scenario_tmp"); }

std::string writeTemp(const std::string& text, const std::string& name = tempName()) {
  std::ofstream(name) << text;
  return name;
}

const char* kGood = R"(name: ok
app: cloth
random:
  dx: [0.1, 0.2]
time_limit: 2
scene:
  cloths:
    - {center: [0, 0], size: [0.4, 0.4], particles: [10, 10]}
operator:
  - down: {a: [0.0, 0.0]}
  - move: {to: {a: [$dx, 0]}, duration: 1}
  - up: a
success:
  - {measure: centroid_error, goal: [$dx, 0], max: 0.2}
)";
}  // namespace

TEST_CASE("expressions: arithmetic, functions and values", "[scenario]") {
  const std::map<std::string, double> v = {{"a", 2.0}, {"b", 0.5}};
  CHECK(evaluate("1 + 2 * 3", v) == 7);
  CHECK(evaluate("(1 + 2) * 3", v) == 9);
  CHECK(evaluate("-$a + $b", v) == -1.5);
  CHECK(evaluate("$a / 4 - -1", v) == 1.5);
  CHECK(evaluate("cos(0) + sin(deg(90))", v) == Approx(2.0));
  CHECK(evaluate("sqrt(abs(-16))", v) == 4);
  CHECK_THROWS_WITH(evaluate("$c + 1", v), Catch::Contains("unknown value '$c'"));
  CHECK_THROWS_WITH(evaluate("1 +", v), Catch::Contains("expected a number"));
  CHECK_THROWS_WITH(evaluate("(1", v), Catch::Contains("missing ')'"));
  CHECK_THROWS_WITH(evaluate("1 / 0", v), Catch::Contains("division by zero"));
  CHECK_THROWS_WITH(evaluate("foo(1)", v), Catch::Contains("unknown function"));
}

TEST_CASE("scenario files: values are drawn from the seed, reproducibly", "[scenario]") {
  const auto path = writeTemp(kGood);
  const ScenarioDef a = loadScenario(path), b = loadScenario(path);
  const ScenarioDef c = loadScenario(path, 7);
  CHECK(a.values.at("dx") == b.values.at("dx"));
  CHECK(a.values.at("dx") != c.values.at("dx"));
  CHECK(c.seed == 7);
  for (long s = 0; s < 50; ++s) {
    const double dx = loadScenario(path, s).values.at("dx");
    CHECK(dx >= 0.1);
    CHECK(dx <= 0.2);
  }
  // The value reaches the operator and the criterion alike.
  REQUIRE(a.steps.size() == 3);
  CHECK(a.steps[1].points.at("a")[0] == a.values.at("dx"));
  CHECK(a.criteria[0].goal[0] == a.values.at("dx"));
  std::remove(path.c_str());
}

TEST_CASE("scenario files: malformed files name file, line and field", "[scenario]") {
  struct Bad {
    const char* what;
    std::string text;
    int line;
    const char* field;
  };
  const std::string head = "name: x\napp: cloth\n";
  const std::string ok_success = "success:\n  - {measure: finite, min: 1}\n";
  const Bad cases[] = {
      {"unknown top-level key", head + "colour: red\n" + ok_success, 3, "colour"},
      {"missing name", "app: cloth\n" + ok_success, 1, ""},
      {"bad app", "name: x\napp: kitchen\n" + ok_success, 2, "app"},
      {"time limit not a number", head + "time_limit: soon\n" + ok_success, 3, "time_limit"},
      {"time limit negative", head + "time_limit: -1\n" + ok_success, 3, "time_limit"},
      {"unknown scene key", head + "scene:\n  clothes: []\n" + ok_success, 4, "scene.clothes"},
      {"cloth size wrong length", head + "scene:\n  cloths:\n    - {size: [0.4]}\n" + ok_success, 5, "scene.cloths[0].size"},
      {"cloth particles too few", head + "scene:\n  cloths:\n    - {particles: [1, 10]}\n" + ok_success, 5,
       "scene.cloths[0].particles[0]"},
      {"shape of unknown type", head + "scene:\n  shapes:\n    - {type: cone, center: [0, 0, 0]}\n" + ok_success, 5,
       "scene.shapes[0].type"},
      {"box without half", head + "scene:\n  shapes:\n    - {type: box, center: [0, 0, 0]}\n" + ok_success, 5,
       "scene.shapes[0]"},
      {"unknown step", head + "operator:\n  - jump: 3\n" + ok_success, 4, "operator[0].jump"},
      {"move without duration", head + "operator:\n  - move: {to: {a: [0, 0]}}\n" + ok_success, 4,
       "operator[0].move"},
      {"unknown random value", head + "operator:\n  - down: {a: [$nope, 0]}\n" + ok_success, 4,
       "operator[0].down.a[0]"},
      {"bad expression", head + "operator:\n  - wait: 1 +\n" + ok_success, 4, "operator[0].wait"},
      {"random range reversed", head + "random:\n  a: [2, 1]\n" + ok_success, 4, "random.a"},
      {"unknown measure", head + "success:\n  - {measure: happiness, min: 1}\n", 4, "success[0].measure"},
      {"criterion without bounds", head + "success:\n  - {measure: finite}\n", 4, "success[0]"},
      {"teleop measure in a cloth file", head + "success:\n  - {measure: stall_fraction, max: 1}\n", 4,
       "success[0].measure"},
      {"object measure without object",
       "name: x\napp: teleop\nscene:\n  robot: true\nsuccess:\n  - {measure: tip_object_distance, max: 1}\n", 6,
       "success[0]"},
      {"towel with a cloth-only key",
       "name: x\napp: teleop\nscene:\n  robot: true\n  table: true\n  towel: {size: [0.2, 0.2], axisangle: [1, 0, 0, 30]}\n" +
           ok_success,
       6, "scene.towel.axisangle"},
      {"goal distance without goal",
       "name: x\napp: teleop\nscene:\n  robot: true\nsuccess:\n  - {measure: object_goal_distance, object: cup, max: 1}\n",
       6, "success[0]"},
      {"min above max", head + "success:\n  - {measure: finite, min: 2, max: 1}\n", 4, "success[0].min"},
      {"no success criteria", head, 1, "success"},
      {"unknown hot-key", head + "operator:\n  - hotkey: {jump: true}\n" + ok_success, 4, "operator[0].hotkey.jump"},
      {"hot-key not boolean", head + "operator:\n  - hotkey: {lift: maybe}\n" + ok_success, 4, "operator[0].hotkey.lift"},
      {"bad mode", head + "operator:\n  - mode: sleep\n" + ok_success, 4, "operator[0].mode"},
      {"stroke of one point", head + "operator:\n  - stroke: {path: [[0, 0]], duration: 1}\n" + ok_success, 4,
       "operator[0].stroke.path"},
      {"camera elevation out of range", head + "camera: {elevation: 120}\n" + ok_success, 3, "camera.elevation"},
      {"YAML syntax", head + "scene: [\n", 4, ""},
      {"pinch of one finger", head + "operator:\n  - pinch: {fingers: [a], at: [0, 0], width: 0.1}\n" + ok_success, 4,
       "operator[0].pinch.fingers"},
      {"pinch both on and at", head + "operator:\n  - pinch: {fingers: [a, b], at: [0, 0], on: cup, width: 0.1}\n" + ok_success,
       4, "operator[0].pinch"},
      {"pinch duration without close_to",
       head + "operator:\n  - pinch: {fingers: [a, b], at: [0, 0], width: 0.1, duration: 1}\n" + ok_success, 4,
       "operator[0].pinch.duration"},
      {"pinch of zero width", head + "operator:\n  - pinch: {fingers: [a, b], at: [0, 0], width: 0}\n" + ok_success, 4,
       "operator[0].pinch.width"},
      {"pinch on a missing object",
       "name: x\napp: teleop\nscene:\n  robot: true\noperator:\n  - wait: 1\n  - pinch: {fingers: [a, b], on: cup, width: 0.1}\n" +
           ok_success,
       7, "operator[1].pinch.a.on"},
      {"touch plane unknown", head + "scene:\n  touch_plane: wall\n" + ok_success, 4, "scene.touch_plane"},
      {"camera touch plane with a region centre",
       head + "scene:\n  touch_plane: camera\n  region: {center: [0, 0, 0.1], half: [0.3, 0.2]}\n" + ok_success, 5,
       "scene.region.center"},
      {"a sphere turned", head + "scene:\n  shapes:\n    - {type: sphere, center: [0, 0, 0], radius: 0.1, axisangle: [0, 1, 0, 30]}\n" + ok_success,
       5, "scene.shapes[0].axisangle"},
      {"a box turned about no axis",
       head + "scene:\n  shapes:\n    - {type: box, center: [0, 0, 0], half: [1, 1, 1], axisangle: [0, 0, 0, 30]}\n" + ok_success, 5,
       "scene.shapes[0].axisangle"},
      {"a turned cloth with wrinkles",
       head + "scene:\n  cloths:\n    - {axisangle: [0, 1, 0, 30], wrinkles: [0.01, 2]}\n" + ok_success, 5,
       "scene.cloths[0].axisangle"},
      {"static friction negative",
       head + "scene:\n  shapes:\n    - {type: box, center: [0, 0, 0], half: [1, 1, 1], static_friction: -1}\n" + ok_success, 5,
       "scene.shapes[0].static_friction"},
      {"centroid_shift without along", head + "success:\n  - {measure: centroid_shift, min: 0}\n", 4, "success[0]"},
      {"along of zero length", head + "success:\n  - {measure: centroid_shift, along: [0, 0, 0], min: 0}\n", 4,
       "success[0].along"},
      {"along on another measure", head + "success:\n  - {measure: finite, along: [1, 0, 0], min: 1}\n", 4,
       "success[0].along"},
      {"track with bad key time", head + "track:\n  touches:\n    - keys: [[0, 2, 0.5]]\n" + ok_success, 5,
       "track.touches[0].keys[0].u"},
  };
  for (const Bad& b : cases) {
    INFO(b.what);
    const auto path = writeTemp(b.text);
    try {
      loadScenario(path);
      FAIL("accepted");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(e.file() == path);
      CHECK(e.line() == b.line);
      CHECK(e.field() == b.field);
    }
  }
  std::remove(tempName().c_str());
}

TEST_CASE("scenario files: a pinch is a down round its point and a closing move", "[scenario]") {
  const std::string text = R"(name: p
app: teleop
scene:
  robot: true
  table: true
  objects:
    - {name: cup, pos: [0.8, -0.3, 0.66]}
operator:
  - pinch: {fingers: [thumb, index, middle], at: [0.5, -0.2], width: 0.08, angle_deg: 90, spread_deg: 40, close_to: 0.04, duration: 0.5}
  - pinch: {fingers: [a, b], on: cup, width: 0.1}
success:
  - {measure: finite, min: 1}
)";
  const std::string path = writeTemp(text);
  const ScenarioDef d = loadScenario(path);
  std::remove(path.c_str());
  REQUIRE(d.steps.size() == 3);
  const Step& down = d.steps[0];
  const Step& close = d.steps[1];
  CHECK(down.kind == Step::Down);
  CHECK(close.kind == Step::Move);
  CHECK(close.duration_s == 0.5);
  // The thumb at angle 90 (+y), the others spread over 40 degrees centred opposite (-y).
  CHECK(down.points.at("thumb")[0] == Approx(0.5).margin(1e-12));
  CHECK(down.points.at("thumb")[1] == Approx(-0.2 + 0.04));
  const double t1 = (270 - 20) * M_PI / 180, t2 = (270 + 20) * M_PI / 180;
  CHECK(down.points.at("index")[0] == Approx(0.5 + 0.04 * std::cos(t1)));
  CHECK(down.points.at("index")[1] == Approx(-0.2 + 0.04 * std::sin(t1)));
  CHECK(down.points.at("middle")[0] == Approx(0.5 + 0.04 * std::cos(t2)));
  // Closing halves every finger's distance from the centre.
  for (const char* f : {"thumb", "index", "middle"}) {
    const auto& a = down.points.at(f);
    const auto& b = close.points.at(f);
    CHECK(std::hypot(b[0] - 0.5, b[1] + 0.2) == Approx(0.5 * std::hypot(a[0] - 0.5, a[1] + 0.2)));
  }
  // On an object: offsets from it, resolved when the step starts; no closing move.
  const Step& on = d.steps[2];
  CHECK(on.kind == Step::Down);
  CHECK(on.on_object.at("a") == "cup");
  CHECK(on.points.at("a")[0] == Approx(0.05));
  CHECK(on.points.at("b")[0] == Approx(-0.05));
  CHECK(on.points.at("b")[1] == Approx(0).margin(1e-12));
}
