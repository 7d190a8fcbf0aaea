// Cloth creation by a single closed stroke (§2.2.1, §2.4.2).
#include <catch2/catch.hpp>

#include "cloth/creation.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

// A rectangle stroke from (u0, v0) to (u1, v1), n samples per side, ending `gap` short.
std::vector<std::array<double, 2>> rectStroke(double u0, double v0, double u1, double v1, int n = 10,
                                              double gap = 0.0) {
  std::vector<std::array<double, 2>> s;
  const std::array<std::array<double, 2>, 5> c{{{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}, {u0, v0 + gap}}};
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      s.push_back({c[side][0] + t * (c[side + 1][0] - c[side][0]), c[side][1] + t * (c[side + 1][1] - c[side][1])});
    }
  s.push_back(c[4]);
  return s;
}

}  // namespace

TEST_CASE("a closed stroke is a rectangle of its bounding box", "[cloth][creation]") {
  const StrokeRect r = recognizeRectangle(rectStroke(0.2, 0.3, 0.6, 0.7, 10, 0.02));
  REQUIRE(r.ok);
  CHECK(r.reason.empty());
  CHECK(r.u_min == Approx(0.2));
  CHECK(r.u_max == Approx(0.6));
  CHECK(r.v_min == Approx(0.3));
  CHECK(r.v_max == Approx(0.7));
}

TEST_CASE("unclosed, degenerate and short strokes are rejected with a reason", "[cloth][creation]") {
  const StrokeRect open = recognizeRectangle(rectStroke(0.2, 0.3, 0.6, 0.7, 10, 0.3));
  CHECK_FALSE(open.ok);
  CHECK(open.reason.find("not closed") != std::string::npos);
  const StrokeRect line = recognizeRectangle(rectStroke(0.2, 0.3, 0.6, 0.305));
  CHECK_FALSE(line.ok);
  CHECK(line.reason.find("degenerate") != std::string::npos);
  const StrokeRect tiny = recognizeRectangle({{0.1, 0.1}, {0.2, 0.2}});
  CHECK_FALSE(tiny.ok);
  CHECK(tiny.reason.find("too short") != std::string::npos);
  const StrokeRect nan = recognizeRectangle(std::vector<std::array<double, 2>>(10, {NAN, 0.5}));
  CHECK_FALSE(nan.ok);
}

TEST_CASE("drawing in create mode makes cloths, a newer one lies on top", "[cloth][creation][app]") {
  ClothApp app;
  app.setMode(ClothMode::Create);
  // World rectangle [-0.2, 0.2] x [-0.1, 0.1], drawn in 1 s.
  auto strokeKeys = [](double x0, double y0, double x1, double y1, double t0) {
    return std::vector<std::array<double, 3>>{{t0, x0, y0}, {t0 + 0.25, x1, y0}, {t0 + 0.5, x1, y1},
                                             {t0 + 0.75, x0, y1}, {t0 + 1.0, x0, y0 + 0.01}};
  };
  Script script(app);
  script.finger(strokeKeys(-0.2, -0.1, 0.2, 0.1, 0.1));
  script.finger(strokeKeys(0.0, -0.05, 0.3, 0.15, 1.5));
  app.play(script.frames(), script.end() + 0.2);
  const ClothWorld& w = app.world();
  REQUIRE(w.cloths.size() == 2);
  const ClothInfo& a = w.cloths[0];
  CHECK(a.cols == 17);  // 0.4 m at 0.025 m
  CHECK(a.rows == 9);
  CHECK(w.state.x[3 * a.first_particle] == Approx(-0.2).margin(0.002));
  CHECK(w.state.x[3 * a.first_particle + 1] == Approx(-0.1).margin(0.002));
  CHECK(w.cloths[1].layer > a.layer);
  CHECK(app.lastCreation().ok);
  // Right after creation the new cloth was above the old one where they overlap.
  ClothApp app2;
  app2.setMode(ClothMode::Create);
  Script s2(app2);
  s2.finger(strokeKeys(-0.2, -0.1, 0.2, 0.1, 0.1));
  s2.finger(strokeKeys(0.0, -0.05, 0.3, 0.15, 1.5));
  const auto frames = s2.frames();
  size_t k = 0;
  while (app2.world().cloths.size() < 2 && app2.time() < 5) {
    while (k < frames.size() && frames[k].t_s <= app2.time() + 1e-9) app2.ingest(frames[k++]);
    if (app2.world().cloths.size() == 2) break;
    app2.step();
  }
  REQUIRE(app2.world().cloths.size() == 2);
  const ClothWorld& w2 = app2.world();
  CHECK(w2.state.x[3 * w2.cloths[1].first_particle + 2] >
        w2.state.x[3 * (w2.cloths[0].first_particle + w2.cloths[0].n_particles - 1) + 2]);
}

TEST_CASE("an unclosed stroke or a two-finger session creates nothing", "[cloth][creation][app]") {
  ClothApp app;
  app.setMode(ClothMode::Create);
  Script s(app);
  s.finger({{0.1, -0.2, -0.1}, {0.5, 0.2, -0.1}, {0.9, 0.2, 0.1}});  // a "U" turned: open
  app.play(s.frames(), s.end() + 0.1);
  CHECK(app.world().cloths.empty());
  CHECK_FALSE(app.lastCreation().ok);
  CHECK(app.lastCreation().reason.find("not closed") != std::string::npos);

  ClothApp app2;
  app2.setMode(ClothMode::Create);
  Script s2(app2);
  s2.finger({{0.1, -0.2, -0.1}, {0.35, 0.2, -0.1}, {0.6, 0.2, 0.1}, {0.85, -0.2, 0.1}, {1.1, -0.2, -0.09}});
  s2.finger({{0.5, 0.3, 0.3}, {0.6, 0.3, 0.3}});
  app2.play(s2.frames(), s2.end() + 0.1);
  CHECK(app2.world().cloths.empty());
  CHECK(app2.lastCreation().reason.find("single continuous stroke") != std::string::npos);
}
