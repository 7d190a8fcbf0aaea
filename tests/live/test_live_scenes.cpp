// The live scenes without a window: every hot-key action does what its help says,
// reset restores the scene, recorded hot-keys read back with their times, and a
// headless replay of frames and keys is deterministic.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "live/key_log.h"
#include "live/replay_video.h"
#include "scenario/scenario_file.h"
#include "session/cloth_session.h"
#include "session/teleop_session.h"
#include "touch/tuio/oscdump_format.h"

using namespace sticky;

namespace {
scenario::ScenarioDef clothDef() { return scenario::loadScenario(STICKY_SOURCE_DIR "/scenarios/cloth/translate.yaml"); }
scenario::ScenarioDef teleopDef() {
  return scenario::loadScenario(STICKY_SOURCE_DIR "/scenarios/teleop/gather_push_book.yaml");
}
touch::TouchFrame oneTouch(double t, double u, double v, std::int64_t uid = 1) {
  touch::TouchFrame f;
  f.t_s = t;
  touch::Touch k;
  k.uid = uid, k.id = static_cast<int>(uid), k.source = "test", k.u = u, k.v = v;
  f.touches.push_back(k);
  return f;
}
}  // namespace

TEST_CASE("cloth scene: mode, lift, stick-to-top, finger size, region, tear threshold and reset keys", "[live]") {
  session::ClothSession s(clothDef());
  for (const char* a : {"mode_create", "mode_manipulate", "mode_pin", "mode_delete_pin", "lift", "stick_to_top",
                        "finger_up", "finger_down", "region_left", "region_right", "region_up", "region_down",
                        "region_grow", "region_shrink", "tear_up", "tear_down", "reset"}) {
    bool bound = false;
    for (const auto& k : s.keys()) bound = bound || k.action == a;
    INFO(a);
    CHECK(bound);
  }
  CHECK_FALSE(s.apply("no_such_action", true));
  s.apply("mode_create", true);
  CHECK(s.app().mode() == cloth::ClothMode::Create);
  s.apply("mode_pin", true);
  CHECK(s.app().mode() == cloth::ClothMode::Pin);
  s.apply("mode_manipulate", true);
  const double x0 = s.region().center[0], a0 = s.region().half_x;
  s.apply("region_right", true);
  CHECK(s.region().center[0] == Approx(x0 + 0.02));
  s.apply("region_grow", true);
  CHECK(s.region().half_x == Approx(a0 * 1.1));
  const float tear0 = s.app().world().model.tear_ratio[0];
  s.apply("tear_up", true);
  CHECK(s.app().world().model.tear_ratio[0] == Approx(tear0 * 1.25f));
  CHECK(s.tearScale() == Approx(1.25));
  // A larger finger catches particles a smaller one misses: touch beside the cloth.
  s.ingest(oneTouch(0, 0.72, 0.5));  // 2 cm right of the cloth's edge (pad 0.7 after the region moved... )
  s.step();
  s.ingest(touch::TouchFrame{});
  s.step();
  s.apply("finger_up", true);
  s.apply("finger_up", true);  // 3 cm -> 4.3 cm
  bool big_status = false;
  for (const auto& l : s.status()) big_status = big_status || (l.first == "finger radius" && l.second == "4.3 cm");
  CHECK(big_status);
  s.apply("lift", true);
  bool lift_on = false;
  for (const auto& l : s.status()) lift_on = lift_on || (l.first == "lift / top only" && l.second == "on / off");
  CHECK(lift_on);
  s.apply("lift", false);
  // y: particle-particle repulsion on (8 mm, the scene names none) and off again.
  const auto repulsionLine = [&] {
    for (const auto& l : s.status())
      if (l.first == "repulsion") return l.second;
    return std::string("(none)");
  };
  CHECK(repulsionLine() == "off");
  s.apply("repulsion", true);
  CHECK(s.app().repulsion() == Approx(0.008f));
  CHECK(repulsionLine() == "8.0 mm");
  s.apply("repulsion", true);
  CHECK(repulsionLine() == "off");
  // Reset: the cloth is back, the tear factor stays applied to the new cloth.
  s.ingest(oneTouch(0.1, 0.5, 0.5));
  for (int k = 0; k < 20; ++k) {
    s.ingest(oneTouch(0.1 + k / 60.0, 0.5 + k * 0.01, 0.5));
    s.step();
  }
  const float moved_x = s.app().positions()[0];
  s.apply("reset", true);
  CHECK(s.app().positions()[0] != moved_x);
  CHECK(s.app().world().model.tear_ratio[0] == Approx(tear0 * 1.25f));
  CHECK(s.app().time() == 0.0);
}

TEST_CASE("cloth scene: v puts the touch plane on the camera's view plane; camera keys turn it; arrows pan", "[live][touch_plane]") {
  session::ClothSession s(clothDef());  // translate.yaml: camera az 90, el -60, lookat (0.05, 0, 0)
  const auto line = [&](const char* name) {
    for (const auto& l : s.status())
      if (l.first == name) return l.second;
    return std::string("(none)");
  };
  const touch::Region level = s.app().region();
  REQUIRE(touch::isLevel(level));
  CHECK(line("touch plane") == "floor");
  CHECK(line("camera") == "az 90 / el -60 deg, 1.30 m");
  // Camera keys alone move only the view.
  s.apply("camera_left", true);
  CHECK(s.camera().azimuth_deg == 85);
  CHECK(touch::isLevel(s.app().region()));
  s.apply("camera_right", true);
  // v: the plane through the lookat facing the camera, 30° from level.
  s.apply("touch_plane", true);
  REQUIRE(s.cameraPlane());
  touch::Region r = s.app().region();
  CHECK(r.center == s.camera().lookat);
  CHECK(touch::regionNormal(r)[2] == Approx(std::cos(M_PI / 6)).margin(1e-12));
  CHECK(line("touch plane") == "camera (tilted 30 deg)");
  // Six Home presses look straight down: the plane is level again, with the thesis's axes.
  for (int k = 0; k < 6; ++k) s.apply("camera_up", true);
  CHECK(s.camera().elevation_deg == -90);
  CHECK(touch::isLevel(s.app().region()));
  s.apply("camera_up", true);  // clamped
  CHECK(s.camera().elevation_deg == -90);
  for (int k = 0; k < 6; ++k) s.apply("camera_down", true);
  // Azimuth turns the plane about the vertical: pad x stays level.
  s.apply("camera_right", true);
  r = s.app().region();
  CHECK(r.axis_u[0] == Approx(std::sin(95 * M_PI / 180)).margin(1e-12));
  CHECK(r.axis_u[2] == 0);
  // Arrows pan the lookat (and so the region) within the plane by 2 cm.
  const auto c0 = r.center;
  s.apply("region_up", true);
  const auto c1 = s.app().region().center;
  CHECK(s.camera().lookat == c1);
  const touch::Axis3 d{c1[0] - c0[0], c1[1] - c0[1], c1[2] - c0[2]};
  CHECK(touch::dot(d, r.axis_v) == Approx(0.02).margin(1e-12));
  CHECK(touch::dot(d, r.axis_u) == Approx(0).margin(1e-12));
  // A finger drag on the tilted plane moves the cloth along the plane's u axis.
  s.ingest(oneTouch(0.1, 0.5, 0.5));
  s.step();
  REQUIRE(s.app().fingers().at(0).stuck > 0);
  const auto f0 = s.app().fingers().at(0).p;
  s.ingest(oneTouch(0.2, 0.6, 0.5));
  s.step();
  const auto f1 = s.app().fingers().at(0).p;
  const touch::Axis3 df{double(f1[0]) - f0[0], double(f1[1]) - f0[1], double(f1[2]) - f0[2]};
  CHECK(touch::dot(df, r.axis_u) == Approx(0.1 * 2 * r.half_x).margin(1e-6));
  // Reset keeps the plane on; v again restores the level region the scene had.
  s.apply("reset", true);
  CHECK_FALSE(touch::isLevel(s.app().region()));
  s.apply("touch_plane", true);
  CHECK_FALSE(s.cameraPlane());
  CHECK(s.app().region().center == level.center);
  CHECK(touch::isLevel(s.app().region()));
  CHECK(line("touch plane") == "floor");
  // Also when the camera's plane was level itself (straight down) and its centre had
  // followed a pan: v restores the scene's level region, not the panned one.
  s.apply("touch_plane", true);
  for (int k = 0; k < 6; ++k) s.apply("camera_up", true);
  s.apply("region_up", true);
  REQUIRE(touch::isLevel(s.app().region()));
  REQUIRE_FALSE(s.app().region().center == level.center);
  s.apply("touch_plane", true);
  CHECK(s.app().region().center == level.center);
}

TEST_CASE("cloth scene of the slope scenario starts on the camera plane, in the ramp's surface", "[live][touch_plane]") {
  session::ClothSession s(scenario::loadScenario(STICKY_SOURCE_DIR "/scenarios/cloth/slope.yaml"));
  CHECK(s.cameraPlane());
  const touch::Axis3 n = touch::regionNormal(s.app().region());
  CHECK(n[0] == Approx(-0.5).margin(1e-12));
  CHECK(n[2] == Approx(std::sqrt(0.75)).margin(1e-12));
  CHECK(s.app().region().center == touch::Axis3{0, 0, 0.25});
}

TEST_CASE("teleop scene: pause stops time, region height keys move it within limits, re-register, reset", "[live]") {
  session::TeleopSession s(teleopDef());
  CHECK(s.dt() == Approx(0.02));
  s.step();
  const double t1 = s.time();
  s.apply("pause", true);
  s.step();
  CHECK(s.time() == t1);
  s.apply("pause", true);
  s.step();
  CHECK(s.time() > t1);
  const double z0 = s.region().center[2];
  s.apply("region_raise", true);
  CHECK(s.region().center[2] == Approx(std::min(z0 + 0.01, s.app().settings().region.z_max_m)));
  for (int k = 0; k < 100; ++k) s.apply("region_lower", true);
  CHECK(s.region().center[2] == Approx(s.app().settings().region.z_min_m));
  // Two touches register as thumb and index; after re-register the same touches
  // register again in uid order (nothing is lost).
  touch::TouchFrame f = oneTouch(0, 0.4, 0.5, 1);
  f.touches.push_back(oneTouch(0, 0.6, 0.5, 2).touches[0]);
  s.ingest(f);
  s.step();
  CHECK(s.app().registration().uid[0] == 1);
  CHECK(s.app().registration().uid[1] == 2);
  s.apply("reregister", true);
  CHECK(s.app().registration().uid[0] == teleop::Registration::kFree);
  s.step();
  CHECK(s.app().registration().uid[0] == 1);
  s.apply("reset", true);
  CHECK(s.time() == 0.0);
}

TEST_CASE("teleop scene: a goal's square lies on the table under the goal, whatever the object's origin", "[live]") {
  // The spongy ball's origin is its centre, 3.5 cm up; the pill bottle's is its base.
  for (const char* file : {"pick_place_spongy_ball.yaml", "pick_place_pill_bottle.yaml"}) {
    INFO(file);
    session::TeleopSession s(scenario::loadScenario(std::string(STICKY_SOURCE_DIR "/scenarios/teleop/") + file, 0));
    const render::Overlay ov = s.overlay();
    int goals = 0;
    for (const render::Overlay::Rect& r : ov.regions) {
      if (!(r.rgba[0] == 0.2f && r.rgba[1] == 1.0f && r.rgba[2] == 0.4f)) continue;  // the goal squares' green
      ++goals;
      CHECK(r.center[2] == Approx(0.661).margin(1e-6));  // the table top (0.66) + 1 mm
    }
    CHECK(goals == 1);
  }
}

TEST_CASE("teleop scene of a towel scenario: the towel is drawn, settles under gravity, and reset lays it afresh", "[live]") {
  session::TeleopSession s(scenario::loadScenario(STICKY_SOURCE_DIR "/scenarios/teleop/fold_towel.yaml"));
  REQUIRE(s.towel() != nullptr);
  const std::vector<float> x0 = s.towel()->world().state.x;
  CHECK(s.overlay().meshes.size() == 1);  // the towel, as in `sticky run` videos
  for (int k = 0; k < 10; ++k) s.step();
  // Stepped with the physics (10 MuJoCo steps a control step): it lies on the table,
  // which carries it (the contacts' impulses), and stays where it was laid.
  CHECK(s.towel()->contact().contacts >= s.towel()->world().model.particles());
  double moved = 0;
  for (size_t i = 0; i < x0.size(); ++i)
    moved = std::max(moved, static_cast<double>(std::fabs(s.towel()->world().state.x[i] - x0[i])));
  CHECK(moved < 1e-4);
  s.apply("reset", true);
  CHECK(s.towel()->world().state.x == x0);
}

TEST_CASE("key log: /sticky/key markers read back with the recording's times", "[live]") {
  using namespace touch::tuio;
  const std::string path = "live_key_log_test.osc";
  {
    std::ofstream out(path);
    const TimeTag t0 = timeTagNow();
    OscMessage start{"/sticky/start", {OscArg::str("test")}};
    OscMessage key{"/sticky/key", {OscArg::str("mode_create"), OscArg::i32(1)}};
    OscMessage up{"/sticky/key", {OscArg::str("lift"), OscArg::i32(0)}};
    OscMessage other{"/tuio/2Dcur", {OscArg::str("fseq"), OscArg::i32(3)}};
    out << formatOscdumpLine(t0, start) << '\n'
        << formatOscdumpLine(timeTagAdd(t0, 0.5), key) << '\n'
        << formatOscdumpLine(timeTagAdd(t0, 0.75), other) << '\n'
        << formatOscdumpLine(timeTagAdd(t0, 1.25), up) << '\n';
  }
  const auto keys = live::readKeyEvents(path);
  REQUIRE(keys.size() == 2);
  CHECK(keys[0].action == "mode_create");
  CHECK(keys[0].down);
  CHECK(keys[0].t_s == Approx(0.5).margin(1e-6));
  CHECK(keys[1].action == "lift");
  CHECK_FALSE(keys[1].down);
  CHECK(keys[1].t_s == Approx(1.25).margin(1e-6));
  std::remove(path.c_str());
}

TEST_CASE("headless replay of frames and hot-keys is deterministic", "[live]") {
  touch::tuio::ReplayResult rec;
  for (int k = 0; k < 60; ++k) rec.frames.push_back(oneTouch(0.2 + k / 60.0, 0.5 + 0.002 * k, 0.5));
  rec.frames.push_back(touch::TouchFrame{});
  rec.frames.back().t_s = 1.3;
  rec.end_s = 1.5;
  std::vector<live::KeyEvent> keys;
  keys.push_back({0.1, "stick_to_top", true});
  session::ClothSession a(clothDef()), b(clothDef());
  const auto ra = live::replayScene(a, rec, keys, {});
  const auto rb = live::replayScene(b, rec, keys, {});
  CHECK(ra.steps == rb.steps);
  CHECK(ra.steps == 90);
  CHECK(a.app().positions() == b.app().positions());
  CHECK(a.app().positions() != session::ClothSession(clothDef()).app().positions());
}
