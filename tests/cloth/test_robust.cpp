// Never NaN or inf, whatever comes in. Each case of the issue, with its invariant.
#include <catch2/catch.hpp>

#include "cloth/tear.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

ClothWorld clothOnFloor(int& centre) {
  ClothWorld w;
  const ClothId id = addGridCloth(w, flatCloth(0, 0, 0.3, 0.3));
  centre = gridParticle(w, id, 6, 6);
  return w;
}

}  // namespace

TEST_CASE("zero-length constraints and coincident particles stay finite", "[cloth][robust]") {
  // Three particles at one point, joined by rest-0 and rest-0.1 constraints.
  ClothWorld w = customWorld({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0.1f, 0, 1}},
                             {{0, 1, 0.0f}, {1, 2, 0.1f}, {0, 2, 0.1f}, {2, 3, -1}});
  StepSettings s;
  for (int f = 0; f < 120; ++f) stepWorld(w, s, s.frame_dt_s);
  CHECK(allFinite(w.state));
  CHECK(tearOverstretched(w.model, w.state, 100, w.tear_scratch) >= 0);
  CHECK(allFinite(w.state));
}

TEST_CASE("a finger jumping metres in one frame", "[cloth][robust]") {
  int centre = 0;
  ClothWorld w = clothOnFloor(centre);
  StepSettings s;
  const auto p = pos(w, centre);
  const AnchorId f = createAnchor(w.anchors, AnchorKind::Finger, {p[0], p[1], 0}, 0.03f);
  stickParticles(w.model, w.state, w.anchors, f, StickSelect::AllLayers);
  moveAnchor(w.anchors, f, {25.0f, -40.0f, 3.0f});
  for (int k = 0; k < 10; ++k) stepWorld(w, s, s.frame_dt_s);
  CHECK(allFinite(w.state));
  CHECK(dist(pos(w, centre), {25.0f, -40.0f, 3.0f + p[2]}) < 1e-4);
  releaseAnchor(w.model, w.state, w.anchors, f);
  for (int k = 0; k < 120; ++k) stepWorld(w, s, s.frame_dt_s);
  CHECK(allFinite(w.state));
}

TEST_CASE("dt of 0, 10x and non-finite", "[cloth][robust]") {
  int centre = 0;
  ClothWorld w = clothOnFloor(centre);
  w.state.x[3 * centre + 2] += 0.2f;  // something to move
  StepSettings s;
  const auto h0 = stateHash(w.state);
  CHECK(stepWorld(w, s, 0.0).substeps == 0);
  CHECK(stepWorld(w, s, -1.0).substeps == 0);
  CHECK(stepWorld(w, s, std::nan("")).substeps == 0);
  CHECK(stepWorld(w, s, INFINITY).substeps == 0);
  CHECK(stateHash(w.state) == h0);
  const StepReport r = stepWorld(w, s, 10 * s.frame_dt_s);
  CHECK(r.substeps == 10);
  CHECK(allFinite(w.state));
  CHECK(stepWorld(w, s, 1e6).substeps == s.max_substeps);
  CHECK(allFinite(w.state));
}

TEST_CASE("zero iterations", "[cloth][robust]") {
  int centre = 0;
  ClothWorld w = clothOnFloor(centre);
  StepSettings s;
  s.iterations = 0;
  for (int f = 0; f < 60; ++f) stepWorld(w, s, s.frame_dt_s);
  CHECK(allFinite(w.state));
  // Nothing holds the cloth together but nothing pulls it apart on the floor either.
  CHECK(footprintArea(w.model, w.state) == Approx(0.09).epsilon(0.01));
}

TEST_CASE("every particle stuck", "[cloth][robust]") {
  int centre = 0;
  ClothWorld w = clothOnFloor(centre);
  StepSettings s;
  const AnchorId f = createAnchor(w.anchors, AnchorKind::Finger, {0, 0, 0}, 10.0f);
  CHECK(stickParticles(w.model, w.state, w.anchors, f, StickSelect::AllLayers) == w.model.particles());
  const double area = footprintArea(w.model, w.state);
  for (int k = 1; k <= 30; ++k) {
    moveAnchor(w.anchors, f, {0.01f * k, 0, 0.005f * k});
    stepWorld(w, s, s.frame_dt_s);
  }
  CHECK(allFinite(w.state));
  CHECK(footprintArea(w.model, w.state) == Approx(area).epsilon(1e-4));  // moved rigidly
  CHECK(centroid(w.model, w.state)[0] == Approx(0.3).margin(1e-5));
}

TEST_CASE("ten fingers on one particle", "[cloth][robust]") {
  int centre = 0;
  ClothWorld w = clothOnFloor(centre);
  StepSettings s;
  const auto p = pos(w, centre);
  std::vector<AnchorId> fs;
  for (int k = 0; k < 10; ++k) {
    fs.push_back(createAnchor(w.anchors, AnchorKind::Finger, {p[0], p[1], 0}, 0.005f));
    CHECK(stickParticles(w.model, w.state, w.anchors, fs.back(), StickSelect::AllLayers) == 1);
  }
  CHECK(w.state.n_stuck[centre] == 10);
  // They pull in ten directions: the particle goes to the mean of their targets.
  for (int k = 0; k < 10; ++k) {
    const float a = static_cast<float>(k) * 0.628f;
    moveAnchor(w.anchors, fs[k], {p[0] + 0.1f * std::cos(a), p[1] + 0.1f * std::sin(a), 0});
  }
  stepWorld(w, s, s.frame_dt_s);
  CHECK(allFinite(w.state));
  CHECK(dist(pos(w, centre), p) < 1e-3);
  for (int k = 0; k < 9; ++k) releaseAnchor(w.model, w.state, w.anchors, fs[k]);
  CHECK(w.state.n_stuck[centre] == 1);
  CHECK(w.state.w[centre] == 0.0f);
  releaseAnchor(w.model, w.state, w.anchors, fs[9]);
  CHECK(w.state.w[centre] > 0.0f);
  releaseAnchor(w.model, w.state, w.anchors, fs[9]);  // stale id: no-op
  CHECK(w.state.n_stuck[centre] == 0);
  for (int k = 0; k < 30; ++k) stepWorld(w, s, s.frame_dt_s);
  CHECK(allFinite(w.state));
}

TEST_CASE("stale anchor ids are refused after their slot is reused", "[cloth][anchors]") {
  AnchorSet set;
  const AnchorId a = createAnchor(set, AnchorKind::Finger, {0, 0, 0}, 0.1f);
  ClothWorld w = customWorld({{0, 0, 0}}, {});
  releaseAnchor(w.model, w.state, set, a);
  const AnchorId b = createAnchor(set, AnchorKind::Finger, {1, 0, 0}, 0.1f);
  CHECK(b.slot == a.slot);
  CHECK_FALSE(anchorAlive(set, a));
  CHECK(anchorAlive(set, b));
  moveAnchor(set, a, {5, 5, 5});
  CHECK(findAnchor(set, b)->p[0] == 1.0f);
  moveAnchor(set, b, {NAN, 0, 0});  // non-finite positions are ignored
  CHECK(findAnchor(set, b)->p[0] == 1.0f);
}

TEST_CASE("random touches, modes, commands and frame times never give NaN", "[cloth][robust][app]") {
  std::uint64_t rng = 0x9E3779B97F4A7C15ull;  // fixed seed: the test is deterministic
  auto next = [&rng] {
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return static_cast<double>(rng >> 11) / 9007199254740992.0;  // [0, 1)
  };
  ClothAppSettings st;
  st.material.tear_ratio = {1.6f, 1.6f, 1.6f};
  ClothApp app(st);
  app.addCloth(flatCloth(0, 0, 0.4, 0.3));
  app.addCollider(sphereCollider({0.1f, 0.1f, 0.05f}, 0.06f));
  app.addCollider(boxCollider({-0.2f, -0.1f, 0.03f}, {0.05f, 0.05f, 0.03f}));
  app.addCollider(capsuleCollider({-0.1f, 0.2f, 0.02f}, {0.2f, 0.2f, 0.02f}, 0.02f));
  std::vector<touch::Touch> alive;
  std::int64_t next_uid = 1;
  for (int frame = 0; frame < 600; ++frame) {
    const double r = next();
    if (r < 0.02) app.setMode(static_cast<ClothMode>(static_cast<int>(next() * 4)));
    else if (r < 0.04) app.setLiftHotkey(next() < 0.5);
    else if (r < 0.05) app.setStickToTopOnly(next() < 0.5);
    else if (r < 0.06) app.setFingerRadius(static_cast<float>(0.005 + 0.1 * next()));
    else if (r < 0.065) app.scaleRegion(0.5 + next());
    else if (r < 0.07) app.moveRegion(0.2 * (next() - 0.5), 0.2 * (next() - 0.5));
    // Touches: appear, wander (sometimes far off the pad, sometimes NaN), vanish.
    if (alive.size() < 10 && next() < 0.1) {
      touch::Touch t;
      t.uid = next_uid++;
      t.u = next();
      t.v = next();
      alive.push_back(t);
    }
    for (auto& t : alive) {
      t.u += 0.05 * (next() - 0.5);
      t.v += 0.05 * (next() - 0.5);
      if (next() < 0.01) t.u += 20 * (next() - 0.5);  // a jump of metres
      if (next() < 0.005) t.v = std::nan("");
    }
    if (!alive.empty() && next() < 0.08) alive.erase(alive.begin() + static_cast<long>(next() * alive.size()));
    touch::TouchFrame f;
    f.t_s = app.time();
    f.touches = alive;
    app.ingest(f);
    for (auto& t : alive)
      if (!std::isfinite(t.v)) t.v = 0.5;
    const double dt = next() < 0.02 ? 10 * st.step.frame_dt_s : (next() < 0.02 ? 0.0 : st.step.frame_dt_s);
    app.stepDt(dt);
    REQUIRE(allFinite(app.world().state));
  }
  CHECK(app.world().model.particles() >= 13 * 17);
}
