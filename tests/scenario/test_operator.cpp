// The scripted operator: gesture steps become touch frames on the pad.
#include <catch2/catch.hpp>

#include "scenario/scripted_operator.h"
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
