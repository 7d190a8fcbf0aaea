// Big cloths held by fingers (issue 17): anchor tethers (long-range attachments to the
// held particles), strain limiting and its coarse levels along the grid lines, on the
// stability sweep's hold-and-jerk case.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>

#include "cloth/anchor_tethers.h"
#include "cloth/constraints.h"
#include "cloth/hold_patch.h"
#include "cloth/stretch_hierarchy.h"
#include "cloth/stretch_limit.h"
#include "cloth/tear.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

// The stability sweep's case (bench/cloth_stability_bench.cpp): a 1 m cloth of n x n
// with the app's default material (bend 0.1), no tearing, held 1.5 m up by two
// one-particle fingers at the corners of one edge: it drops and hangs (1 s), one
// finger jerks 0.3 m along the edge and back at 3 m/s twice (0.4 s), both hold still
// (0.6 s). Records the largest stretch of any frame.
struct HoldAndJerk {
  ClothWorld world;
  double peak_stretch = 0;  // over every frame
  double end_stretch = 0;   // after the last frame
  double end_p90 = 0;       // 90th percentile of the stretch constraints' stretch at the end
  bool finite = true;

  HoldAndJerk(int n, StepSettings s) {
    GridDef def;
    def.cols = def.rows = n;
    def.origin = {-0.5f, -0.5f, 1.5f};
    def.edge_u = {1, 0, 0};
    def.edge_v = {0, 1, 0};
    def.mass_kg = 0.2f;
    def.material.tear_ratio = {0, 0, 0};
    const ClothId id = addGridCloth(world, def);
    s.tearing = false;
    s.max_substep_dt_s = s.frame_dt_s;
    const auto a0 = pos(world, gridParticle(world, id, 0, 0)), b0 = pos(world, gridParticle(world, id, 0, n - 1));
    const AnchorId fa = createAnchor(world.anchors, AnchorKind::Finger, a0, 1e-4f);
    const AnchorId fb = createAnchor(world.anchors, AnchorKind::Finger, b0, 1e-4f);
    stickParticles(world.model, world.state, world.anchors, fa, StickSelect::AllLayers);
    stickParticles(world.model, world.state, world.anchors, fb, StickSelect::AllLayers);
    for (int f = 0; f < 120; ++f) {
      const double tj = (f + 1) * s.frame_dt_s - 1.0;
      auto a = a0;
      if (tj > 0 && tj < 0.4) a[0] += static_cast<float>(0.3 * (1 - std::fabs(std::fmod(tj, 0.2) - 0.1) / 0.1));
      moveAnchor(world.anchors, fa, a);
      stepWorld(world, s, s.frame_dt_s);
      const double st = stretchStats(world.model, world.state).max;
      finite = finite && allFinite(world.state) && std::isfinite(st);
      peak_stretch = std::max(peak_stretch, st);
    }
    end_stretch = stretchStats(world.model, world.state).max;
    std::vector<double> e;
    for (int c = 0; c < world.model.constraints(); ++c)
      if (world.model.type[c] == static_cast<std::uint8_t>(ConstraintType::Stretch))
        e.push_back(dist(pos(world, world.model.ci[c]), pos(world, world.model.cj[c])) / world.model.rest[c] - 1);
    std::nth_element(e.begin(), e.begin() + e.size() * 9 / 10, e.end());
    end_p90 = e[e.size() * 9 / 10];
  }
};

// The new method at the budget of the goal: 1 iteration x 8 substeps, anchor
// tethers, stretch limited to 4% in 4 passes.
StepSettings tethersAndLimit() {
  StepSettings s;
  s.iterations = 1;
  s.substeps = 8;
  s.anchor_tethers = true;
  s.stretch_limit = 0.04f;
  s.stretch_limit_passes = 4;
  return s;
}

// The hierarchical limit at the budget: 1 iteration x 2 substeps, anchor
// tethers, stretch limited to 4% by two sweeps a substep of every coarse level of the
// columns and rows (2 passes each) and 4 passes (the bench's "tethers+hlimit").
StepSettings tethersAndHierarchicalLimit() {
  StepSettings s;
  s.iterations = 1;
  s.substeps = 2;
  s.anchor_tethers = true;
  s.stretch_limit = 0.04f;
  s.stretch_limit_passes = 4;
  s.stretch_limit_levels = 16;
  s.stretch_limit_coarse_passes = 2;
  s.stretch_limit_sweeps = 2;
  return s;
}

// The hierarchical limit with hold patches (the bench's "tethers+hlimit+holds"): the
// coarse levels at a quarter of the limit and 16 passes more a substep over the stretch
// constraints within 0.09 m of a held particle.
StepSettings tethersHierarchicalLimitAndHolds() {
  StepSettings s = tethersAndHierarchicalLimit();
  s.stretch_limit_coarse_scale = 0.25f;
  s.stretch_limit_hold_radius_m = 0.09f;
  s.stretch_limit_hold_passes = 16;
  return s;
}

// Rest distance of two particles, m.
double restDist(const ClothWorld& w, int a, int b) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = w.model.rest_x[3 * a + k] - w.model.rest_x[3 * b + k];
    d2 += d * d;
  }
  return std::sqrt(d2);
}

}  // namespace

TEST_CASE("the coarse levels of a grid's lines: kept particles nested, rest lengths the fine path lengths, "
          "interpolation from the two kept particles around",
          "[cloth][hierarchy]") {
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.4, 0.2);  // 17 x 9
  d.wrinkle_amplitude_m = 0.02f;          // a rippled rest shape: path longer than chord
  d.wrinkle_waves = 3;
  const ClothId id = addGridCloth(w, d);
  ensureStretchHierarchy(w);
  const int cols = 17, rows = 9;
  const StretchHierarchy& h = w.stretch_hierarchy;
  REQUIRE(h.family[0].size() == 3);  // 9 -> 5 -> 3 -> 2 rows kept
  REQUIRE(h.family[1].size() == 4);  // 17 -> 9 -> 5 -> 3 -> 2 columns kept
  for (int dir = 0; dir < 2; ++dir) {
    const int len = dir == 0 ? rows : cols, lines = dir == 0 ? cols : rows;
    auto at = [&](int along, int line) {
      return dir == 0 ? gridParticle(w, id, along, line) : gridParticle(w, id, line, along);
    };
    auto alongOf = [&](int p) { return dir == 0 ? (p - at(0, 0)) / cols : (p - at(0, 0)) % cols; };
    int kept = len;
    for (const StretchLevel& L : h.family[dir]) {
      const int next = static_cast<int>(L.ci.size()) / lines + 1;  // kept per line on this level
      CHECK(next == (kept + 1) / 2 + (kept % 2 == 0 ? 1 : 0));     // every other one, and the last
      for (size_t c = 0; c < L.ci.size(); ++c) {
        const int a = alongOf(L.ci[c]), b = alongOf(L.cj[c]);
        REQUIRE(a < b);
        const int line = dir == 0 ? (L.ci[c] - at(0, 0)) % cols : (L.ci[c] - at(0, 0)) / cols;
        double path = 0;
        for (int v = a; v < b; ++v) path += restDist(w, at(v, line), at(v + 1, line));
        CHECK(L.rest[c] == Approx(path).margin(kFloatOneOpM));
        CHECK(L.rest[c] > restDist(w, L.ci[c], L.cj[c]) - kFloatOneOpM);  // never shorter than the chord
      }
      CHECK(static_cast<int>(L.fine.size()) == (kept - next) * lines);  // the dropped ones
      for (size_t f = 0; f < L.fine.size(); ++f) {
        const int v = alongOf(L.fine[f]), v0 = alongOf(L.from[2 * f]), v1 = alongOf(L.from[2 * f + 1]);
        CHECK(v0 < v);
        CHECK(v < v1);
        CHECK(L.weight[2 * f] + L.weight[2 * f + 1] == Approx(1.0f).margin(1e-6));
        CHECK(L.weight[2 * f + 1] == Approx(double(v - v0) / (v1 - v0)).margin(1e-6));
      }
      kept = next;
    }
    CHECK(kept == 2);
  }
}

TEST_CASE("a cloth hung from its first row and stretched 10% down its columns is within the limit after one "
          "hierarchical sweep; plain passes leave it far over",
          "[cloth][hierarchy]") {
  auto stretched = [] {
    auto w = std::make_unique<ClothWorld>();
    GridDef d;
    d.cols = d.rows = 128;
    d.origin = {-0.5f, -0.5f, 1.0f};
    d.edge_u = {1, 0, 0};
    d.edge_v = {0, 1, 0};
    d.fix_first_row = true;
    addGridCloth(*w, d);
    ensureStretchHierarchy(*w);
    for (int p = 0; p < w->model.particles(); ++p) w->state.x[3 * p + 1] = -0.5f + 1.1f * (w->state.x[3 * p + 1] + 0.5f);
    return w;
  };
  // One sweep: the coarse levels (2 passes each), then 4 passes. The coarsest level
  // shortens each column's two ends to 1.04 m and interpolation carries that down the
  // column, so every link is at 4% (to rounding) before the passes even start.
  auto h = stretched();
  REQUIRE(stretchStats(h->model, h->state).max == Approx(0.1).margin(1e-4));
  limitStretchCoarse(h->model, h->state, h->stretch_hierarchy, 0.04f, 16, 2);
  limitStretch(h->model, h->state, h->projection, 0.04f, 4);
  CHECK(stretchStats(h->model, h->state).max < 0.04 + 1e-4);
  CHECK(stretchStats(h->model, h->state).max > 0.04 - 1e-4);  // shortened to the limit, not beyond
  // The plain limit at 64 passes: the correction crosses a constraint a pass, and the
  // shortened links near the rod pull the next ones longer (measured 0.16).
  auto p = stretched();
  limitStretch(p->model, p->state, p->projection, 0.04f, 64);
  CHECK(stretchStats(p->model, p->state).max > 0.1);
  // Torn: the coarse levels are off (their grid lines no longer hold).
  auto t = stretched();
  const auto before = t->state.x;
  t->state.tears = 1;
  limitStretchCoarse(t->model, t->state, t->stretch_hierarchy, 0.04f, 16, 2);
  CHECK(t->state.x == before);
}

TEST_CASE("the coarse levels are built only once the hierarchical limit is on: none while it is off, then "
          "the levels of every grid cloth, appended for one added later, kept",
          "[cloth][hierarchy]") {
  auto empty = [](const StretchHierarchy& h) {
    return h.family[0].empty() && h.family[1].empty() && h.family[0].capacity() == 0 &&
           h.family[1].capacity() == 0 && h.x_start.capacity() == 0 && h.end_particle == 0 && h.cloths_built == 0;
  };
  // The levels a world of these cloths would have, built at once.
  auto builtAtOnce = [](std::initializer_list<GridDef> defs) {
    auto w = std::make_unique<ClothWorld>();
    for (const GridDef& d : defs) addGridCloth(*w, d);
    ensureStretchHierarchy(*w);
    return w;
  };
  auto same = [](const StretchHierarchy& a, const StretchHierarchy& b) {
    bool eq = a.end_particle == b.end_particle && a.x_start.size() == b.x_start.size() &&
              a.cloths_built == b.cloths_built;
    for (int dir = 0; dir < 2 && eq; ++dir) {
      eq = a.family[dir].size() == b.family[dir].size();
      for (size_t k = 0; eq && k < a.family[dir].size(); ++k) {
        const StretchLevel &p = a.family[dir][k], &q = b.family[dir][k];
        eq = p.ci == q.ci && p.cj == q.cj && p.rest == q.rest && p.fine == q.fine && p.from == q.from &&
             p.weight == q.weight;
      }
    }
    return eq;
  };
  // Off (the default solver, the plain limit, levels without a limit): nothing built.
  const HoldAndJerk plain(32, tethersAndLimit());
  CHECK(empty(plain.world.stretch_hierarchy));
  const HoldAndJerk thesis(32, StepSettings{});
  CHECK(empty(thesis.world.stretch_hierarchy));
  StepSettings levels_only = tethersAndHierarchicalLimit();
  levels_only.stretch_limit = 0;
  const HoldAndJerk unlimited(32, levels_only);
  CHECK(empty(unlimited.world.stretch_hierarchy));
  // On: the first frame builds them, for every grid cloth in the world.
  const GridDef a = flatCloth(0, 0, 0.4, 0.2);  // 17 x 9
  GridDef b = flatCloth(0, 0, 0.2, 0.4);        // 9 x 17
  b.origin[2] = 0.1f;
  ClothWorld w;
  addGridCloth(w, a);
  StepSettings off = tethersAndHierarchicalLimit();
  off.stretch_limit_levels = 0;
  stepWorld(w, off, off.frame_dt_s);
  CHECK(empty(w.stretch_hierarchy));
  const StepSettings on = tethersAndHierarchicalLimit();
  stepWorld(w, on, on.frame_dt_s);
  CHECK(w.stretch_hierarchy.family[0].size() == 3);  // 9 -> 5 -> 3 -> 2 rows kept
  CHECK(w.stretch_hierarchy.family[1].size() == 4);  // 17 -> 9 -> 5 -> 3 -> 2 columns kept
  CHECK(same(w.stretch_hierarchy, builtAtOnce({a})->stretch_hierarchy));
  // A cloth added later: appended the next frame it is on, as if both were there at once.
  addGridCloth(w, b);
  stepWorld(w, on, on.frame_dt_s);
  CHECK(w.stretch_hierarchy.cloths_built == 2);
  CHECK(w.stretch_hierarchy.end_particle == w.model.particles());
  CHECK(same(w.stretch_hierarchy, builtAtOnce({a, b})->stretch_hierarchy));
  // Off again: kept (turning it back on costs nothing).
  stepWorld(w, off, off.frame_dt_s);
  CHECK(same(w.stretch_hierarchy, builtAtOnce({a, b})->stretch_hierarchy));
  // Torn before it was ever on: never built (the coarse levels would not run).
  ClothWorld t;
  addGridCloth(t, a);
  t.state.tears = 1;
  stepWorld(t, on, on.frame_dt_s);
  CHECK(empty(t.stretch_hierarchy));
}

TEST_CASE("an anchor tether pulls a particle back onto the sphere of its rest distance to the held one",
          "[cloth][tethers]") {
  ClothWorld w;
  const ClothId id = addGridCloth(w, flatCloth(0, 0, 0.2, 0.2));  // 9 x 9, spacing 0.025 m
  const int held = gridParticle(w, id, 0, 0), far = gridParticle(w, id, 8, 8), near = gridParticle(w, id, 1, 0);
  const AnchorId a = createAnchor(w.anchors, AnchorKind::Finger, pos(w, held), 1e-4f);
  REQUIRE(stickParticles(w.model, w.state, w.anchors, a, StickSelect::AllLayers) == 1);
  updateAnchorTethers(w.model, w.state, w.anchors, w.anchor_tethers);
  const double rest = std::sqrt(2.0) * 0.2;  // rest distance corner to corner
  // Far particle pulled 1 m away: back onto the sphere, along the same direction.
  w.state.x[3 * far] += 1.0f;
  const auto before_near = pos(w, near), held_p = pos(w, held);
  applyAnchorTethers(w.model, w.state, w.anchor_tethers);
  CHECK(dist(pos(w, far), held_p) == Approx(rest).margin(kFloatOneOpM));
  CHECK(pos(w, far)[0] > held_p[0] + 0.2f);  // moved towards the held particle, not elsewhere
  CHECK(pos(w, near) == before_near);       // inside its sphere: untouched, bit for bit
  CHECK(pos(w, held) == held_p);            // the held particle is its anchor's
  // Released: no tethers. A tear: tethers off.
  releaseAnchor(w.model, w.state, w.anchors, a);
  updateAnchorTethers(w.model, w.state, w.anchors, w.anchor_tethers);
  w.state.x[3 * far] += 1.0f;
  auto p = pos(w, far);
  applyAnchorTethers(w.model, w.state, w.anchor_tethers);
  CHECK(pos(w, far) == p);
  const AnchorId b = createAnchor(w.anchors, AnchorKind::Finger, pos(w, held), 1e-4f);
  stickParticles(w.model, w.state, w.anchors, b, StickSelect::AllLayers);
  updateAnchorTethers(w.model, w.state, w.anchors, w.anchor_tethers);
  removeConstraint(w.state, 0);
  w.state.tears += 1;
  applyAnchorTethers(w.model, w.state, w.anchor_tethers);
  CHECK(pos(w, far) == p);
}

TEST_CASE("hold-and-jerk at 128x128: anchor tethers and strain limiting at 8 passes a frame hold better "
          "than the thesis's solver at 32",
          "[cloth][tethers][big]") {
  const HoldAndJerk tl(128, tethersAndLimit());
  StepSettings plain;
  plain.iterations = 1;
  plain.substeps = 32;
  const HoldAndJerk gs(128, plain);
  INFO("tethers+limit 1x8: peak " << tl.peak_stretch << " end " << tl.end_stretch << " end p90 " << tl.end_p90);
  INFO("gs 1x32: peak " << gs.peak_stretch << " end " << gs.end_stretch);
  CHECK(tl.finite);
  // Stable by the sweep's criterion: no stretch constraint ever at twice its rest length
  // (measured peak 0.60); Gauss-Seidel alone at four times the passes is not (3.0).
  CHECK(tl.peak_stretch < 1.0);
  CHECK(gs.peak_stretch > 1.0);
  // At the end of the hold (0.6 s after the jerk) the worst constraint is within 25%
  // (measured 0.18, in the waves the jerk left; nine in ten within 6.5%), against
  // 0.96 for Gauss-Seidel at 1 x 32.
  CHECK(tl.end_stretch < 0.25);
  CHECK(tl.end_p90 < 0.1);
  CHECK(tl.end_stretch < gs.end_stretch / 3);
}

TEST_CASE("hold-and-jerk at 128x128: the hierarchical strain limit at 1 x 2 holds four times closer than the "
          "plain one at 1 x 8",
          "[cloth][hierarchy][big]") {
  const HoldAndJerk hl(128, tethersAndHierarchicalLimit());
  const HoldAndJerk tl(128, tethersAndLimit());
  INFO("tethers+hlimit 1x2: peak " << hl.peak_stretch << " end " << hl.end_stretch << " end p90 " << hl.end_p90);
  INFO("tethers+limit 1x8: peak " << tl.peak_stretch << " end " << tl.end_stretch);
  CHECK(hl.finite);
  // Measured: peak 0.123 against 0.60, end 0.060 against 0.18 (nine in ten within
  // 4.2%). The 5% is not reached: the jerk's waves still stretch the
  // cloth near the moving finger by about 10%.
  CHECK(hl.peak_stretch < 0.2);
  CHECK(hl.peak_stretch < tl.peak_stretch / 3);
  CHECK(hl.end_stretch < 0.08);
  CHECK(hl.end_stretch < tl.end_stretch / 2);
  CHECK(hl.end_p90 < 0.045);
}

namespace {
// The 32 x 32 hold-and-jerk state's hash under settings s at every SIMD width this CPU
// runs, CHECKed equal across them; returns it.
std::uint64_t hashAtEveryWidth(const StepSettings& settings) {
  std::uint64_t want = 0;
  for (int width : {1, 4, 8, 16}) {
    if (width > widestSupportedWidth()) continue;
    StepSettings s = settings;
    s.simd_width = width;
    const HoldAndJerk run(32, s);
    INFO("width " << width);
    if (want == 0) want = stateHash(run.world.state);
    CHECK(stateHash(run.world.state) == want);
  }
  return want;
}
}  // namespace

TEST_CASE("the hierarchical strain limit is deterministic, at every SIMD width", "[cloth][hierarchy][determinism]") {
  const std::uint64_t want = hashAtEveryWidth(tethersAndHierarchicalLimit());
  const HoldAndJerk again(32, tethersAndHierarchicalLimit());
  CHECK(stateHash(again.world.state) == want);
  // And the coarse levels do something: not the plain limit's state.
  StepSettings plain = tethersAndHierarchicalLimit();
  plain.stretch_limit_levels = 0;
  CHECK(stateHash(HoldAndJerk(32, plain).world.state) != want);
}

TEST_CASE("anchor tethers and strain limiting are deterministic, at every SIMD width", "[cloth][tethers][determinism]") {
  const std::uint64_t want = hashAtEveryWidth(tethersAndLimit());
  const HoldAndJerk again(32, tethersAndLimit());
  CHECK(stateHash(again.world.state) == want);
}

TEST_CASE("a hold patch is the stretch constraints with both ends within its radius of a held particle, rebuilt "
          "when the held set changes",
          "[cloth][holds]") {
  ClothWorld w;
  const ClothId id = addGridCloth(w, flatCloth(0, 0, 0.2, 0.2));  // 9 x 9, 25 mm apart
  const auto corner = pos(w, gridParticle(w, id, 0, 0)), other = pos(w, gridParticle(w, id, 0, 8));
  const AnchorId a = createAnchor(w.anchors, AnchorKind::Finger, corner, 1e-4f);
  const AnchorId b = createAnchor(w.anchors, AnchorKind::Finger, other, 1e-4f);
  REQUIRE(stickParticles(w.model, w.state, w.anchors, a, StickSelect::AllLayers) == 1);
  // 2.5 spacings: the particles (r, c) with r^2 + c^2 <= 6.25 are (0, 0..2), (1, 0..2),
  // (2, 0..1); the stretch links among them: 5 along rows, 5 along columns.
  const float radius = 2.5f * static_cast<float>(kSpacingM);
  HoldPatch& patch = w.hold_patch;
  updateHoldPatch(w.model, w.anchors, radius, patch);
  CHECK(patch.constraints.size() == 10);
  for (std::int32_t c : patch.constraints) {
    CHECK(w.model.type[c] == static_cast<std::uint8_t>(ConstraintType::Stretch));
    for (int q : {w.model.ci[c], w.model.cj[c]})
      CHECK(restDist(w, q, gridParticle(w, id, 0, 0)) <= radius + 1e-6);
  }
  REQUIRE(stickParticles(w.model, w.state, w.anchors, b, StickSelect::AllLayers) == 1);
  updateHoldPatch(w.model, w.anchors, radius, patch);
  CHECK(patch.constraints.size() == 20);  // the same around the other corner
  releaseAnchor(w.model, w.state, w.anchors, a);
  updateHoldPatch(w.model, w.anchors, radius, patch);
  CHECK(patch.constraints.size() == 10);
  updateHoldPatch(w.model, w.anchors, 0.0f, patch);
  CHECK(patch.constraints.empty());
}

TEST_CASE("hold-and-jerk at 32x32: hold patches and coarse levels at a quarter of the limit hold a third closer "
          "than the hierarchical limit alone",
          "[cloth][holds]") {
  const HoldAndJerk hl(32, tethersAndHierarchicalLimit());
  const HoldAndJerk holds(32, tethersHierarchicalLimitAndHolds());
  INFO("tethers+hlimit 1x2: peak " << hl.peak_stretch << " end " << hl.end_stretch);
  INFO("tethers+hlimit+holds 1x2: peak " << holds.peak_stretch << " end " << holds.end_stretch);
  CHECK(holds.finite);
  // Measured: peak 0.054 against 0.081 (128 x 128 in the bench: 0.089 against 0.123).
  CHECK(holds.peak_stretch < 0.065);
  CHECK(holds.peak_stretch < 0.75 * hl.peak_stretch);
  CHECK(holds.end_stretch < 0.05);
}

TEST_CASE("hold patches and scaled coarse levels are deterministic, at every SIMD width",
          "[cloth][holds][determinism]") {
  const std::uint64_t want = hashAtEveryWidth(tethersHierarchicalLimitAndHolds());
  const HoldAndJerk again(32, tethersHierarchicalLimitAndHolds());
  CHECK(stateHash(again.world.state) == want);
  CHECK(stateHash(HoldAndJerk(32, tethersAndHierarchicalLimit()).world.state) != want);
}

TEST_CASE("straightening in the first coarse level puts every particle it does not keep midway between the two "
          "it keeps",
          "[cloth][hierarchy]") {
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.025, 0.2);  // 2 columns x 9 rows: only the columns have levels
  const ClothId id = addGridCloth(w, d);
  ensureStretchHierarchy(w);
  REQUIRE(w.stretch_hierarchy.family[1].empty());
  for (int r = 1; r < 9; r += 2)  // a zigzag: odd rows 5 mm sideways
    for (int c = 0; c < 2; ++c) w.state.x[3 * gridParticle(w, id, r, c) + 2] += 0.005f;
  // A limit nothing exceeds: only the straightening moves particles.
  limitStretchCoarse(w.model, w.state, w.stretch_hierarchy, 1.0f, 16, 2, 1.0f, 1);
  for (int r = 1; r < 9; r += 2)
    for (int c = 0; c < 2; ++c) {
      const auto p = pos(w, gridParticle(w, id, r, c)), a = pos(w, gridParticle(w, id, r - 1, c)),
                 b = pos(w, gridParticle(w, id, r + 1, c));
      for (int k = 0; k < 3; ++k) CHECK(std::fabs(p[k] - 0.5 * (a[k] + b[k])) < kFloatOneOpM);
    }
  // Without it the zigzag stays (no constraint is over its limit).
  ClothWorld w2;
  const ClothId id2 = addGridCloth(w2, d);
  ensureStretchHierarchy(w2);
  w2.state.x[3 * gridParticle(w2, id2, 1, 0) + 2] += 0.005f;
  const float z = w2.state.x[3 * gridParticle(w2, id2, 1, 0) + 2];
  limitStretchCoarse(w2.model, w2.state, w2.stretch_hierarchy, 1.0f, 16, 2, 1.0f, 0);
  CHECK(w2.state.x[3 * gridParticle(w2, id2, 1, 0) + 2] == z);
}

TEST_CASE("straightening in the coarse levels is deterministic, at every SIMD width", "[cloth][holds][determinism]") {
  StepSettings s = tethersHierarchicalLimitAndHolds();
  s.stretch_limit_smooth_levels = 2;
  const std::uint64_t want = hashAtEveryWidth(s);
  CHECK(stateHash(HoldAndJerk(32, s).world.state) == want);
  CHECK(stateHash(HoldAndJerk(32, tethersHierarchicalLimitAndHolds()).world.state) != want);
}
