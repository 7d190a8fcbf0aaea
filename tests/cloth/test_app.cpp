// ClothApp commands: pins, lift hot-key, pinch-lift, stick-to-top, capture region,
// outputs for rendering, determinism.
#include <catch2/catch.hpp>

#include "cloth_test_context.h"

using namespace clothtest;

TEST_CASE("pin mode: a tap adds a pin that holds the cloth, delete mode removes it", "[cloth][app][pins]") {
  ClothApp app;
  const ClothId id = app.addCloth(flatCloth(0, 0, 0.4, 0.4));
  app.setMode(ClothMode::Pin);
  Script pin(app);
  pin.finger({{0.1, -0.15, -0.15}, {0.2, -0.15, -0.15}});  // a tap at a corner region
  app.play(pin.frames(), 0.5);
  REQUIRE(app.pins().size() == 1);
  const int held = gridParticle(app.world(), id, 2, 2);  // (-0.15, -0.15)
  const auto before = pos(app.world(), held);
  CHECK(app.world().state.n_stuck[held] == 1);
  // Drag the opposite corner: the pinned particle stays put.
  ClothApp& a = app;
  a.setMode(ClothMode::Manipulate);
  Script drag(a);
  drag.finger({{0.6, 0.18, 0.18}, {1.6, 0.4, 0.3}});
  const auto frames = drag.frames();
  std::vector<touch::TouchFrame> shifted = frames;
  for (auto& f : shifted) f.t_s += 0.5;
  a.play(shifted, 2.5);
  CHECK(pos(a.world(), held) == before);
  CHECK(centroid(a.world().model, a.world().state)[0] > 0.05);  // the cloth did move
  // Delete: a tap on the pin.
  a.setMode(ClothMode::DeletePin);
  Script del(a);
  del.finger({{2.6, -0.14, -0.15}, {2.7, -0.14, -0.15}});
  auto df = del.frames();
  for (auto& f : df) f.t_s += 0.0;  // already in the app's time base
  a.play(df, 3.2);
  CHECK(a.pins().empty());
  CHECK(a.world().state.n_stuck[held] == 0);
}

TEST_CASE("a long press in pin mode is not a tap, a tap on empty floor adds no pin", "[cloth][app][pins]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.2, 0.2));
  app.setMode(ClothMode::Pin);
  Script s(app);
  s.finger({{0.1, 0.0, 0.0}, {1.2, 0.0, 0.0}});
  s.finger({{1.5, 0.4, 0.3}, {1.6, 0.4, 0.3}});
  app.play(s.frames(), 2.0);
  CHECK(app.pins().empty());
}

TEST_CASE("lift hot-key: pad-y motion of a sticky finger moves it along +z", "[cloth][app][lift]") {
  ClothApp app;
  const ClothId id = app.addCloth(flatCloth(0, 0, 0.4, 0.4));
  app.setLiftHotkey(true);
  Script s(app);
  const double h = 0.15;  // commanded lift: pad motion worth 0.15 m "up" (away)
  s.finger({{0.1, 0, 0}, {1.1, 0, h}, {2.0, 0, h}});
  app.play(s.frames(), 1.9);
  REQUIRE(app.fingers().size() == 1);
  CHECK(app.fingers()[0].lifting);
  CHECK(app.fingers()[0].p[2] == Approx(h).margin(1e-4));
  CHECK(app.fingers()[0].p[1] == Approx(0).margin(1e-4));  // y did not change
  const int c = gridParticle(app.world(), id, 8, 8);
  CHECK(pos(app.world(), c)[2] >= h);
}

TEST_CASE("pinch-lift: two fingers close together over cloth lift along +z", "[cloth][app][pinch]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.5, 0.5));
  Script s(app);
  const double h = 0.2;
  // Two fingers 0.16 m apart slide together to 0.03 m (pinch), then up the pad by h.
  s.finger({{0.1, -0.08, 0}, {0.6, -0.015, 0}, {1.4, -0.015, h}, {1.8, -0.015, h}});
  s.finger({{0.1, 0.08, 0}, {0.6, 0.015, 0}, {1.4, 0.015, h}, {1.8, 0.015, h}});
  app.play(s.frames(), 1.7);
  const auto f = app.fingers();
  REQUIRE(f.size() == 2);
  CHECK(f[0].pinched);
  CHECK(f[1].pinched);
  // The pinched region rises at least the commanded height (less the lift that was
  // lost while the pinch engaged: under one frame of motion).
  const double kEngageLossM = 0.01;
  double top = 0;
  for (int i = 0; i < app.world().model.particles(); ++i)
    if (app.world().state.n_stuck[i] > 0) top = std::max(top, double(app.world().state.x[3 * i + 2]));
  CHECK(top >= h - kEngageLossM);
  CHECK(f[0].p[2] >= h - kEngageLossM);
}

TEST_CASE("pinch group ends when the fingers part", "[cloth][app][pinch]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.5, 0.5));
  Script s(app);
  s.finger({{0.1, -0.08, 0}, {0.5, -0.015, 0}, {0.8, -0.015, 0.05}, {1.2, -0.2, 0.05}, {1.6, -0.2, 0.05}});
  s.finger({{0.1, 0.08, 0}, {0.5, 0.015, 0}, {0.8, 0.015, 0.05}, {1.2, 0.2, 0.05}, {1.6, 0.2, 0.05}});
  app.play(s.frames(), 0.8);
  REQUIRE(app.fingers().size() == 2);
  CHECK(app.fingers()[0].pinched);
  app.play(s.frames(), 1.5);
  CHECK_FALSE(app.fingers()[0].pinched);
  CHECK_FALSE(app.fingers()[1].pinched);
}

TEST_CASE("stick to top only takes just the topmost layer under the finger", "[cloth][app][layers]") {
  for (bool top_only : {false, true}) {
    ClothApp app;
    const ClothId a = app.addCloth(flatCloth(0, 0, 0.3, 0.3));
    GridDef upper = flatCloth(0.1, 0, 0.3, 0.3);
    upper.origin[2] = 0.006f;
    app.addCloth(upper);
    app.setStickToTopOnly(top_only);
    Script s(app);
    s.finger({{0.1, 0.05, 0}, {0.2, 0.05, 0}});
    app.play(s.frames(), 0.15);
    int on_a = 0, on_b = 0;
    for (int i = 0; i < app.world().model.particles(); ++i) {
      if (!app.world().state.n_stuck[i]) continue;
      (app.world().model.cloth_of[i] == a.index ? on_a : on_b) += 1;
    }
    CHECK(on_b > 0);
    CHECK((on_a > 0) == !top_only);
  }
}

TEST_CASE("capture region: moved, resized, aspect clamped unless overridden", "[cloth][app][region]") {
  ClothApp app;
  CHECK(app.region().half_y == Approx(app.region().half_x * 3.0 / 4.0));
  touch::Region r;
  r.half_x = 1.0;
  r.half_y = 0.2;
  app.setRegion(r);
  CHECK(app.region().half_y == Approx(0.75));  // clamped to the 4:3 pad
  app.setAspectOverride(0.5);
  CHECK(app.region().half_y == Approx(0.5));
  app.scaleRegion(0.5);
  CHECK(app.region().half_x == Approx(0.5));
  CHECK(app.region().half_y == Approx(0.25));
  app.setAspectOverride(std::nullopt);
  CHECK(app.region().half_y == Approx(0.375));
  // A finger at the pad centre grabs the cloth under the moved region's centre.
  const ClothId id = app.addCloth(flatCloth(2.0, 1.0, 0.3, 0.3));
  app.moveRegion(2.0, 1.0);
  touch::TouchFrame f;
  f.t_s = 0;
  touch::Touch t;
  t.uid = 1;
  t.u = 0.5;
  t.v = 0.5;
  f.touches.push_back(t);
  app.ingest(f);
  REQUIRE(app.fingers().size() == 1);
  CHECK(app.fingers()[0].p[0] == Approx(2.0));
  CHECK(app.fingers()[0].stuck > 0);
  CHECK(app.world().state.n_stuck[gridParticle(app.world(), id, 6, 6)] == 1);
  // Smaller region, finer control: a pad step of 0.1 moves the finger 0.1 * 2a.
  t.u = 0.6;
  f.touches[0] = t;
  app.ingest(f);
  CHECK(app.fingers()[0].p[0] == Approx(2.0 + 0.1 * 2 * app.region().half_x));
}

TEST_CASE("outputs for rendering: positions, visible triangles, fingers, pins", "[cloth][app]") {
  ClothApp app;
  GridDef d = flatCloth(0, 0, 0.2, 0.2);
  d.material.tear_ratio = {1.2f, 1.2f, 1.2f};
  app.addCloth(d);
  CHECK(app.positions().size() == 3u * 81u);
  CHECK(app.visibleTriangles().size() == 3u * 2u * 64u);
  Script s(app);
  s.finger({{0.1, -0.07, 0}, {0.6, -0.3, 0}, {0.7, -0.3, 0}});
  s.finger({{0.1, 0.07, 0}, {0.6, 0.3, 0}, {0.7, 0.3, 0}});
  app.play(s.frames(), 0.65);
  CHECK(app.fingers().size() == 2);
  CHECK(app.visibleTriangles().size() < 3u * 2u * 64u);  // torn triangles are hidden
}

TEST_CASE("determinism: the same touches give the identical state hash", "[cloth][app][determinism]") {
  auto run = [] {
    ClothApp app;
    GridDef d = flatCloth(0, 0, 0.4, 0.3);
    d.material.tear_ratio = {1.8f, 1.8f, 1.8f};
    app.addCloth(d);
    app.addCollider(sphereCollider({0.3f, 0.2f, 0.05f}, 0.08f));
    Script s(app);
    s.finger({{0.1, -0.15, 0}, {0.8, -0.3, 0.05}, {1.5, -0.1, 0.1}});
    s.finger({{0.2, 0.15, 0.1}, {0.9, 0.35, 0.2}, {1.4, 0.3, 0.1}});
    s.finger({{0.3, 0.0, -0.1}, {1.0, 0.05, -0.25}});
    app.play(s.frames(), 2.5);
    return stateHash(app.world().state);
  };
  const auto h1 = run();
  CHECK(h1 == run());
}

TEST_CASE("finger radius from the touch's contact area, when enabled", "[cloth][app]") {
  auto stuckWith = [](bool from_area, double area) {
    ClothAppSettings st;
    st.radius_from_touch_area = from_area;
    ClothApp app(st);
    app.addCloth(flatCloth(0, 0, 0.4, 0.4));
    touch::TouchFrame f;
    touch::Touch t;
    t.uid = 1;
    t.u = t.v = 0.5;
    t.area = area;
    f.touches.push_back(t);
    app.ingest(f);
    return app.fingers()[0];
  };
  const FingerView fixed = stuckWith(false, 0.02);
  CHECK(fixed.radius == Approx(0.03f));
  // 2% of a 1 m x 0.75 m region: a disc of 0.015 m^2, radius 0.069 m.
  const FingerView big = stuckWith(true, 0.02);
  CHECK(big.radius == Approx(std::sqrt(0.02 * 0.75 / M_PI)).epsilon(1e-5));
  CHECK(big.stuck > 3 * fixed.stuck);
  CHECK(stuckWith(true, 1e-9).radius == Approx(0.25f * 0.03f));  // clamped
}

TEST_CASE("cloth modes: each name reads back as its mode; unknown names are none", "[app]") {
  using sticky::cloth::ClothMode;
  int n = 0;
  for (const ClothMode m : {ClothMode::Create, ClothMode::Manipulate, ClothMode::Pin, ClothMode::DeletePin,
                            ClothMode::Cut, ClothMode::Stitch, ClothMode::Smooth}) {
    const auto back = sticky::cloth::clothModeFromName(sticky::cloth::clothModeName(m));
    REQUIRE(back);
    CHECK(*back == m);
    CHECK(sticky::cloth::clothModeNames().find(sticky::cloth::clothModeName(m)) != std::string::npos);
    ++n;
  }
  CHECK(n == 7);
  CHECK_FALSE(sticky::cloth::clothModeFromName("delete pin"));
  CHECK_FALSE(sticky::cloth::clothModeFromName(""));
  CHECK(sticky::cloth::clothModeNames() == "create, manipulate, pin, delete_pin, cut, stitch, smooth");
}

TEST_CASE("tear scale: every constraint's tear ratio, present and made later, takes the product of the factors",
          "[app]") {
  ClothAppSettings s;
  ClothApp app(s);
  app.addCloth(flatCloth(0, 0, 0.2, 0.2));
  const std::vector<float> base = app.world().model.tear_ratio;
  app.step();
  CHECK(app.world().model.tear_ratio == base);  // scale 1: untouched, bit for bit
  app.scaleTearRatios(1.25);
  app.scaleTearRatios(2.0);
  CHECK(app.tearScale() == Approx(2.5));
  for (size_t i = 0; i < base.size(); ++i)
    CHECK(app.world().model.tear_ratio[i] == base[i] * 1.25f * 2.0f);
  // A cloth added now takes the scale at the end of the next step.
  app.addCloth(flatCloth(0.5, 0, 0.2, 0.2));
  const size_t n = app.world().model.tear_ratio.size();
  REQUIRE(n == 2 * base.size());
  const float fresh = app.world().model.tear_ratio[n - 1];
  app.step();
  CHECK(app.world().model.tear_ratio[n - 1] == fresh * static_cast<float>(2.5));
  CHECK(app.world().model.tear_ratio[0] == base[0] * 1.25f * 2.0f);  // the old ones not twice
}
