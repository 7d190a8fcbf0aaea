// Task tests (thesis §2.2, §2.5, fig. 1.1-2.13): ClothApp driven by scripted touches,
// each with a numeric outcome.
#include <catch2/catch.hpp>

#include <algorithm>

#include "cloth_test_context.h"

using namespace clothtest;

namespace {

using Keys = std::vector<std::array<double, 3>>;

// A finger that goes from `from` to `to` (world xy) between t0 and t1, and stays
// until t_up.
Keys drag(double t0, double t1, double t_up, std::array<double, 2> from, std::array<double, 2> to) {
  return {{t0, from[0], from[1]}, {t1, to[0], to[1]}, {t_up, to[0], to[1]}};
}

double area(const ClothApp& app, int cloth = -1) {
  return footprintArea(app.world().model, app.world().state, Selection{cloth});
}

}  // namespace

TEST_CASE("bunching: four fingers pull the corners in, footprint shrinks >= 40%", "[cloth][task]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.5, 0.5));
  const double a0 = area(app);
  Script s(app);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) s.finger(drag(0.1, 1.1, 1.4, {0.23 * sx, 0.23 * sy}, {0.07 * sx, 0.07 * sy}));
  app.play(s.frames(), s.end() + 0.5);
  CHECK(app.fingers().empty());
  const double a1 = area(app);
  INFO("area " << a0 << " -> " << a1);
  CHECK(a1 <= 0.6 * a0);
  CHECK(allFinite(app.world().state));
}

TEST_CASE("spreading: a bunched cloth pulled out by its corners grows back", "[cloth][task]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.5, 0.5));
  const double a0 = area(app);
  Script s(app);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      s.finger(drag(0.1, 1.1, 1.3, {0.23 * sx, 0.23 * sy}, {0.07 * sx, 0.07 * sy}));
      s.finger(drag(1.6, 2.6, 2.8, {0.07 * sx, 0.07 * sy}, {0.24 * sx, 0.24 * sy}));
    }
  app.play(s.frames(), 1.5);
  const double bunched = area(app);
  app.play(s.frames(), s.end() + 0.5);
  const double spread = area(app);
  INFO("area " << a0 << " -> " << bunched << " -> " << spread);
  CHECK(spread >= 1.5 * bunched);
  CHECK(spread >= 0.75 * a0);
}

TEST_CASE("translation: the centroid follows the finger displacement within 10%", "[cloth][task]") {
  ClothApp app;
  app.addCloth(flatCloth(-0.15, 0, 0.3, 0.3));
  const auto c0 = centroid(app.world().model, app.world().state);
  const std::array<double, 2> d{0.25, 0.1};
  Script s(app);
  for (const auto& p : std::vector<std::array<double, 2>>{{-0.22, -0.07}, {-0.08, -0.07}, {-0.15, 0.08}})
    s.finger(drag(0.1, 1.6, 1.8, p, {p[0] + d[0], p[1] + d[1]}));
  app.play(s.frames(), s.end() + 0.5);
  const auto c1 = centroid(app.world().model, app.world().state);
  const double err = std::hypot(c1[0] - c0[0] - d[0], c1[1] - c0[1] - d[1]);
  INFO("centroid moved " << c1[0] - c0[0] << ", " << c1[1] - c0[1]);
  CHECK(err <= 0.1 * std::hypot(d[0], d[1]));
}

TEST_CASE("rotation: the principal axis turns with the fingers within 10 degrees", "[cloth][task]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.4, 0.2));
  CHECK(principalAxisAngle(app.world().model, app.world().state) == Approx(0).margin(1e-3));
  const double turn = 50 * M_PI / 180;
  Script s(app);
  for (double r : {-0.15, 0.15}) {
    Keys k;
    const int n = 20;
    for (int i = 0; i <= n; ++i) {
      const double a = turn * i / n;
      k.push_back({0.1 + 1.5 * i / n, r * std::cos(a), r * std::sin(a)});
    }
    k.push_back({1.8, r * std::cos(turn), r * std::sin(turn)});
    s.finger(k);
  }
  app.play(s.frames(), s.end() + 0.5);
  const double angle = principalAxisAngle(app.world().model, app.world().state);
  INFO("principal axis " << angle * 180 / M_PI << " deg");
  CHECK(std::fabs(angle - turn) <= 10 * M_PI / 180);
}

TEST_CASE("tearing in two halves: exactly two pieces, each >= 35% of the particles", "[cloth][task]") {
  ClothAppSettings st;
  st.material.tear_ratio = {1.4f, 1.4f, 1.4f};
  ClothApp app(st);
  const ClothId id = app.addCloth(flatCloth(0, 0, 0.4, 0.3));
  app.setFingerRadius(0.07f);  // large fingers immobilise each half (fig. 2.4)
  Script s(app);
  for (double y : {-0.08, 0.08}) {
    s.finger(drag(0.1, 0.7, 0.9, {-0.12, y}, {-0.3, y}));
    s.finger(drag(0.1, 0.7, 0.9, {0.12, y}, {0.3, y}));
  }
  app.play(s.frames(), s.end() + 0.5);
  const auto pieces = pieceSizes(app.world().model, app.world().state, Selection{id.index});
  const int n = app.world().cloths[id.index].n_particles;
  INFO("pieces: " << pieces.size() << " largest " << pieces[0] << " of " << n);
  REQUIRE(pieces.size() == 2);
  CHECK(pieces[0] >= 0.35 * n);
  CHECK(pieces[1] >= 0.35 * n);
}

TEST_CASE("folding: lift one edge over the other, >= 80% of that half ends above the other",
          "[cloth][task]") {
  ClothApp app;
  const ClothId id = app.addCloth(flatCloth(0, 0, 0.4, 0.2));
  const ClothInfo info = app.world().cloths[id.index];
  app.setLiftHotkey(true);
  Script s(app);
  // Grab the right edge, lift 8 cm, carry over the left edge, lower to 1 cm, release.
  for (double y : {-0.07, 0.07})
    s.finger({{0.1, 0.19, y}, {0.5, 0.19, y + 0.08}, {1.7, -0.15, y + 0.08}, {2.1, -0.15, y + 0.01},
              {2.3, -0.15, y + 0.01}});
  auto half = [&](bool right) {
    std::vector<int> out;
    for (int r = 0; r < info.rows; ++r)
      for (int c = 0; c < info.cols; ++c)
        if (right ? c > info.cols / 2 : c < info.cols / 2) out.push_back(gridParticle(app.world(), id, r, c));
    return out;
  };
  const auto left = half(false), right = half(true);
  // A right-half particle ends above the left half when it lies over the left half's
  // plan-view box (grown by one spacing: the fold line's crease is a spacing wide).
  // There is no cloth-cloth collision (DESIGN.md: left for later), so after release
  // the two layers lie at one height; "above" is in plan view.
  auto fractionOver = [&] {
    float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
    for (int i : left) {
      const auto p = pos(app.world(), i);
      x0 = std::min(x0, p[0]);
      x1 = std::max(x1, p[0]);
      y0 = std::min(y0, p[1]);
      y1 = std::max(y1, p[1]);
    }
    const float g = static_cast<float>(kSpacingM);
    int over = 0;
    for (int i : right) {
      const auto p = pos(app.world(), i);
      over += p[0] >= x0 - g && p[0] <= x1 + g && p[1] >= y0 - g && p[1] <= y1 + g;
    }
    return static_cast<double>(over) / right.size();
  };
  const double before = fractionOver();
  app.play(s.frames(), 1.7);  // carried over at 8 cm: the held edge is over the left half
  for (const FingerView& f : app.fingers()) CHECK(f.p[2] >= 0.07f);
  app.play(s.frames(), s.end() + 1.0);
  INFO("right half over the left: " << before << " -> " << fractionOver());
  CHECK(before == 0.0);
  CHECK(fractionOver() >= 0.8);
}

TEST_CASE("four-corner lift with the hot-key: the whole cloth leaves the floor", "[cloth][task]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.4, 0.4));
  app.setLiftHotkey(true);
  app.scaleRegion(2.0);  // a larger capture region: the pad reaches 0.75 m "up"
  const double h = 0.3;
  Script s(app);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) s.finger(drag(0.1, 1.1, 2.5, {0.19 * sx, 0.19 * sy}, {0.19 * sx, 0.19 * sy + h}));
  app.play(s.frames(), 2.4);
  int off = 0;
  double top = 0;
  const ClothWorld& w = app.world();
  for (int i = 0; i < w.model.particles(); ++i) {
    off += w.state.x[3 * i + 2] > 0.02f;
    top = std::max(top, double(w.state.x[3 * i + 2]));
  }
  CHECK(top >= h);
  CHECK(off >= 0.95 * w.model.particles());
}

TEST_CASE("pinch-lift: the pinched region rises at least the commanded height", "[cloth][task]") {
  ClothApp app;
  const ClothId id = app.addCloth(flatCloth(0, 0, 0.4, 0.4));
  const double h = 0.25;
  Script s(app);
  s.finger({{0.1, -0.06, 0}, {0.5, -0.015, 0}, {1.5, -0.015, h}, {2.2, -0.015, h}});
  s.finger({{0.1, 0.06, 0}, {0.5, 0.015, 0}, {1.5, 0.015, h}, {2.2, 0.015, h}});
  app.play(s.frames(), 2.1);
  const ClothWorld& w = app.world();
  const double kEngageLossM = 0.01;  // lift lost in the frame in which the pinch engages
  int stuck = 0;
  for (int i = 0; i < w.model.particles(); ++i)
    if (w.state.n_stuck[i]) {
      ++stuck;
      CHECK(w.state.x[3 * i + 2] >= h - kEngageLossM);
    }
  CHECK(stuck > 0);
  // The cloth hangs from the pinch: the particle between the fingers is well up.
  CHECK(pos(w, gridParticle(w, id, 8, 8))[2] >= 0.5 * h);
}

TEST_CASE("separating stacked cloths with stick-to-top", "[cloth][task][layers]") {
  for (bool top_only : {true, false}) {
    ClothApp app;
    const ClothId lower = app.addCloth(flatCloth(-0.05, 0, 0.3, 0.3));
    GridDef up = flatCloth(0.0, 0, 0.3, 0.3);
    up.origin[2] = 0.006f;
    const ClothId upper = app.addCloth(up);
    app.setStickToTopOnly(top_only);
    const auto& W = app.world();
    const auto l0 = centroid(W.model, W.state, Selection{lower.index});
    const auto u0 = centroid(W.model, W.state, Selection{upper.index});
    Script s(app);
    s.finger(drag(0.1, 1.3, 1.5, {0.0, -0.07}, {0.3, -0.07}));
    s.finger(drag(0.1, 1.3, 1.5, {0.0, 0.07}, {0.3, 0.07}));
    app.play(s.frames(), s.end() + 0.5);
    const auto l1 = centroid(W.model, W.state, Selection{lower.index});
    const auto u1 = centroid(W.model, W.state, Selection{upper.index});
    INFO("top only " << top_only << ": upper moved " << u1[0] - u0[0] << ", lower " << l1[0] - l0[0]);
    CHECK(u1[0] - u0[0] >= 0.9 * 0.3);
    if (top_only)
      CHECK(std::fabs(l1[0] - l0[0]) <= 0.05 * 0.3);
    else
      CHECK(l1[0] - l0[0] >= 0.9 * 0.3);
  }
}

TEST_CASE("draping over a sphere and a box: no particle inside after release", "[cloth][task][collide]") {
  const float r = 0.12f;
  for (int shape = 0; shape < 2; ++shape) {
    ClothApp app;
    const Collider c = shape == 0 ? sphereCollider({0, 0, r}, r) : boxCollider({0, 0, 0.1f}, {0.1f, 0.1f, 0.1f});
    app.addCollider(c);
    GridDef d = flatCloth(0, 0, 0.5, 0.5);
    d.origin[2] = 0.35f;
    app.addCloth(d);
    const double kSurfaceSlackM = 1e-4;  // friction moves along the tangent plane, which
                                         // dips into a curved surface by O(step^2 / r)
    auto inside = [&] {
      int n = 0;
      const ClothWorld& w = app.world();
      for (int i = 0; i < w.model.particles(); ++i) {
        std::array<float, 3> p = pos(w, i), nrm{};
        n += projectOut(c, -static_cast<float>(kSurfaceSlackM), p, nrm);
      }
      return n;
    };
    // Drop and drape: 2 s.
    for (int f = 0; f < 120; ++f) app.step();
    CHECK(inside() == 0);
    double top = 0;
    for (int i = 0; i < app.world().model.particles(); ++i)
      top = std::max(top, double(app.world().state.x[3 * i + 2]));
    CHECK(top >= (shape == 0 ? 2 * r : 0.2));  // resting on the shape's top
    // A fast drag along the floor pulls an edge patch into the shape (fig. 2.11)...
    Script s(app);
    s.finger(drag(2.05, 2.25, 2.3, {0.13, 0.0}, {-0.05, 0.0}));
    const auto frames = s.frames();
    app.play(frames, 2.3);
    CHECK(inside() > 0);
    // ...and after release it is pushed out on the next step.
    app.play(frames, s.end() + 0.05);
    CHECK(app.fingers().empty());
    app.step();
    CHECK(inside() == 0);
    for (int f = 0; f < 30; ++f) app.step();
    CHECK(inside() == 0);
    CHECK(allFinite(app.world().state));
  }
}
