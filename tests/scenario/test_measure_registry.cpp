// The measure registry (scenario/measure_registry.h) is the one list of measures: the
// docs' table says the same, and every registered measure is computed by its runner
// (a name registered without its code throws std::logic_error there).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "scenario/measure_registry.h"
#include "session/run.h"
#include "session/session.h"
#include "scenario/scenario_file.h"
#include "test_files.h"

using namespace sticky::scenario;
using sticky::session::runScenario;

namespace {

const char* appName(MeasureApp a) {
  return a == MeasureApp::Cloth ? "cloth" : a == MeasureApp::Teleop ? "teleop" : "both";
}

// A criterion line for measure m that any run satisfies (min far below any value).
std::string anyValue(const MeasureInfo& m, const std::string& object) {
  std::string s = "  - {measure: " + std::string(m.name) + ", min: -1.0e9";
  if (m.needs_object) s += ", object: " + object;
  if (m.needs_goal) s += ", goal: [0.9, -0.3]";
  if (m.needs_along) s += ", along: [0, 0, 1]";
  return s + "}\n";
}

// Runs the file `text` for its time limit; every criterion value is either a number
// or NaN (for a measure that does not apply), never an exception.
RunResult runText(const std::string& text) {
  const std::string path = tempPath("measures");
  { std::ofstream(path) << text; }
  const ScenarioDef def = loadScenario(path);
  std::remove(path.c_str());
  return runScenario(def, RunOptions{});
}

}  // namespace

TEST_CASE("measures: docs/scenarios.md's table lists exactly the registry, in order, with its apps", "[scenario]") {
  const std::string doc = slurp(std::string(STICKY_SOURCE_DIR) + "/docs/scenarios.md");
  const size_t start = doc.find("| measure | app | value |");
  REQUIRE(start != std::string::npos);
  const std::string table = doc.substr(start, doc.find("\n\n", start) - start);  // up to the blank line
  const std::regex row(R"(\n\| `([a-z_]+)` \| ([a-z]+) \|)");
  std::vector<std::pair<std::string, std::string>> rows;
  for (auto it = std::sregex_iterator(table.begin(), table.end(), row); it != std::sregex_iterator(); ++it)
    rows.emplace_back((*it)[1], (*it)[2]);
  REQUIRE(rows.size() == measureRegistry().size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const MeasureInfo& m = measureRegistry()[i];
    INFO("row " << i);
    CHECK(rows[i].first == std::string(m.name));
    CHECK(rows[i].second == appName(m.app));
  }
}

TEST_CASE("measures: every cloth measure is computed in a cloth run", "[scenario]") {
  std::string text = "name: every_cloth_measure\napp: cloth\ntime_limit: 0.1\nscene:\n  cloths:\n    - {particles: [8, 8]}\n"
                     "success:\n";
  int n = 0;
  for (const MeasureInfo& m : measureRegistry())
    if (m.app != MeasureApp::Teleop) text += anyValue(m, ""), ++n;
  const RunResult r = runText(text);
  REQUIRE(static_cast<int>(r.criteria.size()) == n);
  int numbers = 0;
  for (const CriterionResult& c : r.criteria) numbers += std::isfinite(c.value) ? 1 : 0;
  CHECK(numbers >= n - 3);  // centroid_separation (one cloth), layer_gap (nothing over anything) may be NaN
}

TEST_CASE("measures: every teleop measure, and the cloth measures of a towel, are computed in a teleop run",
          "[scenario]") {
  std::string text = "name: every_teleop_measure\napp: teleop\ntime_limit: 0.1\nscene:\n  robot: true\n  table: true\n"
                     "  objects:\n    - {name: pill_bottle, pos: [0.95, -0.30, 0.66]}\n"
                     "  towel: {center: [0.80, -0.40], size: [0.1, 0.1], particles: [6, 6], mass: 0.1}\nsuccess:\n";
  int n = 0;
  for (const MeasureInfo& m : measureRegistry()) text += anyValue(m, "pill_bottle"), ++n;
  const RunResult r = runText(text);
  REQUIRE(static_cast<int>(r.criteria.size()) == n);
  int numbers = 0;
  for (const CriterionResult& c : r.criteria) numbers += std::isfinite(c.value) ? 1 : 0;
  CHECK(numbers >= n - 3);
}

TEST_CASE("measures: a cloth that did not exist at the start measures NaN against the start", "[scenario]") {
  // No cloth at the start (a create-mode scene): the measures of one cloth and those
  // against its start state have nothing to read, and say so with NaN (failing).
  std::string text = "name: no_cloth\napp: cloth\ntime_limit: 0.1\nscene:\n  cloths: []\nsuccess:\n";
  for (const char* m : {"centroid_shift", "rotation_deg", "height_variance_ratio", "fold_fraction", "layer_rank",
                        "min_corner_height"})
    text += anyValue(*findMeasure(m), "");
  text += "  - {measure: centroid_error, goal: [0.1, 0], max: 1}\n";
  const RunResult r = runText(text);
  REQUIRE(r.criteria.size() == 7);
  for (const CriterionResult& c : r.criteria) {
    INFO(c.name);
    CHECK(std::isnan(c.value));
    CHECK_FALSE(c.pass);
  }
}

TEST_CASE("measures: a screwdriver rolled a flat raises its origin 6.5 mm and its centre of mass not at all",
          "[scenario]") {
  // The hexagonal handle (26 mm across flats) lies along x with its axis 13 mm above the
  // table. Rolled 60 degrees about that axis (the next flat down), the origin on the
  // footprint circles the axis: it rises 13 mm (1 - cos 60) = 6.5 mm; the centre of
  // mass, on the axis, stays.
  const std::string path = tempPath("measures_roll");
  {
    std::ofstream(path) << R"(name: roll
app: teleop
time_limit: 1
scene:
  robot: true
  table: true
  objects:
    - {name: screwdriver, pos: [0.9, -0.3, 0.66], yaw_deg: 0}
success:
  - {measure: object_rise, object: screwdriver, min: -1}
  - {measure: object_com_rise, object: screwdriver, min: -1}
)";
  }
  const ScenarioDef def = loadScenario(path);
  std::remove(path.c_str());
  std::unique_ptr<sticky::session::Session> s = sticky::session::makeSession(def);
  CHECK(s->measure(def.criteria[0]) == Approx(0).margin(1e-12));
  CHECK(s->measure(def.criteria[1]) == Approx(0).margin(1e-12));
  const mjModel* m = s->model();
  mjData* d = const_cast<mjData*>(s->data());  // the test poses the object by hand
  const int q = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "screwdriver_free")];
  const double a = M_PI / 3, axis_h = 0.013;
  d->qpos[q + 1] = -0.3 + axis_h * std::sin(a);  // origin = axis - R_x(a) (0, 0, h)
  d->qpos[q + 2] = 0.66 + axis_h - axis_h * std::cos(a);
  d->qpos[q + 3] = std::cos(a / 2);
  d->qpos[q + 4] = std::sin(a / 2);
  d->qpos[q + 5] = d->qpos[q + 6] = 0;
  mj_forward(m, d);
  CHECK(s->measure(def.criteria[0]) == Approx(0.0065).margin(1e-9));
  CHECK(s->measure(def.criteria[1]) == Approx(0).margin(1e-9));
}
