// Non-sticky fingers (thesis ch. 4): in Smooth mode a finger presses the cloth under
// it down to its resting height and slides over it with friction, holding nothing.
#include <catch2/catch.hpp>

#include "cloth_test_context.h"

using namespace clothtest;

namespace {

// A 0.4 m cloth rippled across x, 3 waves of 2 cm (rest lengths of the ripple).
GridDef wrinkled() {
  GridDef d = flatCloth(0, 0, 0.4, 0.3);
  d.wrinkle_amplitude_m = 0.02f;
  d.wrinkle_waves = 3;
  d.material.stiffness = {1.0f, 1.0f, 1.0f};
  return d;
}

// The thesis's 5 x 1 solver lets a ripple on the floor collapse flat at once (it
// compresses in-plane); 10 iterations x 8 substeps keep it (a stiffer cloth).
ClothAppSettings stiffSolver() {
  ClothAppSettings st;
  st.step.iterations = 10;
  st.step.substeps = 8;
  return st;
}

}  // namespace

TEST_CASE("a smoothing finger presses the cloth under it to its resting height", "[cloth][smooth]") {
  ClothApp app(stiffSolver());
  app.addCloth(wrinkled());
  app.setMode(ClothMode::Smooth);
  Script s(app);
  // A crest of the ripple: c/(cols-1) = 1/6, x = -0.2 + 0.4/6.
  const double crest = -0.2 + 0.4 / 6;
  s.finger({{0.05, crest, 0.0}, {0.6, crest, 0.0}});
  app.play(s.frames(), 0.4);
  const ClothWorld& w = app.world();
  const auto under = particlesWhere(w, {0}, [&](float x, float y, float) { return std::hypot(x - crest, y) < 0.02; });
  REQUIRE(!under.empty());
  for (int i : under) CHECK(pos(w, i)[2] <= 0.002 + kFloatOneOpM);
  // Non-sticky: nothing is held.
  CHECK(w.anchors.entries.empty());
  CHECK(app.fingers().size() == 1);
  CHECK(app.fingers()[0].stuck == 0);
}

TEST_CASE("smoothing fingers flatten a wrinkled cloth: height variance -80%", "[cloth][task][smooth]") {
  ClothAppSettings st = stiffSolver();
  // A finger wider than a quarter of the ripple's wavelength (13 cm) presses a whole
  // crest down at once; narrower ones (3-3.5 cm) push it ahead and leave 17-80% of
  // the variance (measured); 4-5 cm ones leave none.
  st.finger_radius_m = 0.05f;
  ClothApp idle(st), app(st);
  idle.addCloth(wrinkled());
  app.addCloth(wrinkled());
  const double v0 = heightVariance(app.world().model, app.world().state);
  app.setMode(ClothMode::Smooth);
  Script s(app);
  for (double y : {-0.12, -0.06, 0.0, 0.06, 0.12})
    for (double dir : {-1.0, 1.0}) s.finger({{0.1, 0.01 * dir, y}, {1.6, 0.3 * dir, y}});
  app.play(s.frames(), s.end() + 1.5);
  idle.play({}, s.end() + 1.5);
  const double v_idle = heightVariance(idle.world().model, idle.world().state);
  const double v1 = heightVariance(app.world().model, app.world().state);
  INFO("height variance " << v0 << " -> idle " << v_idle << ", smoothed " << v1);
  CHECK(v_idle >= 0.8 * v0);  // left alone, the ripple stays
  CHECK(v1 <= 0.2 * v0);      // the 80% reduction
  CHECK(pieceSizes(app.world().model, app.world().state).size() == 1);
  CHECK(allFinite(app.world().state));
}

TEST_CASE("smoothing pushers come and go at the end of the colliders; scene shapes stay", "[cloth][smooth]") {
  ClothApp app;
  app.addCloth(flatCloth(0, 0, 0.2, 0.2));
  app.addCollider(sphereCollider({0.5f, 0.5f, 0.1f}, 0.05f));
  app.setMode(ClothMode::Smooth);
  Script s(app);
  s.finger({{0.05, 0.0, 0.0}, {0.5, 0.05, 0.0}});
  s.finger({{0.05, 0.05, 0.05}, {0.5, 0.05, 0.05}});
  app.play(s.frames(), 0.3);
  const auto& cols = app.world().colliders;
  REQUIRE(cols.size() == 3);  // the sphere, then one pusher per finger
  CHECK(cols[0].kind == ColliderKind::Sphere);
  CHECK(cols[1].kind == ColliderKind::Pusher);
  app.addCollider(sphereCollider({-0.5f, 0.5f, 0.1f}, 0.05f));  // a shape added mid-smoothing
  app.play(s.frames(), s.end() + 0.2);
  REQUIRE(cols.size() == 2);  // fingers gone: the two spheres remain
  CHECK(cols[0].kind == ColliderKind::Sphere);
  CHECK(cols[1].kind == ColliderKind::Sphere);
}
