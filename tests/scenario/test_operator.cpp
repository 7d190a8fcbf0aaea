// The scripted operator: gesture steps become touch frames on the pad.
#include <catch2/catch.hpp>

#include <cmath>

#include "scenario/scripted_operator.h"
#include "teleop/control_region.h"
#include "touch/region.h"

using namespace sticky;
using namespace sticky::scenario;

namespace {
touch::Region region() {
  touch::Region r;
  r.center = {0.1, 0.0, 0.0};
  r.half_x = 0.5;
  r.half_y = 0.25;
  return r;
}
std::vector<OperatorEvent> runAll(ScriptedOperator& op, double until) { return op.advance(until, region()); }
Step down(const std::string& f, double x, double y) {
  Step s;
  s.kind = Step::Down;
  s.points[f] = {x, y};
  return s;
}
Step move(const std::string& f, double x, double y, double d) {
  Step s;
  s.kind = Step::Move;
  s.points[f] = {x, y};
  s.duration_s = d;
  return s;
}
}  // namespace

TEST_CASE("operator: a drag reaches its world point at the step's end", "[scenario][operator]") {
  Step up;
  up.kind = Step::Up;
  up.fingers = {"a"};
  ScriptedOperator op({down("a", 0.0, 0.1), move("a", 0.3, -0.1, 1.0), up}, 60);
  const auto ev = runAll(op, 3.0);
  REQUIRE(ev.size() >= 60);
  const auto& first = *ev.front().frame;
  REQUIRE(first.touches.size() == 1);
  const auto w0 = touch::padToWorld(region(), first.touches[0].u, first.touches[0].v);
  CHECK(w0[0] == Approx(0.0).margin(1e-12));
  CHECK(w0[1] == Approx(0.1));
  // At t = 0.5 the finger is halfway, moving at the segment's pad velocity.
  const touch::TouchFrame* half = nullptr;
  for (const auto& e : ev)
    if (e.frame && std::fabs(e.t_s - 0.5) < 1e-9) half = &*e.frame;
  REQUIRE(half);
  const auto wh = touch::padToWorld(region(), half->touches[0].u, half->touches[0].v);
  CHECK(wh[0] == Approx(0.15));
  CHECK(wh[1] == Approx(0.0).margin(1e-12));
  CHECK(half->touches[0].du == Approx(0.3 / (2 * 0.5)));  // world 0.3 m/s = 0.3 pad/s here
  CHECK(op.done());
  CHECK(ev.back().frame->touches.empty());
}

TEST_CASE("operator: a raised finger keeps its height through a move", "[scenario][operator]") {
  Step raise;
  raise.kind = Step::Raise;
  raise.fingers = {"a"};
  raise.dz_m = 0.1;
  raise.duration_s = 0.5;
  ScriptedOperator op({down("a", 0.0, 0.0), raise, move("a", 0.2, 0.0, 0.5)}, 60);
  const auto ev = runAll(op, 2.0);
  const auto& last = *ev.back().frame;
  // World y of the pad point is y_target + dz (up on the pad = away = +y).
  const auto w = touch::padToWorld(region(), last.touches[0].u, last.touches[0].v);
  CHECK(w[0] == Approx(0.2));
  CHECK(w[1] == Approx(0.1));
}

TEST_CASE("operator: rotation turns finger positions about a point", "[scenario][operator]") {
  Step rot;
  rot.kind = Step::Rotate;
  rot.fingers = {"a"};
  rot.about = {0.1, 0.0};
  rot.angle_rad = M_PI / 2;
  rot.duration_s = 1.0;
  ScriptedOperator op({down("a", 0.3, 0.0), rot}, 50);
  const auto ev = runAll(op, 2.0);
  const auto& last = *ev.back().frame;
  const auto w = touch::padToWorld(region(), last.touches[0].u, last.touches[0].v);
  CHECK(w[0] == Approx(0.1).margin(1e-9));
  CHECK(w[1] == Approx(0.2));
}

TEST_CASE("operator: commands come between the right frames, uids in arrival order", "[scenario][operator]") {
  Step mode;
  mode.kind = Step::Mode;
  mode.mode = "pin";
  Step wait;
  wait.kind = Step::Wait;
  wait.duration_s = 0.1;
  ScriptedOperator op({down("b", 0.0, 0.0), wait, mode, down("a", 0.1, 0.0)}, 60);
  const auto ev = runAll(op, 1.0);
  size_t cmd = 0;
  for (size_t i = 0; i < ev.size(); ++i)
    if (ev[i].command == "mode:pin") cmd = i;
  REQUIRE(cmd > 0);
  CHECK(ev[cmd - 1].frame->touches.size() == 1);
  REQUIRE(ev[cmd + 1].frame);
  const auto& f = *ev[cmd + 1].frame;
  REQUIRE(f.touches.size() == 2);
  CHECK(f.touches[0].uid < f.touches[1].uid);  // b came first
}

namespace {
// A 50 Hz loop of operator and control region, as the teleop runner drives them: the
// operator sees the region of this control step, the region scrolls on its frames.
struct ScrollLoop {
  teleop::RegionSettings settings;
  teleop::ControlRegion cr;
  touch::TouchFrame latest;
  double t = 0;
  ScrollLoop() {
    settings.center = {0.0, 0.0, 0.66};
    cr = teleop::makeControlRegion(settings);
  }
  EdgeScrollSettings edge() const {
    EdgeScrollSettings e;
    e.enabled = true;
    e.hold = 0.5 * settings.edge_margin;
    e.clear = settings.edge_margin + 0.005;
    e.timeout_s = 5;
    return e;
  }
  // Runs until the operator is done (or `until`); calls see(t) after each control step.
  template <class F>
  void run(ScriptedOperator& op, double until, F see) {
    const double dt = 0.02;
    for (; t <= until && !op.done(); t += dt) {
      for (auto& e : op.advance(t, cr.region))
        if (e.frame) latest = *e.frame;
      teleop::updateControlRegion(cr, settings, latest, t, dt);
      see();
    }
  }
  std::array<double, 3> world(const touch::Touch& f) const { return touch::padToWorld(cr.region, f.u, f.v); }
};
}  // namespace

TEST_CASE("operator: a drag beyond the pad waits at the edge while the region scrolls, then lands on its target",
          "[scenario][operator]") {
  ScrollLoop loop;
  // Two fingers 4 cm apart drag 0.4 m along +x and -0.1 m along y: far beyond the pad
  // (it spans 0.24 m in x).
  ScriptedOperator op({down("a", 0.0, 0.0), down("b", 0.0, -0.04), [] {
                         Step s;
                         s.kind = Step::Move;
                         s.points["a"] = {0.4, -0.1};
                         s.points["b"] = {0.4, -0.14};
                         s.duration_s = 1.0;
                         return s;
                       }()},
                      60, 0.1, nullptr, loop.edge());
  double max_line_error = 0, max_gap_error = 0, max_overshoot = 0;
  bool scrolled = false;
  loop.run(op, 20.0, [&] {
    scrolled = scrolled || loop.cr.edge_scrolling;
    if (loop.latest.touches.size() != 2) return;
    const auto a = loop.world(loop.latest.touches[0]), b = loop.world(loop.latest.touches[1]);
    // The fingers stay on the straight line from start to target, 4 cm apart, and never
    // go more than a centimetre past the target.
    const double along = (a[0] * 0.4 + a[1] * -0.1) / std::hypot(0.4, 0.1);
    max_line_error = std::max(max_line_error, std::fabs(a[0] * 0.1 + a[1] * 0.4) / std::hypot(0.4, 0.1));
    max_gap_error = std::max(max_gap_error, std::fabs(std::hypot(a[0] - b[0], a[1] - b[1]) - 0.04));
    max_overshoot = std::max(max_overshoot, along - std::hypot(0.4, 0.1));
  });
  REQUIRE(op.done());
  CHECK(scrolled);
  CHECK(loop.t > 2.0);   // it waited for the region (0.1 m/s) beyond its 1 s duration
  CHECK(loop.t < 6.0);   // and did not wait for the timeout
  CHECK(max_line_error < 2e-3);
  CHECK(max_gap_error < 1e-9);
  CHECK(max_overshoot < 0.01);
  REQUIRE(loop.latest.touches.size() == 2);
  const auto a = loop.world(loop.latest.touches[0]);
  CHECK(a[0] == Approx(0.4).margin(1e-9));
  CHECK(a[1] == Approx(-0.1).margin(1e-9));
  // It ends clear of the margin, so the region stops.
  for (int k = 0; k < 50; ++k) {
    loop.t += 0.02;
    teleop::updateControlRegion(loop.cr, loop.settings, loop.latest, loop.t, 0.02);
  }
  CHECK_FALSE(loop.cr.edge_scrolling);
  CHECK(loop.world(loop.latest.touches[0])[0] == Approx(0.4).margin(1e-9));
}

TEST_CASE("operator: without edge scrolling, or when the region never scrolls, a drag stops at the edge",
          "[scenario][operator]") {
  for (bool enabled : {false, true}) {
    ScrollLoop loop;
    loop.settings.edge_dwell_s = 1e9;  // this region never scrolls
    EdgeScrollSettings e = loop.edge();
    e.enabled = enabled;
    ScriptedOperator op({down("a", 0.0, 0.0), move("a", 0.4, 0.0, 1.0)}, 60, 0.1, nullptr, e);
    loop.run(op, 20.0, [] {});
    INFO("edge scrolling " << enabled);
    REQUIRE(op.done());
    // Clamped at the edge at the step's end, or held at the hold line until the timeout.
    CHECK(loop.t == Approx(enabled ? 1.0 + e.timeout_s : 1.0).margin(0.05));
    CHECK(loop.latest.touches[0].u == Approx(enabled ? 1.0 - e.hold : 1.0));
  }
}
