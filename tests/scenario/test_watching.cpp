// Issue 12's parts: hidden conditions drawn from the seed and applied to the model,
// the observation channel's rate and delay, the reader's rules (the operator is not
// told the hidden start; a teleop region is the pad's unless a reason is given), and
// the watching operator's re-registration when a finger is not where its touch is.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cloth/cloth_world.h"
#include "scenario/app_setup.h"
#include "scenario/cloth_measures.h"
#include "session/run.h"
#include "session/teleop_session.h"
#include "scenario/observer.h"
#include "scenario/scenario_file.h"
#include "scenario/watching_operator.h"
#include "teleop/teleop_app.h"
#include "test_files.h"
#include "touch/input_error.h"

using namespace sticky;
using namespace sticky::scenario;
using sticky::session::runScenario;

namespace {
// Writes text to this process's file `stem` and returns its path.
std::string writeTemp(const std::string& text, const std::string& stem = "test_watching_tmp") {
  const std::string path = tempPath(stem);
  std::ofstream(path) << text;
  return path;
}

// A pick-and-place with hidden conditions; `extra` is spliced in at the top level.
std::string hiddenTask(const std::string& extra = "", const std::string& operator_block = "") {
  return R"(name: hidden_test
app: teleop
time_limit: 5
random:
  r: [0, 1]
hidden:
  object: pill_bottle
  start: [0.93, -0.29]
  goal_distance: 0.4
  goal_heading_deg: [-180, 180]
  reach: {x: [0.75, 1.10], y: [-0.75, -0.05]}
scene:
  robot: true
  table: true
  objects:
    - {name: pill_bottle, pos: [$start_x, $start_y, 0.66], yaw_deg: $start_yaw_deg}
  region: {center: [0.92, -0.30, 0.78]}
)" + (operator_block.empty() ? std::string(R"(task:
  kind: pick_place
  object: pill_bottle
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [0, 0.028], index: [0, -0.028]}
)")
                             : operator_block) +
         R"(success:
  - {measure: object_goal_distance, object: pill_bottle, goal: [$goal_x, $goal_y], max: 0.04}
)" + extra;
}

std::string loadError(const std::string& text) {
  const auto path = writeTemp(text);
  std::string what;
  try {
    loadScenario(path);
  } catch (const InputError& e) {
    what = e.what();
  }
  std::remove(path.c_str());
  return what;
}
}  // namespace

TEST_CASE("hidden conditions: drawn from the seed within their ranges, goal at the distance and in reach", "[scenario]") {
  const auto path = writeTemp(hiddenTask());
  int errant = 0;
  for (long s = 0; s < 200; ++s) {
    const ScenarioDef d = loadScenario(path, s);
    const auto& v = d.values;
    CHECK(std::abs(v.at("start_x") - 0.93) <= 0.02);
    CHECK(std::abs(v.at("start_y") + 0.29) <= 0.02);
    CHECK(std::abs(v.at("start_yaw_deg")) <= 20);
    CHECK(std::hypot(v.at("goal_x") - v.at("start_x"), v.at("goal_y") - v.at("start_y")) == Approx(0.4));
    CHECK(v.at("goal_x") >= 0.75);
    CHECK(v.at("goal_x") <= 1.10);
    CHECK(v.at("goal_y") >= -0.75);
    CHECK(v.at("goal_y") <= -0.05);
    CHECK(d.hidden.mass_scale >= 0.7);
    CHECK(d.hidden.mass_scale <= 1.4);
    CHECK(d.hidden.friction_scale >= 0.7);
    CHECK(d.hidden.friction_scale <= 1.3);
    CHECK(d.hidden.tip_friction >= 0.8);
    CHECK(d.hidden.tip_friction <= 1.2);
    errant += d.hidden.errant ? 1 : 0;
    // The scene and the operator's goal use the drawn values.
    CHECK(d.scene.objects[0].pos[0] == v.at("start_x"));
    CHECK(d.task->goal[0] == v.at("goal_x"));
  }
  // One seed in five on average: 40 of 200 expected (binomial sd 5.7).
  CHECK(errant >= 20);
  CHECK(errant <= 60);
  // Reproducible; different seeds differ; the file's own random: draws are untouched
  // by the hidden block (their own stream).
  const ScenarioDef a = loadScenario(path, 3), b = loadScenario(path, 3), c = loadScenario(path, 4);
  CHECK(a.values == b.values);
  CHECK(a.values.at("goal_x") != c.values.at("goal_x"));
  std::string text = hiddenTask();
  const auto h0 = text.find("hidden:"), h1 = text.find("scene:");
  std::string plain = text.substr(0, h0) + text.substr(h1);
  for (const char* k : {"$start_x", "$start_y", "$start_yaw_deg"}) plain.replace(plain.find(k), std::string(k).size(), "0");
  for (const char* k : {"$goal_x", "$goal_y", "$goal_x", "$goal_y"}) plain.replace(plain.find(k), std::string(k).size(), "0");
  const auto plain_path = writeTemp(plain, "test_watching_plain");
  CHECK(loadScenario(plain_path, 3).values.at("r") == a.values.at("r"));
  std::remove(plain_path.c_str());
  std::remove(path.c_str());
}

TEST_CASE("hidden conditions: the operator is not told the start; regions are the pad's unless a reason is given",
          "[scenario]") {
  const std::string told = loadError(hiddenTask("", R"(operator:
  - down: {thumb: [$start_x, $start_y]}
  - up: [thumb]
)"));
  CHECK(told.find("not told the hidden start") != std::string::npos);
  CHECK(told.find("operator[0].down.thumb") != std::string::npos);
  std::string wide = hiddenTask();
  wide.replace(wide.find("region: {center: [0.92, -0.30, 0.78]}"), 37, "region: {center: [0.92, -0.30, 0.78], half: [0.3, 0.3]}");
  const std::string unclamped = loadError(wide);
  CHECK(unclamped.find("give half_reason") != std::string::npos);
  std::string fingers = hiddenTask();
  fingers.replace(fingers.find("{thumb: [0, 0.028], index"), 25, "{middle: [0, 0.028], index");
  CHECK(loadError(fingers).find("name the first 2") != std::string::npos);
  std::string grip = hiddenTask();
  grip.replace(grip.find("  kind: pick_place\n"), 18, "  kind: pick_place\n  grip: pinch\n");
  CHECK(loadError(grip).find("grip is for slides") != std::string::npos);
  const std::string fine = loadError(hiddenTask());
  CHECK(fine.empty());
}

TEST_CASE("hidden conditions: the object's mass and friction and the fingertips' friction reach the model",
          "[scenario]") {
  const auto path = writeTemp(hiddenTask());
  const ScenarioDef d = loadScenario(path, 5);
  std::remove(path.c_str());
  teleop::TeleopSettings plain = teleopSettings(d);
  for (auto& o : plain.scene.objects) o.mass_scale = 1, o.friction_scale = 1;
  plain.scene.tip_friction.reset();
  const teleop::TeleopApp varied(teleopSettings(d)), base(plain);
  const mjModel* m = varied.model();
  const mjModel* m0 = base.model();
  const int body = mj_name2id(m, mjOBJ_BODY, "pill_bottle");
  REQUIRE(body > 0);
  CHECK(m->body_mass[body] == Approx(m0->body_mass[body] * d.hidden.mass_scale));
  CHECK(m->body_subtreemass[body] == Approx(m0->body_subtreemass[body] * d.hidden.mass_scale));
  const int g = mj_name2id(m, mjOBJ_GEOM, "pill_bottle");
  CHECK(m->geom_friction[3 * g] == Approx(m0->geom_friction[3 * g] * d.hidden.friction_scale));
  const int tip = mj_name2id(m, mjOBJ_GEOM, "rh_ffdistal");
  CHECK(m->geom_friction[3 * tip] == Approx(d.hidden.tip_friction));
  CHECK(m0->geom_friction[3 * tip] == Approx(1.2));  // the file's value without hidden conditions
}

TEST_CASE("observer: poses are seen at the person's rate and after the person's delay", "[scenario]") {
  ObserveSettings s;
  s.rate_hz = 10;
  s.delay_s = 0.15;
  Observer obs(s);
  std::vector<double> seen_times;
  for (int k = 0; k <= 100; ++k) {  // 2 s of 50 Hz control steps
    const double t = k * 0.02;
    if (obs.due(t)) {
      Observation o;
      o.t_s = t;
      o.objects["thing"] = {t, 0, 0, 0};  // x records when it was true
      obs.record(o);
    }
    const Observation& o = obs.seen(t);
    if (o.t_s < 0) {
      CHECK(t < 0.15 - 1e-9);
      continue;
    }
    CHECK(t - o.t_s >= 0.15 - 1e-9);       // never sooner than the delay
    CHECK(t - o.t_s < 0.15 + 0.1 + 1e-9);  // and never staler than delay + one period
    CHECK(o.objects.at("thing").x == o.t_s);
    if (seen_times.empty() || seen_times.back() != o.t_s) seen_times.push_back(o.t_s);
  }
  REQUIRE(seen_times.size() >= 10);
  for (size_t i = 1; i < seen_times.size(); ++i) CHECK(seen_times[i] - seen_times[i - 1] == Approx(0.1).margin(0.021));
}

namespace {
// A thumb-index pick-and-place of an object "thing", 3 cm each side of it.
TaskDef thumbIndexPickPlace() {
  TaskDef task;
  task.kind = "pick_place";
  task.object = "thing";
  task.goal = {0.3, 0};
  task.fingers = {{"thumb", {0, 0.03}}, {"index", {0, -0.03}}};
  return task;
}
// The pad-sized region 4 cm above a table at 0.66 m, centred over the origin.
touch::Region padRegionOverOrigin() {
  touch::Region region;
  region.center = {0, 0, 0.7};
  region.half_x = 0.0985;
  region.half_y = 0.074;
  return region;
}
}  // namespace

TEST_CASE("watching operator: a finger not where its touch puts it is re-registered, once it has come down",
          "[scenario]") {
  TaskDef task = thumbIndexPickPlace();
  EdgeScrollSettings edge;
  edge.enabled = true;
  edge.hold = 0.015;
  edge.clear = 0.035;
  const touch::Region region = padRegionOverOrigin();
  auto observe = [&](double t, bool swapped) {  // the object at the origin; tips where the touches are (or swapped)
    Observation o;
    o.t_s = t;
    o.objects["thing"] = {0, 0, 0.66, 0};
    const double open = 0.03 + task.open_m;
    o.tips[0] = {0, swapped ? -open : open, 0.7};
    o.tips[1] = {0, swapped ? open : -open, 0.7};
    return o;
  };
  for (bool start_swapped : {false, true}) {
    WatchingOperator op(task, 60, edge);
    int reregister = 0;
    bool pressed = false, swapped = start_swapped;
    for (int k = 0; k < 150; ++k) {  // 3 s
      const double t = k * 0.02;
      for (const auto& e : op.advance(t, region, observe(t, swapped))) {
        if (e.command == "hotkey:reregister") ++reregister, swapped = false;  // the app assigns afresh
        pressed = pressed || (e.frame && e.frame->touches.size() == 2);
      }
    }
    CHECK(pressed);
    CHECK(reregister == (start_swapped ? 1 : 0));
    CHECK(op.reregistrations() == reregister);
  }
}

TEST_CASE("watching operator: fingers_frame object turns the pinch with the yaw it sees; the reader takes world or object",
          "[scenario]") {
  TaskDef task = thumbIndexPickPlace();
  const touch::Region region = padRegionOverOrigin();
  // The object at the origin turned 90 degrees; the tips where the touches put them.
  const auto downPoints = [&](bool object_frame) {
    TaskDef t = task;
    t.fingers_in_object_frame = object_frame;
    WatchingOperator op(t, 60, EdgeScrollSettings{});
    std::vector<std::array<double, 3>> pts;
    for (int k = 0; k < 100 && pts.empty(); ++k) {
      Observation o;
      o.t_s = k * 0.02;
      o.objects["thing"] = {0, 0, 0.66, M_PI / 2};
      for (const auto& e : op.advance(k * 0.02, region, o))
        if (e.frame && e.frame->touches.size() == 2)
          for (const touch::Touch& tc : e.frame->touches) pts.push_back(touch::padToWorld(region, tc.u, tc.v));
    }
    return pts;
  };
  const double r = 0.03 + task.open_m;  // touch-down: open_m outside each contact point
  for (bool object_frame : {false, true}) {
    const auto pts = downPoints(object_frame);
    REQUIRE(pts.size() == 2);
    for (const auto& p : pts) {
      INFO("object frame " << object_frame << ": a touch at " << p[0] << ", " << p[1]);
      // World frame: on the y axis, as given; object frame: turned onto the x axis.
      CHECK(std::abs(object_frame ? p[1] : p[0]) < 1e-6);
      CHECK(std::abs(std::abs(object_frame ? p[0] : p[1]) - r) < 1e-6);
    }
  }
  // The reader: world or object, nothing else.
  const std::string dir = std::string(STICKY_SOURCE_DIR) + "/scenarios/teleop/";
  std::ifstream in(dir + "pick_place_pill_bottle.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const size_t at = text.find("  fingers: {thumb");
  REQUIRE(at != std::string::npos);
  const auto withFrame = [&](const std::string& frame) {
    const std::string path = "test_fingers_frame." + std::to_string(getpid()) + ".yaml";
    std::ofstream(path) << text.substr(0, at) + "  fingers_frame: " + frame + "\n" + text.substr(at);
    return path;
  };
  CHECK(loadScenario(withFrame("object"), 0).task->fingers_in_object_frame);
  CHECK_FALSE(loadScenario(withFrame("world"), 0).task->fingers_in_object_frame);
  CHECK_THROWS_WITH(loadScenario(withFrame("sideways"), 0), Catch::Contains("must be world or object"));
  std::remove(withFrame("world").c_str());
}

TEST_CASE("watching operator: a dragged object that leaves the grip is let go and grasped again, not chased",
          "[scenario]") {
  // A pinch slide 6 cm along +x. The simulated scene: tips where the touches put them,
  // at the grasp height; the object sits midway between them while the drag holds it,
  // and stays where it is once it slips (at slip_at_m of drag), or never slips.
  TaskDef task = thumbIndexPickPlace();
  task.kind = "slide";
  task.grip = "pinch";
  task.goal = {0.06, 0};
  const touch::Region region = padRegionOverOrigin();
  const auto run = [&](double slip_at_m, double* open_at_remaining, double* tips_past_m, bool* regrasped) {
    WatchingOperator op(task, 60, EdgeScrollSettings{});
    std::array<double, 2> obj{0, 0};
    std::vector<std::array<double, 3>> tips;  // thumb, index: world
    bool slipped = false, carried = false, checked = false;
    *open_at_remaining = -1;
    *tips_past_m = 0;
    *regrasped = false;
    for (int k = 0; k < 1000 && !op.done(); ++k) {  // 20 s
      const double t = k * 0.02;
      const std::string phase = op.phaseName();
      if (phase == "carry") carried = true;
      if (phase == "check") checked = true;
      if (checked && phase == "close") *regrasped = true;  // placed and closed again
      if (carried && tips.size() == 2 && !slipped) {
        obj = {0.5 * (tips[0][0] + tips[1][0]), 0.5 * (tips[0][1] + tips[1][1])};
        slipped = obj[0] >= slip_at_m;
      }
      if (carried && phase == "open" && *open_at_remaining < 0) *open_at_remaining = task.goal[0] - obj[0];
      for (const auto& p : tips) *tips_past_m = std::max(*tips_past_m, p[0] - obj[0]);
      Observation o;
      o.t_s = t;
      o.objects["thing"] = {obj[0], obj[1], 0.66, 0};
      for (size_t i = 0; i < tips.size(); ++i) o.tips[i] = tips[i];
      if (tips.size() < 2) o.tips[0] = o.tips[1] = {0, 0, 0.7};
      for (const auto& e : op.advance(t, region, o)) {
        if (!e.frame) continue;
        tips.clear();
        for (const touch::Touch& tc : e.frame->touches) {
          const auto w = touch::padToWorld(region, tc.u, tc.v);
          tips.push_back({w[0], w[1], task.table_z_m + task.grasp_z_m});
        }
      }
    }
  };
  double open_at = 0, past = 0;
  bool regrasped = false;
  run(1e9, &open_at, &past, &regrasped);  // held all the way: opens at the goal
  INFO("held: opened " << open_at << " m short of the goal; tips at most " << past << " m past the object");
  CHECK(open_at >= 0);
  CHECK(open_at <= task.stop_m + 1e-9);
  CHECK_FALSE(regrasped);
  run(0.02, &open_at, &past, &regrasped);  // slips after 2 cm: opens far from the goal, does not chase on
  INFO("slipped: opened " << open_at << " m short of the goal; tips at most " << past << " m past the object");
  CHECK(open_at > 0.03);
  CHECK(past < 0.04);  // the 2.5 cm the grip may lose before the operator lets go, and its delay
  CHECK(regrasped);    // and it grasps the object again where it lies
}

TEST_CASE("watching operator: grasp_center moves the pinch along the object, in its frame; push slides refuse it",
          "[scenario]") {
  TaskDef task = thumbIndexPickPlace();
  task.fingers_in_object_frame = true;
  task.grasp_center = {0.02, 0};  // 2 cm along the object's own x
  const touch::Region region = padRegionOverOrigin();
  WatchingOperator op(task, 60, EdgeScrollSettings{});
  std::vector<std::array<double, 3>> pts;  // thumb, index (registration order)
  for (int k = 0; k < 100 && pts.empty(); ++k) {
    Observation o;
    o.t_s = k * 0.02;
    o.objects["thing"] = {0, 0, 0.66, M_PI / 2};  // turned 90 degrees: its x is world y
    for (const auto& e : op.advance(k * 0.02, region, o))
      if (e.frame && e.frame->touches.size() == 2)
        for (const touch::Touch& tc : e.frame->touches) pts.push_back(touch::padToWorld(region, tc.u, tc.v));
  }
  REQUIRE(pts.size() == 2);
  // Touch-down open_m outside each contact point, along its offset from the centre:
  // the centre at world (0, 0.02); the thumb's +y offset turned to world -x.
  const double r = 0.03 + task.open_m;
  CHECK(pts[0][0] == Approx(-r).margin(1e-6));
  CHECK(pts[0][1] == Approx(0.02).margin(1e-6));
  CHECK(pts[1][0] == Approx(r).margin(1e-6));
  CHECK(pts[1][1] == Approx(0.02).margin(1e-6));
  // The reader: a push slide has no pinch to centre.
  const std::string push = hiddenTask("", R"(task:
  kind: slide
  object: pill_bottle
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [0, 0.028], index: [0, -0.028]}
  grasp_center: [0.01, 0]
)");
  CHECK_THAT(loadError(push), Catch::Contains("grasp_center is for pinches"));
  CHECK(loadError(hiddenTask("", R"(task:
  kind: pick_place
  object: pill_bottle
  goal: [$goal_x, $goal_y]
  fingers: {thumb: [0, 0.028], index: [0, -0.028]}
  grasp_center: [0.01, 0]
)")).empty());
}

TEST_CASE("watching operator: grip pin is a pinch that neither closes nor opens unless told", "[scenario]") {
  const auto task = [](const std::string& extra) {
    const std::string path = writeTemp(hiddenTask("", "task:\n  kind: slide\n  grip: pin\n  object: pill_bottle\n"
                                                      "  goal: [$goal_x, $goal_y]\n  fingers: {thumb: [0, 0.01]}\n" +
                                                          extra));
    const ScenarioDef def = loadScenario(path, 0);
    std::remove(path.c_str());
    return *def.task;
  };
  const TaskDef plain = task("");
  CHECK(plain.grip == "pin");
  CHECK(plain.squeeze_m == 0);
  CHECK(plain.open_m == 0);
  const TaskDef told = task("  squeeze: 0.002\n  open: 0.004\n");
  CHECK(told.squeeze_m == 0.002);
  CHECK(told.open_m == 0.004);
  CHECK_THAT(loadError(hiddenTask("", "task:\n  kind: slide\n  grip: grab\n  object: pill_bottle\n"
                                      "  goal: [$goal_x, $goal_y]\n  fingers: {thumb: [0, 0.01]}\n")),
             Catch::Contains("must be push, pinch or pin"));
}

namespace {
std::vector<nlohmann::json> traceLines(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) out.push_back(nlohmann::json::parse(line));
  return out;
}
const std::string kPickPlace = std::string(STICKY_SOURCE_DIR) + "/scenarios/teleop/pick_place_pill_bottle.yaml";
}  // namespace

TEST_CASE("watching operator: the pill-bottle carry scrolls the pad-sized region 0.4 m and records its hidden draw",
          "[scenario]") {
  const ScenarioDef def = loadScenario(kPickPlace, 0);
  RunOptions o;
  o.trace_path = tempPath("test_watching_trace", ".jsonl");
  const RunResult r = runScenario(def, o);
  const auto lines = traceLines(o.trace_path);
  std::remove(o.trace_path.c_str());
  REQUIRE(lines.size() > 100);
  // The region is the pad's size all run long, and it travels with the carry.
  double carried = 0;
  std::array<double, 2> at_lift{0, 0};
  bool lifted = false;
  for (const auto& l : lines) {
    CHECK(l["region"]["half"][0].get<double>() == Approx(0.0985));
    CHECK(l["region"]["half"][1].get<double>() == Approx(0.0985 * 3 / 4));
    const std::array<double, 2> c{l["region"]["center"][0].get<double>(), l["region"]["center"][1].get<double>()};
    if (l["operator"] == "carry" && !lifted) lifted = true, at_lift = c;
    if (lifted) carried = std::max(carried, std::hypot(c[0] - at_lift[0], c[1] - at_lift[1]));
  }
  INFO("the region moved " << carried << " m during and after the carry");
  CHECK(carried > 0.25);  // a 0.4 m carry on a 0.197 m pad: most of it by scrolling
  // Results: the seed's hidden draw and the operator's account; the run ends after the task.
  CHECK(r.success);
  CHECK(r.hidden.at("mass_scale") == def.hidden.mass_scale);
  CHECK(r.hidden.at("tip_friction") == def.hidden.tip_friction);
  CHECK(r.values.at("goal_x") == def.values.at("goal_x"));
  CHECK(r.operator_stats.at("done_s") > 0);
  CHECK(r.sim_time_s < def.time_limit_s);
  // operator_done: 1 for an operator that finished; the same file cut short of its end
  // (the operator still at work) measures 0.
  const auto finished = [](const RunResult& res) {
    for (const CriterionResult& c : res.criteria)
      if (c.name == "finished") return c.value;
    return -1.0;
  };
  CHECK(finished(r) == 1);
  ScenarioDef cut = def;
  cut.time_limit_s = 5;
  CHECK(finished(runScenario(cut, RunOptions{})) == 0);
  const auto j = nlohmann::json::parse(resultsToJson(r, false));
  CHECK(j.contains("hidden"));
  CHECK(j["operator"]["gave_up"] == 0);
}

TEST_CASE("hidden conditions: an errant touch drives a free finger for its duration only", "[scenario]") {
  std::string text = slurp(kPickPlace);
  text.replace(text.find("  reach:"), 0, "  errant_every: 1\n");
  const auto path = writeTemp(text);
  const ScenarioDef def = loadScenario(path, 2);
  std::remove(path.c_str());
  REQUIRE(def.hidden.errant);
  RunOptions o;
  o.trace_path = tempPath("test_watching_errant", ".jsonl");
  const RunResult r = runScenario(def, o);
  const auto lines = traceLines(o.trace_path);
  std::remove(o.trace_path.c_str());
  CHECK(r.hidden.at("errant_touch") == 1);
  // During the errant touch one more finger has a target than just before it; after
  // it, that finger is free again. (The operator holds 0, 1 or 2 touches.)
  const double t0 = def.hidden.errant_t_s, t1 = t0 + def.hidden.errant_duration_s;
  size_t before = 0, during = 0, after = 0;
  for (const auto& l : lines) {
    const double t = l["t"].get<double>();
    const size_t n = l["targets"].size();
    if (t < t0 && t > t0 - 0.05) before = n;
    if (t > t0 + 0.05 && t < t1 - 0.01) during = std::max(during, n);
    if (t > t1 + 0.05 && t < t1 + 0.1) after = n;
  }
  INFO("errant touch at " << t0 << " s for " << def.hidden.errant_duration_s << " s");
  CHECK(during == before + 1);
  CHECK(after == before);
}

namespace {
// A watched towel slide (grip: pin) with the towel as the hidden draw's object.
std::string towelTask(const std::string& towel = "  towel: {center: [$start_x, $start_y], size: [0.3, 0.3], particles: [24, 24], mass: 0.1}\n",
                      const std::string& kind = "slide") {
  return R"(name: towel_watch_test
app: teleop
time_limit: 5
hidden:
  object: towel
  start: [0.90, -0.33]
  goal_distance: 0.2
  goal_heading_deg: [-20, 20]
scene:
  robot: true
  table: true
)" + towel + R"(  region: {center: [0.86, -0.33, 0.78]}
task:
  kind: )" + kind + R"(
  grip: pin
  object: towel
  goal: [$goal_x, $goal_y]
  grasp_center: [-0.11, 0]
  fingers: {thumb: [-0.02, 0.035], index: [0.01, 0.018]}
  grasp_z: 0.003
success:
  - {measure: centroid_error, goal: [$goal_x - $start_x, $goal_y - $start_y], max: 0.25}
)";
}
}  // namespace

TEST_CASE("watching operator: the towel is an object it sees, at its centroid and turned as its middle row",
          "[scenario]") {
  // The reader: the towel is a slide's object and a hidden draw's, in a scene with one.
  CHECK(loadError(towelTask()).empty());
  CHECK(loadError(towelTask("")).find("no object 'towel' in the scene") != std::string::npos);
  std::string carry = towelTask(R"(  towel: {center: [$start_x, $start_y], size: [0.3, 0.3], particles: [24, 24], mass: 0.1}
)", "pick_place");
  carry.erase(carry.find("  grip: pin\n"), 12);
  CHECK(loadError(carry).find("the towel is a slide's object") != std::string::npos);
  // A draw that would act on nothing is refused: the towel has no heading and no
  // friction of its own; a mass scale may not take it out of the towel's range.
  for (const char* key : {"  heading_deg: 10\n", "  start_yaw_deg: 5\n", "  friction_scale: [0.8, 1.2]\n"}) {
    std::string t = towelTask();
    t.insert(t.find("hidden:\n") + 8, key);
    INFO(key);
    CHECK(loadError(t).find("does not apply to the towel") != std::string::npos);
  }
  {
    std::string t = towelTask();
    t.insert(t.find("hidden:\n") + 8, "  mass_scale: [90, 100]\n");
    t.replace(t.find("mass: 0.1"), 9, "mass: 900");
    CHECK(loadError(t).find("must stay in 1e-6..1e3 kg") != std::string::npos);
  }
  const auto path = writeTemp(towelTask());
  const ScenarioDef d = loadScenario(path, 3);
  std::remove(path.c_str());
  // Its hidden mass is the towel's own.
  REQUIRE(d.scene.towel);
  CHECK(d.hidden.mass_scale != 1.0);
  CHECK(d.scene.towel->mass_kg == Approx(0.1 * d.hidden.mass_scale));
  // Seen where it was laid: its centroid on the table (particle centres one radius
  // above the top), its rows along +x.
  session::TeleopSession s(d);
  const std::optional<Observation> o = s.observe();
  REQUIRE(o);
  REQUIRE(o->objects.count(kTowelObject) == 1);
  const SeenPose p = o->objects.at(kTowelObject);
  CHECK(p.x == Approx(d.values.at("start_x")).margin(1e-5));
  CHECK(p.y == Approx(d.values.at("start_y")).margin(1e-5));
  CHECK(p.z == Approx(0.66 + 0.002).margin(1e-5));
  CHECK(p.yaw == Approx(0).margin(1e-6));
  // A grid turned 30 degrees about its centre is seen turned so, with the same centre.
  cloth::ClothWorld w;
  const float a = static_cast<float>(30 * M_PI / 180), L = 0.3f;
  cloth::GridDef g;
  g.cols = g.rows = 9;
  g.edge_u = {L * std::cos(a), L * std::sin(a), 0};
  g.edge_v = {-L * std::sin(a), L * std::cos(a), 0};
  g.origin = {0.9f - 0.5f * (g.edge_u[0] + g.edge_v[0]), -0.3f - 0.5f * (g.edge_u[1] + g.edge_v[1]), 0.7f};
  REQUIRE(cloth::addGridCloth(w, g).valid());
  const auto q = clothPose(w, 0);
  CHECK(q[0] == Approx(0.9).margin(1e-5));
  CHECK(q[1] == Approx(-0.3).margin(1e-5));
  CHECK(q[2] == Approx(0.7).margin(1e-5));
  CHECK(q[3] == Approx(30 * M_PI / 180).margin(1e-5));
  CHECK(std::isnan(clothPose(w, 1)[0]));  // no such cloth
}

TEST_CASE("watching operator: attempts begun again after a check away from the goal are bounded too",
          "[scenario]") {
  // The check after letting go starts the task again from above when the object lies
  // farther than done_m from the goal. Each new attempt passes through the phases that
  // reset a phase's count of corrections, so the check keeps its own: with done_m
  // beyond reach (0.01 mm) the operator gives up after `retries` new attempts, long
  // before the time limit.
  ScenarioDef def = loadScenario(std::string(STICKY_SOURCE_DIR) + "/scenarios/teleop/slide_pill_bottle_watched.yaml", 0);
  REQUIRE(def.task.has_value());
  def.task->done_m = 1e-5;
  def.task->retries = 2;
  def.time_limit_s = 120;
  const RunResult r = runScenario(def, RunOptions{});
  INFO("corrections " << r.operator_stats.at("corrections") << ", done at " << r.operator_stats.at("done_s")
                      << " s, sim " << r.sim_time_s << " s");
  CHECK(r.operator_stats.at("gave_up") == 1.0);
  // It gave up at the check: two attempts begun again, the third refused.
  CHECK(r.operator_stats.at("failed_checks") == 3);
  CHECK(r.sim_time_s < 100);
}
