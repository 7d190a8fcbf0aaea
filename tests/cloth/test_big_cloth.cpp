// Big cloths held by fingers (issue 17): anchor tethers (long-range attachments to the
// held particles) and strain limiting, on the stability sweep's hold-and-jerk case.
#include <catch2/catch.hpp>

#include <algorithm>

#include "cloth/anchor_tethers.h"
#include "cloth/constraints.h"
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

}  // namespace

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

TEST_CASE("anchor tethers and strain limiting are deterministic, at every SIMD width", "[cloth][tethers][determinism]") {
  std::uint64_t want = 0;
  for (int width : {1, 4, 8, 16}) {
    if (width > widestSupportedWidth()) continue;
    StepSettings s = tethersAndLimit();
    s.simd_width = width;
    const HoldAndJerk run(32, s);
    INFO("width " << width);
    if (want == 0) want = stateHash(run.world.state);
    CHECK(stateHash(run.world.state) == want);
  }
  const HoldAndJerk again(32, tethersAndLimit());
  CHECK(stateHash(again.world.state) == want);
}
