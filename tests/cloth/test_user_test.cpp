// The thesis's cloth user test (§2.5): bunch, spread, translate and rotate one cloth,
// in that order, within the 10 s its testers needed on later attempts.
#include <catch2/catch.hpp>

#include "cloth_test_context.h"

using namespace clothtest;

TEST_CASE("user test (§2.5): bunch, spread, translate, rotate within 10 s", "[cloth][task][user_test]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.4, 0.4, 0.4 / 23));
  const ClothWorld& w = app.world();
  const double a0 = footprintArea(w.model, w.state);
  const auto c0 = centroid(w.model, w.state);
  Script s(app);
  // Bunch (0.1 - 1.6 s) and spread (1.6 - 3.1 s) with the same eight fingers.
  for (double sx : {-1.0, 0.0, 1.0})
    for (double sy : {-1.0, 0.0, 1.0}) {
      if (sx == 0 && sy == 0) continue;
      s.finger({{0.1, 0.18 * sx, 0.18 * sy}, {1.6, 0.06 * sx, 0.06 * sy}, {3.1, 0.2 * sx, 0.2 * sy}});
    }
  // Translate (3.4 - 4.9 s) by d.
  const std::array<double, 2> d{0.12, 0.05};
  for (const auto& p : std::vector<std::array<double, 2>>{{-0.1, 0}, {0.1, 0}, {0, 0.1}, {0, -0.1}})
    s.finger({{3.4, p[0], p[1]}, {4.9, p[0] + d[0], p[1] + d[1]}});
  // Rotate (5.2 - 7.2 s) by 45 degrees about the new centre: keys along the arc.
  const double turn = 45 * M_PI / 180;
  for (const auto& p : std::vector<std::array<double, 2>>{{-0.15, -0.12}, {0.15, -0.12}, {0.15, 0.12}, {-0.15, 0.12}}) {
    std::vector<std::array<double, 3>> keys;
    for (int k = 0; k <= 16; ++k) {
      const double a = turn * k / 16;
      keys.push_back({5.2 + 2.0 * k / 16, d[0] + p[0] * std::cos(a) - p[1] * std::sin(a),
                      d[1] + p[0] * std::sin(a) + p[1] * std::cos(a)});
    }
    s.finger(keys);
  }
  app.play(s.frames(), 1.6);
  const double bunched = footprintArea(w.model, w.state) / a0;
  app.play(s.frames(), 3.3);
  const double spread = footprintArea(w.model, w.state) / a0;
  // The principal axis of a square is undefined: the rotation is measured on the
  // middle row, as the scenario's rotation_deg does.
  const int row = gridParticle(w, {0}, 12, 0), row_end = gridParticle(w, {0}, 12, 23);
  auto rowAngle = [&] {
    return std::atan2(w.state.x[3 * row_end + 1] - w.state.x[3 * row + 1], w.state.x[3 * row_end] - w.state.x[3 * row]);
  };
  const double angle_before = rowAngle();
  app.play(s.frames(), 5.1);
  const auto c1 = centroid(w.model, w.state);
  const double moved_error = std::hypot(c1[0] - c0[0] - d[0], c1[1] - c0[1] - d[1]) / std::hypot(d[0], d[1]);
  app.play(s.frames(), 7.6);
  const double turned = (rowAngle() - angle_before) * 180 / M_PI;
  INFO("footprint " << bunched << " then " << spread << "; translation error " << moved_error << "; turned "
                    << turned << " deg; done at " << app.time() << " s");
  CHECK(bunched <= 0.6);
  CHECK(spread >= 0.85);
  CHECK(moved_error <= 0.15);
  CHECK(turned == Approx(45).margin(10));
  CHECK(app.time() <= 10.0);
  CHECK(app.fingers().empty());
}
