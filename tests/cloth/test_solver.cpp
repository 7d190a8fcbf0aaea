// Unit tests of the solver: eq. 2.1-2.6, seeding, substeps, iterations, anchors.
#include <catch2/catch.hpp>

#include <algorithm>

#include "cloth/anchors.h"
#include "cloth/constraints.h"
#include "cloth/integrate.h"
#include "cloth/tear.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

StepSettings vacuum() {
  StepSettings s;
  s.air_drag = 0;
  s.floor = false;
  s.tearing = false;
  return s;
}

}  // namespace

TEST_CASE("free fall with seeded velocity is exact (x_prev = x - v h + a h^2 / 2)", "[cloth][integrate]") {
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.1, 0.1, 0.05);
  d.shear = d.bend = true;
  addGridCloth(w, d);
  const StepSettings s = vacuum();
  const std::array<float, 3> v{0.5f, -0.25f, 3.0f};
  const double h = s.frame_dt_s;
  seedVelocity(w.model, w.state, 0, w.model.particles(), v, s.gravity, h);
  const auto x0 = pos(w, 4);
  const int frames = 60;
  for (int f = 0; f < frames; ++f) stepWorld(w, s, h);
  const double t = frames * h;
  const std::array<float, 3> expect{static_cast<float>(x0[0] + v[0] * t),
                                    static_cast<float>(x0[1] + v[1] * t),
                                    static_cast<float>(x0[2] + v[2] * t + 0.5 * s.gravity[2] * t * t)};
  CHECK(dist(pos(w, 4), expect) < kFloatPathM);
  // Without seeding (x_prev = x - v h) the error is h/2·|a|·t: orders of magnitude more.
  ClothWorld w2;
  addGridCloth(w2, d);
  seedVelocity(w2.model, w2.state, 0, w2.model.particles(), v, {0, 0, 0}, h);
  for (int f = 0; f < frames; ++f) stepWorld(w2, s, h);
  CHECK(dist(pos(w2, 4), expect) > 0.05);
}

TEST_CASE("pendulum period within 0.5% of 2 pi sqrt(L/g) at 60 Hz", "[cloth][integrate]") {
  ClothWorld w;
  GridDef d;
  d.cols = d.rows = 2;
  const double L = 1.0, theta0 = 0.05;  // small amplitude: T = T0 (1 + theta0^2/16), +0.016%
  d.origin = {0, 0, 2};
  d.edge_u = {0, 0.1f, 0};
  d.edge_v = {static_cast<float>(L * std::sin(theta0)), 0, static_cast<float>(-L * std::cos(theta0))};
  d.fix_first_row = true;
  d.shear = d.bend = false;
  addGridCloth(w, d);
  const StepSettings s = vacuum();
  const int bob = gridParticle(w, ClothId{0}, 1, 0);
  std::vector<double> crossings;
  double x_last = pos(w, bob)[0];
  for (int f = 1; f < 60 * 12; ++f) {
    stepWorld(w, s, s.frame_dt_s);
    const double x = pos(w, bob)[0];
    if (x_last < 0 && x >= 0) crossings.push_back((f - 1 + (-x_last) / (x - x_last)) * s.frame_dt_s);
    x_last = x;
  }
  REQUIRE(crossings.size() >= 4);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double expected = 2 * M_PI * std::sqrt(L / 9.81) * (1 + theta0 * theta0 / 16);
  const double kPendulumTol = 0.005;  // the accuracy requirement
  CHECK(std::fabs(period / expected - 1) < kPendulumTol);
}

TEST_CASE("projection: both free move half each (eq. 2.3-2.4)", "[cloth][constraints]") {
  ClothWorld w = customWorld({{0, 0, 0}, {1.5f, 0, 0}}, {{0, 1, 1.0f}});
  projectConstraint(w.model, w.state, 0, 1.0f);
  CHECK(pos(w, 0)[0] == Approx(0.25).margin(kFloatOneOpM));
  CHECK(pos(w, 1)[0] == Approx(1.25).margin(kFloatOneOpM));
}

TEST_CASE("projection: a stuck end gets zero correction, the free end the full one (eq. 2.5-2.6)",
          "[cloth][constraints]") {
  ClothWorld w = customWorld({{0, 0, 0}, {1.5f, 0.5f, 0}}, {{0, 1, 1.0f}});
  const AnchorId a = createAnchor(w.anchors, AnchorKind::Finger, {0, 0, 0}, 0.01f);
  REQUIRE(stickParticles(w.model, w.state, w.anchors, a, StickSelect::AllLayers) == 1);
  const auto before = pos(w, 0);
  projectConstraint(w.model, w.state, 0, 1.0f);
  CHECK(pos(w, 0) == before);  // bit-identical: w = 0 multiplies the correction
  CHECK(dist(pos(w, 0), pos(w, 1)) == Approx(1.0).margin(kFloatOneOpM));
  // The free end moved along d, by the whole (|d| - r).
  const double len0 = std::hypot(1.5, 0.5);
  CHECK(pos(w, 1)[0] == Approx(1.5 / len0).margin(kFloatOneOpM));
  CHECK(pos(w, 1)[1] == Approx(0.5 / len0).margin(kFloatOneOpM));

  SECTION("both stuck: no correction at all") {
    ClothWorld w2 = customWorld({{0, 0, 0}, {2, 0, 0}}, {{0, 1, 1.0f}});
    const AnchorId b = createAnchor(w2.anchors, AnchorKind::Pin, {1, 0, 0}, 1.5f);
    REQUIRE(stickParticles(w2.model, w2.state, w2.anchors, b, StickSelect::AllLayers) == 2);
    const auto h = stateHash(w2.state);
    solveConstraints(w2.model, w2.state, 5, 1.0f);
    CHECK(stateHash(w2.state) == h);
  }
}

TEST_CASE("constraint error falls as iterations rise (hanging curtain)", "[cloth][constraints]") {
  double last = 1e9;
  for (int it : {1, 2, 5, 10, 20}) {
    ClothWorld w;
    GridDef d;
    d.cols = d.rows = 16;
    d.origin = {-0.5f, 0, 1.2f};
    d.edge_u = {1, 0, 0};
    d.edge_v = {0, 0, -1};
    d.fix_first_row = true;
    addGridCloth(w, d);
    StepSettings s;
    s.floor = false;
    s.tearing = false;
    s.iterations = it;
    for (int f = 0; f < 180; ++f) stepWorld(w, s, s.frame_dt_s);
    const double e = stretchStats(w.model, w.state).max;
    INFO("iterations " << it << " max stretch " << e);
    CHECK(e < last);
    last = e;
  }
  CHECK(last < 0.05);
}

TEST_CASE("a pinned particle tracks its finger exactly", "[cloth][anchors]") {
  ClothWorld w;
  const ClothId id = addGridCloth(w, flatCloth(0, 0, 0.4, 0.4));
  const int p = gridParticle(w, id, 8, 8);
  const std::array<float, 3> start = pos(w, p);
  const AnchorId f = createAnchor(w.anchors, AnchorKind::Finger, {start[0], start[1], 0}, 0.005f);
  REQUIRE(stickParticles(w.model, w.state, w.anchors, f, StickSelect::AllLayers) == 1);
  StepSettings s;
  for (int k = 1; k <= 60; ++k) {
    const float t = k / 60.0f;
    const std::array<float, 3> fp{start[0] + 0.3f * t, start[1] + 0.1f * std::sin(6 * t), 0.05f * t};
    moveAnchor(w.anchors, f, fp);
    stepWorld(w, s, s.frame_dt_s);
    const auto x = pos(w, p);
    const std::array<float, 3> expect{fp[0] + (start[0] - start[0]), fp[1] + (start[1] - start[1]),
                                      fp[2] + (start[2] - 0.0f)};
    REQUIRE(x == expect);
  }
}

TEST_CASE("released particles keep the finger's velocity", "[cloth][anchors]") {
  ClothWorld w = customWorld({{0, 0, 1}}, {});
  StepSettings s = vacuum();
  s.gravity = {0, 0, 0};
  const AnchorId f = createAnchor(w.anchors, AnchorKind::Finger, {0, 0, 1}, 0.01f);
  stickParticles(w.model, w.state, w.anchors, f, StickSelect::AllLayers);
  const float v = 0.6f;  // m/s along x
  for (int k = 1; k <= 10; ++k) {
    moveAnchor(w.anchors, f, {v * k / 60.0f, 0, 1});
    stepWorld(w, s, s.frame_dt_s);
  }
  releaseAnchor(w.model, w.state, w.anchors, f);
  const float x0 = pos(w, 0)[0];
  stepWorld(w, s, s.frame_dt_s);
  const float x1 = pos(w, 0)[0];
  CHECK((x1 - x0) * 60.0 == Approx(v).epsilon(1e-4));
}

TEST_CASE("a frame-time spike is split into capped substeps", "[cloth][step]") {
  StepSettings s;
  int n = 0;
  double h = 0;
  substepPlan(s, s.frame_dt_s, n, h);
  CHECK(n == 1);
  substepPlan(s, 10 * s.frame_dt_s, n, h);
  CHECK(n == 10);
  CHECK(h == Approx(s.frame_dt_s));
  substepPlan(s, 100 * s.frame_dt_s, n, h);
  CHECK(n == s.max_substeps);
  CHECK(h == Approx(s.max_substep_dt_s));  // the rest of the spike is dropped
  s.substeps = 4;
  substepPlan(s, s.frame_dt_s, n, h);
  CHECK(n == 4);
  CHECK(h == Approx(s.frame_dt_s / 4));
}

TEST_CASE("changing the substep length keeps velocity (free fall stays exact)", "[cloth][integrate]") {
  ClothWorld w = customWorld({{0, 0, 10}}, {});
  StepSettings s = vacuum();
  seedVelocity(w.model, w.state, 0, 1, {1, 0, 0}, s.gravity, s.frame_dt_s);
  double t = 0;
  for (int f = 0; f < 30; ++f) t += stepWorld(w, s, s.frame_dt_s).dt_used_s;
  t += stepWorld(w, s, 5 * s.frame_dt_s).dt_used_s;  // a spike: 5 substeps of 1/60
  s.substeps = 4;
  for (int f = 0; f < 30; ++f) t += stepWorld(w, s, s.frame_dt_s).dt_used_s;
  // Velocity in x is exact through every change; z picks up O(h^2) per change only.
  CHECK(pos(w, 0)[0] == Approx(t).margin(kFloatPathM));
  CHECK(pos(w, 0)[2] == Approx(10 - 0.5 * 9.81 * t * t).margin(2e-3));
}

TEST_CASE("model and state: colouring keeps every colour free of shared particles", "[cloth][model]") {
  ClothWorld w;
  const ClothId id = addGridCloth(w, flatCloth(0, 0, 0.5, 0.5));
  const ClothInfo& info = w.cloths[id.index];
  CHECK(info.colors > 1);
  CHECK(info.colors < 63);
  // Cut the constraint list greedily into runs with no particle repeated: with the
  // list sorted by colour there are at most `colors` runs (natural order: thousands).
  std::vector<int> last_seen(w.model.particles(), -1);
  int run_start = 0, runs = 1;
  for (int c = 0; c < w.model.constraints(); ++c) {
    const int i = w.model.ci[c], j = w.model.cj[c];
    if (last_seen[i] >= run_start || last_seen[j] >= run_start) {
      run_start = c;
      ++runs;
    }
    last_seen[i] = last_seen[j] = c;
  }
  CHECK(runs <= info.colors);
  // Bend spans still point at stretch constraints between the right particles.
  for (int c = 0; c < w.model.constraints(); ++c) {
    if (w.model.span_a[c] < 0) continue;
    const int a = w.model.span_a[c], b = w.model.span_b[c];
    CHECK(w.model.type[a] == static_cast<std::uint8_t>(ConstraintType::Stretch));
    CHECK(w.model.type[b] == static_cast<std::uint8_t>(ConstraintType::Stretch));
    const int ends[4] = {w.model.ci[a], w.model.cj[a], w.model.ci[b], w.model.cj[b]};
    int hits = 0;
    for (int e : ends) hits += (e == w.model.ci[c]) + (e == w.model.cj[c]);
    CHECK(hits == 2);
  }
}

TEST_CASE("tethers: a hanging curtain stays within its rest length at few iterations", "[cloth][constraints]") {
  auto hang = [](bool tethers) {
    ClothWorld w;
    GridDef d;
    d.cols = d.rows = 32;
    d.origin = {-0.5f, 0, 1.2f};
    d.edge_u = {1, 0, 0};
    d.edge_v = {0, 0, -1};
    d.fix_first_row = true;
    addGridCloth(w, d);
    StepSettings s;
    s.floor = false;
    s.tearing = false;
    s.tethers = tethers;
    for (int f = 0; f < 180; ++f) stepWorld(w, s, s.frame_dt_s);
    const ClothInfo& ci = w.cloths[0];
    // The bottom row's drop below the rod, relative to the curtain's 1 m length.
    double drop = 0;
    for (int c = 0; c < ci.cols; ++c) drop = std::max(drop, 1.2 - pos(w, gridParticle(w, ClothId{0}, ci.rows - 1, c))[2]);
    return drop;
  };
  const double plain = hang(false), tethered = hang(true);
  INFO("bottom drop: plain " << plain << " m, tethered " << tethered << " m");
  CHECK(plain > 1.1);               // 5 Gauss-Seidel passes leave it >10% long
  CHECK(tethered <= 1.0 + 1e-5);    // tethers cap it at the rest length (float rounding)
  CHECK(tethered > 0.95);           // and it still hangs
}

TEST_CASE("tethers let a torn-off piece fall", "[cloth][constraints]") {
  ClothWorld w;
  GridDef d;
  d.cols = d.rows = 16;
  d.origin = {-0.5f, 0, 1.2f};
  d.edge_u = {1, 0, 0};
  d.edge_v = {0, 0, -1};
  d.fix_first_row = true;
  const ClothId id = addGridCloth(w, d);
  StepSettings s;
  s.floor = false;
  s.tethers = true;
  for (int f = 0; f < 60; ++f) stepWorld(w, s, s.frame_dt_s);
  // Cut every constraint between rows 7 and 8 (and every one crossing them).
  for (int c = 0; c < w.model.constraints(); ++c) {
    const int ri = (w.model.ci[c] - w.cloths[0].first_particle) / d.cols;
    const int rj = (w.model.cj[c] - w.cloths[0].first_particle) / d.cols;
    if (std::min(ri, rj) <= 7 && std::max(ri, rj) >= 8) removeConstraint(w.state, c);
  }
  const int bottom = gridParticle(w, id, 15, 8);
  const float z0 = pos(w, bottom)[2];
  for (int f = 0; f < 30; ++f) stepWorld(w, s, s.frame_dt_s);
  // Free fall for 0.5 s with air drag 0.5/s: about 1.2 m; far more than any stretch.
  CHECK(z0 - pos(w, bottom)[2] > 0.8);
}

TEST_CASE("tethers never move a stuck particle", "[cloth][constraints]") {
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.2, 0.2);
  d.fix_first_row = true;
  const ClothId id = addGridCloth(w, d);
  const int p = gridParticle(w, id, 8, 4);
  const AnchorId f = createAnchor(w.anchors, AnchorKind::Finger, {pos(w, p)[0], pos(w, p)[1], 0}, 0.005f);
  stickParticles(w.model, w.state, w.anchors, f, StickSelect::AllLayers);
  moveAnchor(w.anchors, f, {0, 0.5f, 0});  // far beyond its tether
  StepSettings s;
  s.tethers = true;
  stepWorld(w, s, s.frame_dt_s);
  CHECK(pos(w, p)[1] == Approx(0.5f));
}

TEST_CASE("a hanging chain approaches its catenary", "[cloth][constraints]") {
  // 40 links of 2.5 cm (L = 1 m) hung between fixed ends D = 0.8 m apart.
  const int links = 40;
  const double L = 1.0, D = 0.8;
  std::vector<std::array<float, 3>> p;
  std::vector<Link> chain;
  for (int k = 0; k <= links; ++k) {
    p.push_back({static_cast<float>(-D / 2 + D * k / links), 0, 1.0f});
    if (k > 0) chain.push_back({k - 1, k, static_cast<float>(L / links)});
  }
  ClothWorld w = customWorld(p, chain);
  for (int end : {0, links}) {
    w.model.inv_mass[end] = 0;
    w.model.movable[end] = 0;
    w.state.w[end] = 0;
  }
  StepSettings s;
  s.floor = false;
  s.tearing = false;
  s.iterations = 50;
  s.substeps = 10;    // converged: the links' stretch is checked below
  s.air_drag = 3.0f;  // settle quickly
  for (int f = 0; f < 600; ++f) stepWorld(w, s, s.frame_dt_s);
  const double kConvergedStretch = 1e-3;  // the chain is inextensible to 0.1%
  CHECK(stretchStats(w.model, w.state).max < kConvergedStretch);
  // Catenary z = a cosh(x/a) + c with L = 2 a sinh(D / 2a): solve a by bisection.
  double lo = 0.01, hi = 10;
  for (int it = 0; it < 200; ++it) {
    const double a = 0.5 * (lo + hi);
    (2 * a * std::sinh(D / (2 * a)) > L ? lo : hi) = a;
  }
  const double a = 0.5 * (lo + hi);
  const double sag = a * (std::cosh(D / (2 * a)) - 1);
  const double sag_chain = 1.0 - pos(w, links / 2)[2];
  // A 40-link polygon hangs within a fraction of a link of the smooth curve.
  const double kDiscretisationM = 0.1 * L / links;
  INFO("catenary sag " << sag << " m, chain " << sag_chain << " m, stretch " << stretchStats(w.model, w.state).max);
  CHECK(std::fabs(sag_chain - sag) < kDiscretisationM);
  // And along the chain, each particle is near the curve at its own x.
  for (int k = 0; k <= links; k += 5) {
    const auto q = pos(w, k);
    const double z = 1.0 - sag + a * (std::cosh(q[0] / a) - 1);
    CHECK(std::fabs(q[2] - z) < kDiscretisationM);
  }
}

TEST_CASE("the batched solver is bit-identical to one projection at a time, at every width the CPU has", "[cloth][constraints][determinism]") {
  ClothWorld w;
  addGridCloth(w, flatCloth(0, 0, 0.4, 0.3));
  addGridCloth(w, flatCloth(0.1f, 0, 0.2, 0.2));
  // Every constraint is in a batch, batches tile the list in order.
  const auto& b = w.model.batch_begin;
  REQUIRE(b.size() >= 2);
  CHECK(b.front() == 0);
  CHECK(b.back() == w.model.constraints());
  CHECK(std::is_sorted(b.begin(), b.end()));
  // Scramble positions, tear a few, stick one, make one pair coincident (the
  // degenerate lane): then compare every width with the scalar loop.
  for (size_t i = 0; i < w.state.x.size(); ++i) w.state.x[i] += 0.004f * static_cast<float>((i * 7919) % 11) - 0.02f;
  for (int c = 0; c < w.model.constraints(); c += 37) removeConstraint(w.state, c);
  w.state.w[5] = 0;
  for (int k = 0; k < 3; ++k) w.state.x[3 * w.model.cj[1] + k] = w.state.x[3 * w.model.ci[1] + k];
  ClothState scalar = w.state;
  for (int it = 0; it < 3; ++it)
    for (int c = 0; c < w.model.constraints(); ++c) projectConstraint(w.model, scalar, c, 1.3f);
  const std::uint64_t want = stateHash(scalar);
  const int widest = widestSupportedWidth();
  INFO("widest width on this CPU: " << widest);
  CHECK((widest == 1 || widest == 4 || widest == 8 || widest == 16));
  int tested = 0;
  for (int width : {1, 4, 8, 16}) {
    if (width > widest) continue;
    ClothState s = w.state;
    CHECK(solveConstraints(w.model, s, 3, 1.3f, width, &w.projection) == width);
    INFO("width " << width);
    CHECK(stateHash(s) == want);
    ++tested;
  }
  CHECK(tested >= 2);  // the scalar loop and at least one batch kernel
  // The default (0) is the preferred width.
  ClothState s = w.state;
  CHECK(solveConstraints(w.model, s, 3, 1.3f, 0, &w.projection) == preferredWidth());
  CHECK(stateHash(s) == want);
  // The wide kernels load whole windows only for the groups their plan covers: most
  // of a grid's (the rest go one at a time, which the hashes above include).
  for (const PlanLanes* pl : {&w.projection.lanes8, &w.projection.lanes16}) {
    int planned = 0, groups = 0;
    for (size_t g = 0; g < pl->kind.size(); ++g, ++groups) planned += pl->kind[g] != kPlanGeneric;
    INFO(planned << " of " << groups << " groups of " << pl->width << " planned");
    CHECK(planned * 2 >= groups);
  }
  // A constraint re-pointed after planning (as cutting would) is caught by the
  // kernels' check and projected one at a time: still identical.
  ClothWorld cut = w;
  const int c0 = cut.model.batch_begin[1] + 3;
  std::swap(cut.model.ci[c0], cut.model.cj[c0]);
  ClothState cut_scalar = cut.state;
  for (int c = 0; c < cut.model.constraints(); ++c) projectConstraint(cut.model, cut_scalar, c, 1.3f);
  for (int width : {8, 16}) {
    if (width > widest) continue;
    ClothState s2 = cut.state;
    solveConstraints(cut.model, s2, 1, 1.3f, width, &cut.projection);
    INFO("re-pointed, width " << width);
    CHECK(stateHash(s2) == stateHash(cut_scalar));
  }
}

TEST_CASE("a whole hold-and-jerk run gives one state hash at every SIMD width", "[cloth][step][determinism]") {
  std::uint64_t want = 0;
  for (int width : {1, 4, 8, 16}) {
    if (width > widestSupportedWidth()) continue;
    ClothWorld w;
    GridDef d = flatCloth(0, 0, 0.5, 0.5);
    d.origin[2] = 1.0f;
    const ClothId id = addGridCloth(w, d);
    const AnchorId a = createAnchor(w.anchors, AnchorKind::Finger, pos(w, gridParticle(w, id, 0, 0)), 1e-4f);
    stickParticles(w.model, w.state, w.anchors, a, StickSelect::AllLayers);
    StepSettings st;
    st.simd_width = width;
    st.iterations = 2;
    st.substeps = 3;
    for (int f = 0; f < 40; ++f) {
      auto p = pos(w, gridParticle(w, id, 0, 0));
      p[0] += 0.01f * static_cast<float>(f % 7);
      moveAnchor(w.anchors, a, p);
      stepWorld(w, st, st.frame_dt_s);
    }
    INFO("width " << width);
    if (want == 0) want = stateHash(w.state);
    CHECK(stateHash(w.state) == want);
  }
}
