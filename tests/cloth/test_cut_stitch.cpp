// Cutting and stitching by finger swipes (thesis ch. 4): each its own mode.
#include <catch2/catch.hpp>

#include "cloth_test_context.h"

using namespace clothtest;

namespace {

constexpr double kAreaTolerance = 1e-3;  // a cut moves nothing: area is unchanged but for rounding

// A one-finger swipe through world points, t0 to t1.
Script swipe(const ClothApp& app, double t0, double t1, std::array<double, 2> a, std::array<double, 2> b) {
  Script s(app);
  std::vector<std::array<double, 3>> keys;
  for (int k = 0; k <= 8; ++k) {
    const double f = k / 8.0;
    keys.push_back({t0 + f * (t1 - t0), a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])});
  }
  s.finger(keys);
  return s;
}

}  // namespace

TEST_CASE("cut swipe: the cloth is in two pieces of half each, area kept, pieces part", "[cloth][task][cut]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.4, 0.4));
  const ClothWorld& w = app.world();
  const double a0 = triangleArea(w.model, w.state);
  app.setMode(ClothMode::Cut);
  Script s = swipe(app, 0.1, 0.6, {-0.3, 0.01}, {0.3, 0.01});
  app.play(s.frames(), s.end() + 0.1);
  REQUIRE(app.lastEdit().ok);
  auto pieces = pieceSizes(w.model, w.state);
  INFO("split " << app.lastEdit().particles << ", pieces " << pieces.size());
  REQUIRE(pieces.size() == 2);
  CHECK(static_cast<double>(pieces[1]) / (pieces[0] + pieces[1]) >= 0.4);
  CHECK(triangleArea(w.model, w.state) == Approx(a0).epsilon(kAreaTolerance));
  // Drag the upper piece away: the lower one stays.
  app.setMode(ClothMode::Manipulate);
  Script d(app);
  const double t0 = app.time() + 0.1;
  for (double x : {-0.1, 0.1}) d.finger({{t0, x, 0.12}, {t0 + 0.8, x, 0.27}, {t0 + 1.0, x, 0.27}});
  const auto low = particlesWhere(w, {0}, [](float, float y, float) { return y < -0.05f; });
  const double y_low0 = pos(w, low[0])[1];
  app.play(d.frames(), d.end() + 0.5);
  CHECK(std::fabs(pos(w, low[0])[1] - y_low0) < 0.01);
  CHECK(pieceSizes(w.model, w.state).size() == 2);
  CHECK(allFinite(w.state));
}

TEST_CASE("cut swipe off the cloth is refused with a reason", "[cloth][cut]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.2, 0.2));
  app.setMode(ClothMode::Cut);
  Script s = swipe(app, 0.1, 0.4, {-0.3, 0.3}, {0.3, 0.3});
  app.play(s.frames(), s.end() + 0.1);
  CHECK_FALSE(app.lastEdit().ok);
  CHECK(app.lastEdit().reason.find("no cloth") != std::string::npos);
  CHECK(app.editsRefused() == 1);
  CHECK(app.world().model.particles() == app.world().cloths[0].n_particles);
}

TEST_CASE("stitch swipe: two cloths sewn along a gap become one and move together", "[cloth][task][stitch]") {
  ClothApp app;
  app.addCloth(flatCloth(-0.11, 0, 0.2, 0.3));
  app.addCloth(flatCloth(0.11, 0, 0.2, 0.3));
  const ClothWorld& w = app.world();
  REQUIRE(pieceSizes(w.model, w.state).size() == 2);
  const int c_before = w.model.constraints();
  app.setMode(ClothMode::Stitch);
  Script s = swipe(app, 0.1, 0.6, {0, -0.2}, {0, 0.2});
  app.play(s.frames(), s.end() + 1.0);
  REQUIRE(app.lastEdit().ok);
  CHECK(app.lastEdit().particles >= 13);  // both 13-particle edges
  CHECK(pieceSizes(w.model, w.state).size() == 1);
  // The stitches have closed the 2 cm gap.
  double worst = 0;
  for (int c = c_before; c < w.model.constraints(); ++c)
    worst = std::max(worst, dist(pos(w, w.model.ci[c]), pos(w, w.model.cj[c])));
  INFO("longest stitch " << worst);
  CHECK(worst < 0.003);
  // Dragging the left cloth drags the right one.
  app.setMode(ClothMode::Manipulate);
  const auto c1 = centroid(w.model, w.state, {1});
  Script d(app);
  const double t0 = app.time() + 0.1;
  for (double y : {-0.08, 0.08}) d.finger({{t0, -0.15, y}, {t0 + 1.0, -0.30, y}, {t0 + 1.2, -0.30, y}});
  app.play(d.frames(), d.end() + 0.5);
  const auto c1b = centroid(w.model, w.state, {1});
  INFO("right cloth moved " << c1b[0] - c1[0]);
  CHECK(c1b[0] - c1[0] < -0.05);
}
