// Registration, control region (mapping, edge scrolling, tilt) and TeleopApp.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "mujoco_fixture.h"
#include "teleop/control_region.h"
#include "teleop/registration.h"
#include "teleop/teleop_app.h"
#include "touch/track.h"

using namespace sticky::teleop;
namespace mj = sticky::mj;
using sticky::teleop::test::WarningGuard;
using sticky::touch::Touch;
using sticky::touch::TouchFrame;

namespace {

Touch touchAt(std::int64_t uid, double u, double v, double du = 0, double dv = 0) {
  Touch t;
  t.uid = uid;
  t.id = static_cast<std::int32_t>(uid);
  t.source = "test";
  t.u = u;
  t.v = v;
  t.du = du;
  t.dv = dv;
  return t;
}

TouchFrame frameOf(double t, std::vector<Touch> touches, std::optional<double> tilt = {}) {
  TouchFrame f;
  f.t_s = t;
  f.touches = std::move(touches);
  f.tilt_rad = tilt;
  return f;
}

// Region positions are sums of a few products: exact to rounding.
constexpr double kMapTol_m = 1e-12;

}  // namespace

TEST_CASE("registration: arrival order thumb..little, release frees, first free is taken", "[registration]") {
  Registration r;
  updateRegistration(r, frameOf(0, {touchAt(10, .5, .5), touchAt(11, .6, .5), touchAt(12, .7, .5)}));
  CHECK(fingerOfTouch(r, 10) == kThumb);
  CHECK(fingerOfTouch(r, 11) == kIndex);
  CHECK(fingerOfTouch(r, 12) == kMiddle);
  CHECK(r.uid[kRing] == Registration::kFree);
  // The index touch lifts: its finger is free; ring and little stay free.
  updateRegistration(r, frameOf(0.1, {touchAt(10, .5, .5), touchAt(12, .7, .5)}));
  CHECK(r.uid[kIndex] == Registration::kFree);
  CHECK(fingerOfTouch(r, 12) == kMiddle);
  // A new touch takes the first free finger (index), the next one the ring.
  updateRegistration(r, frameOf(0.2, {touchAt(10, .5, .5), touchAt(12, .7, .5), touchAt(13, .4, .4),
                                      touchAt(14, .3, .3)}));
  CHECK(fingerOfTouch(r, 13) == kIndex);
  CHECK(fingerOfTouch(r, 14) == kRing);
  // Six touches: the sixth is ignored until one lifts.
  updateRegistration(r, frameOf(0.3, {touchAt(10, .5, .5), touchAt(12, .7, .5), touchAt(13, .4, .4),
                                      touchAt(14, .3, .3), touchAt(15, .2, .2), touchAt(16, .1, .1)}));
  CHECK(fingerOfTouch(r, 15) == kLittle);
  CHECK(fingerOfTouch(r, 16) == -1);
  updateRegistration(r, frameOf(0.4, {touchAt(12, .7, .5), touchAt(13, .4, .4), touchAt(14, .3, .3),
                                      touchAt(15, .2, .2), touchAt(16, .1, .1)}));
  CHECK(fingerOfTouch(r, 16) == kThumb);
  updateRegistration(r, frameOf(0.5, {}));
  for (auto uid : r.uid) CHECK(uid == Registration::kFree);
}

TEST_CASE("touches map to the right world points in the control region", "[region]") {
  RegionSettings s;
  const ControlRegion cr = makeControlRegion(s);
  CHECK(cr.region.half_y == Approx(s.half_x_m * 3.0 / 4.0));  // clamped to the pad's aspect
  const auto& c = cr.region.center;
  auto at = [&](double u, double v) { return touchTarget(cr, s, touchAt(1, u, v)); };
  const auto mid = at(0.5, 0.5), tl = at(0, 0), br = at(1, 1);
  CHECK(std::abs(mid[0] - c[0]) < kMapTol_m);
  CHECK(std::abs(mid[1] - c[1]) < kMapTol_m);
  CHECK(std::abs(mid[2] - s.center[2]) < kMapTol_m);  // table-top height by default
  // Top-left of the pad: -x, +y (up on the pad is away from the operator).
  CHECK(std::abs(tl[0] - (c[0] - cr.region.half_x)) < kMapTol_m);
  CHECK(std::abs(tl[1] - (c[1] + cr.region.half_y)) < kMapTol_m);
  CHECK(std::abs(br[0] - (c[0] + cr.region.half_x)) < kMapTol_m);
  CHECK(std::abs(br[1] - (c[1] - cr.region.half_y)) < kMapTol_m);
  RegionSettings raised = s;
  raised.target_z_offset_m = 0.01;
  CHECK(touchTarget(cr, raised, touchAt(1, .5, .5))[2] == Approx(s.center[2] + 0.01));
}

TEST_CASE("edge scrolling: dwell over 0.5 s, along the last non-zero velocity, stops on lift or leaving", "[region]") {
  RegionSettings s;
  ControlRegion cr = makeControlRegion(s);
  const auto c0 = cr.region.center;
  const double dt = 0.02;
  double t = 0;
  // The finger arrives in the right margin moving right and up-ish (du > 0, dv < 0),
  // then rests there (du = dv = 0): the last non-zero velocity is the arrival's.
  updateControlRegion(cr, s, frameOf(t, {touchAt(1, 0.99, 0.45, 0.8, -0.4)}), t, dt);
  t += dt;
  TouchFrame resting = frameOf(t, {touchAt(1, 0.99, 0.45, 0, 0)});
  int started = -1;  // control step (time = step * dt) at which scrolling began
  for (int i = 1; i < 100 && started < 0; ++i) {
    t = i * dt;
    updateControlRegion(cr, s, resting, t, dt);
    if (cr.edge_scrolling) started = i;
  }
  REQUIRE(cr.edge_scrolling);
  // Scrolling started at the first control step more than the dwell after entering
  // (t = 0): 0.5 s / 0.02 s = 25 steps, so step 26 (step 25 may count with rounding).
  CHECK(started * dt > s.edge_dwell_s - 1e-9);
  CHECK(started <= 26);
  CHECK(cr.region.center[0] - c0[0] > 0);  // it has started moving
  // Direction: the last non-zero velocity (du, dv) = (0.8, -0.4) in world (+x, +y).
  const auto w = sticky::touch::padVelocityToWorld(cr.region, 0.8, -0.4);
  const double n = std::hypot(w[0], w[1]);
  CHECK(cr.velocity[0] == Approx(s.edge_speed_m_s * w[0] / n));
  CHECK(cr.velocity[1] == Approx(s.edge_speed_m_s * w[1] / n));
  CHECK(std::hypot(cr.velocity[0], cr.velocity[1]) == Approx(s.edge_speed_m_s));
  // Keeps scrolling at the fixed speed while the finger stays.
  const auto before = cr.region.center;
  updateControlRegion(cr, s, resting, t, dt);
  t += dt;
  CHECK(std::hypot(cr.region.center[0] - before[0], cr.region.center[1] - before[1]) ==
        Approx(s.edge_speed_m_s * dt));
  SECTION("stops when the finger leaves the margin") {
    updateControlRegion(cr, s, frameOf(t, {touchAt(1, 0.80, 0.45, -0.5, 0)}), t, dt);
    CHECK_FALSE(cr.edge_scrolling);
    const auto here = cr.region.center;
    updateControlRegion(cr, s, frameOf(t + dt, {touchAt(1, 0.80, 0.45)}), t + dt, dt);
    CHECK(cr.region.center == here);
  }
  SECTION("stops when the finger lifts") {
    updateControlRegion(cr, s, frameOf(t, {}), t, dt);
    CHECK_FALSE(cr.edge_scrolling);
    CHECK(cr.tracks.empty());
  }
  SECTION("a short visit to the margin does not scroll") {
    ControlRegion fresh = makeControlRegion(s);
    for (int i = 0; i < 20; ++i)  // 0.4 s < dwell
      updateControlRegion(fresh, s, frameOf(i * dt, {touchAt(1, 0.01, 0.5, -1, 0)}), i * dt, dt);
    updateControlRegion(fresh, s, frameOf(0.42, {touchAt(1, 0.2, 0.5, 1, 0)}), 0.42, dt);
    CHECK(fresh.region.center == makeControlRegion(s).region.center);
  }
}

TEST_CASE("edge scrolling takes the velocity from positions when the sender gives none", "[region]") {
  RegionSettings s;
  ControlRegion cr = makeControlRegion(s);
  const double dt = 0.02;
  // Moves left (u decreasing) into the left margin with du = dv = 0 reported.
  updateControlRegion(cr, s, frameOf(0.00, {touchAt(1, 0.10, 0.5)}), 0.00, dt);
  updateControlRegion(cr, s, frameOf(0.02, {touchAt(1, 0.02, 0.5)}), 0.02, dt);
  for (double t = 0.04; t < 0.7; t += dt) updateControlRegion(cr, s, frameOf(t, {touchAt(1, 0.02, 0.5)}), t, dt);
  REQUIRE(cr.edge_scrolling);
  CHECK(cr.velocity[0] == Approx(-s.edge_speed_m_s));
  CHECK(cr.velocity[1] == Approx(0).margin(1e-12));
}

TEST_CASE("tilt scrolling: deadzone, direction, height clamps", "[region]") {
  RegionSettings s;
  ControlRegion cr = makeControlRegion(s);
  const double dt = 0.02;
  const double z0 = cr.region.center[2];
  updateControlRegion(cr, s, frameOf(0, {}, 0.9 * s.tilt_theta_rad), 0, dt);
  CHECK(cr.region.center[2] == z0);  // inside the deadzone
  updateControlRegion(cr, s, frameOf(0, {}, -0.9 * s.tilt_theta_rad), 0, dt);
  CHECK(cr.region.center[2] == z0);
  updateControlRegion(cr, s, frameOf(0, {}, 1.2 * s.tilt_theta_rad), 0, dt);
  CHECK(cr.region.center[2] == Approx(z0 + s.tilt_speed_m_s * dt));  // up at v_s
  for (int i = 0; i < 1000; ++i) updateControlRegion(cr, s, frameOf(0, {}, 0.5), 0, dt);
  CHECK(cr.region.center[2] == s.z_max_m);  // clamped at the safe maximum
  updateControlRegion(cr, s, frameOf(0, {}, -0.5), 0, dt);
  CHECK(cr.region.center[2] == Approx(s.z_max_m - s.tilt_speed_m_s * dt));  // down at v_s
  for (int i = 0; i < 1000; ++i) updateControlRegion(cr, s, frameOf(0, {}, -0.5), 0, dt);
  CHECK(cr.region.center[2] == s.z_min_m);  // never below the table
  updateControlRegion(cr, s, frameOf(0, {}, std::nullopt), 0, dt);
  CHECK(cr.tilt_direction == 0);  // no tilt known: no motion
  // Touch targets follow the region height.
  CHECK(touchTarget(cr, s, touchAt(1, .5, .5))[2] == s.z_min_m);
}

TEST_CASE("TeleopApp: touches drive the registered fingertips onto their targets", "[app]") {
  WarningGuard guard;
  TeleopSettings s;
  TeleopApp app(s);
  CHECK(app.physicsStepsPerControl() == 10);  // 2 ms physics, 50 Hz control
  // Thumb, then index, then middle land near the start pose's fingertips (pad coords of
  // the start-pose tips, nudged), held still: the tips settle on the targets.
  const auto& ik0 = app.ik();
  std::vector<Touch> touches;
  for (int f = 0; f < 3; ++f) {
    const auto& p = ik0.tip[static_cast<size_t>(f)];
    auto uv = sticky::touch::worldToPad(app.region().region, p.x() + 0.01, p.y() - 0.005);
    touches.push_back(touchAt(100 + f, uv[0], uv[1]));
  }
  const TouchFrame frame = frameOf(0, touches);
  app.step(&frame);
  CHECK(fingerOfTouch(app.registration(), 100) == kThumb);
  CHECK(fingerOfTouch(app.registration(), 102) == kMiddle);
  for (int i = 0; i < 100; ++i) app.step(nullptr);  // 2 s
  CHECK(app.time() == Approx(101 * 0.02));
  // IK: commanded tips on their targets to 2 mm. The targets lie on the table top and a
  // fingertip may touch a known surface but not go into it (the IK's known world): each
  // distal capsule meets the top 0.6-0.8 mm before its site reaches the target.
  CHECK(app.ik().error_m < 2e-3);
  CHECK_FALSE(app.ik().stalled);
  // Physics: the simulated fingertip sites within 5 mm of their targets on the table
  // top (compliant fingers pressing on the table; the site is the point that meets it).
  for (int f = 0; f < 3; ++f) {
    const size_t fi = static_cast<size_t>(f);
    // The thumb gets 1 cm: in this pose its outer-side site is not its lowest point
    // (the distal axis points 35 deg down), so its capsule end lands first. A rest
    // posture with the side facing down put the thumb beside the index's middle
    // phalanx, where every step collided (IK stall); see the issue note.
    const double tol = f == kThumb ? 1e-2 : 5e-3;
    const Eigen::Vector3d sim(app.data()->site_xpos + 3 * app.ikModel().view.tip_site[fi]);
    INFO(fingerName(f) << " sim " << sim.transpose() << " target " << app.ik().target[fi].transpose());
    CHECK((sim - app.ik().target[fi]).norm() < tol);
  }
  WarningGuard::checkData(app.data());
  // Trace line: the DESIGN.md fields; its tips are MuJoCo's sites for its qpos.
  const auto j = nlohmann::json::parse(app.traceLine());
  {
    mj::DataPtr check(mj_makeData(app.model()));
    const auto qpos = j["qpos"].get<std::vector<double>>();
    std::copy(qpos.begin(), qpos.end(), check->qpos);
    mj_kinematics(app.model(), check.get());
    const auto thumb = j["tips"]["thumb"].get<std::vector<double>>();
    const double* p = check->site_xpos + 3 * app.ikModel().view.tip_site[kThumb];
    for (int i = 0; i < 3; ++i) CHECK(thumb[static_cast<size_t>(i)] == Approx(p[i]).margin(1e-9));
  }
  CHECK(j["qpos"].size() == static_cast<size_t>(app.model()->nq));
  CHECK(j["targets"].size() == 3);
  CHECK(j["tips"].size() == 5);
  CHECK(j["targets"].contains("thumb"));
  CHECK(j["region"]["half"].size() == 2);
  CHECK(j["stalled"].is_boolean());
  CHECK(j["ik_error_m"].get<double>() == Approx(app.ik().error_m));
}

TEST_CASE("TeleopApp runs a scripted track and writes one trace line per control step", "[app]") {
  WarningGuard guard;
  sticky::touch::TrackDef def;
  sticky::touch::TrackTouch a;
  a.id = 1;
  a.keys = {{0.0, 0.45, 0.55}, {1.0, 0.55, 0.55}};
  sticky::touch::TrackTouch b;
  b.id = 2;
  b.keys = {{0.1, 0.55, 0.40}, {1.0, 0.65, 0.40}};
  def.touches = {a, b};
  sticky::touch::ScriptedTrack track(def);
  TeleopSettings s;
  s.scene.objects.push_back({"floppy_disk"});
  TeleopApp app(s);
  std::ostringstream trace;
  app.run(track, 3.0, &trace);
  std::istringstream in(trace.str());
  std::string line;
  int lines = 0;
  double last_t = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    CHECK(j["t"].get<double>() > last_t);
    last_t = j["t"].get<double>();
    ++lines;
  }
  CHECK(lines >= 50);  // at least the track's 1 s at 50 Hz
  CHECK(lines <= 151);
  for (double q : std::vector<double>(app.data()->qpos, app.data()->qpos + app.model()->nq))
    CHECK(std::isfinite(q));
  WarningGuard::checkData(app.data());
  // The saved scene reloads with the same qpos layout.
  const std::string path = "/tmp/sticky_test_teleop_scene_" + std::to_string(getpid()) + ".xml";
  REQUIRE(app.saveScene(path));
  char err[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  REQUIRE(m);
  CHECK(m->nq == app.model()->nq);
  mj_deleteModel(m);
}

TEST_CASE("TeleopApp is deterministic: the same track gives the same trace, byte for byte", "[app]") {
  sticky::touch::TrackDef def;
  sticky::touch::TrackTouch a;
  a.id = 1;
  a.keys = {{0.0, 0.40, 0.60}, {0.6, 0.50, 0.50}, {1.2, 0.99, 0.50}};  // ends in the margin
  sticky::touch::TrackTouch b;
  b.id = 2;
  b.keys = {{0.2, 0.60, 0.40}, {1.6, 0.70, 0.35}};
  def.touches = {a, b};
  def.tilt = {{0.0, 0.0}, {1.0, 0.4}};
  auto once = [&] {
    sticky::touch::ScriptedTrack track(def);
    TeleopSettings s;
    s.scene.objects.push_back({"pill_bottle"});
    TeleopApp app(s);
    std::ostringstream trace;
    app.run(track, 2.5, &trace);
    return trace.str();
  };
  const std::string first = once();
  CHECK(first.size() > 1000);
  CHECK(first == once());
}
