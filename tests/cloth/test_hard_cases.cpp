// Hard cases (issue 7): a tearing cascade under fast fingers, stiff shear and bend at
// one iteration and many substeps, twenty fingers on one cloth, cloth pressed into a
// box. Each asserts finiteness, bounded motion and recovery once the disturbance ends.
#include <catch2/catch.hpp>

#include <algorithm>

#include "cloth/tear.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

// Largest speed of any particle, m/s (implicit velocity over the last substep).
double maxSpeed(const ClothWorld& w) {
  const double h = w.state.h_last_s;
  if (!(h > 0)) return 0;
  double m = 0;
  for (int i = 0; i < w.model.particles(); ++i) {
    double v2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = double(w.state.x[3 * i + k]) - w.state.x_prev[3 * i + k];
      v2 += d * d;
    }
    m = std::max(m, std::sqrt(v2) / h);
  }
  return m;
}

// Largest |x_j - x_i| / (tear_ratio · rest) over alive tearable constraints: > 1 means
// one is past its tear threshold.
double worstTearFraction(const ClothWorld& w) {
  double worst = 0;
  for (int c = 0; c < w.model.constraints(); ++c) {
    if (!w.state.alive[c] || !(w.model.tear_ratio[c] > 0) || !(w.model.rest[c] > 0)) continue;
    worst = std::max(worst, dist(pos(w, w.model.ci[c]), pos(w, w.model.cj[c])) /
                                (double(w.model.tear_ratio[c]) * w.model.rest[c]));
  }
  return worst;
}

int aliveConstraints(const ClothWorld& w) {
  int n = 0;
  for (auto a : w.state.alive) n += a;
  return n;
}

// Axis-aligned bounds of all particles, world, m.
struct Box3 {
  std::array<double, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
};
Box3 bounds(const ClothWorld& w) {
  Box3 b;
  for (int i = 0; i < w.model.particles(); ++i)
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = std::min(b.lo[k], double(w.state.x[3 * i + k]));
      b.hi[k] = std::max(b.hi[k], double(w.state.x[3 * i + k]));
    }
  return b;
}

}  // namespace

namespace {

// Mean height of all particles, m.
double meanZ(const ClothWorld& w) {
  double z = 0;
  for (int i = 0; i < w.model.particles(); ++i) z += w.state.x[3 * i + 2];
  return z / w.model.particles();
}

// Where the anchors put particle i: the mean over its holds of anchor position plus
// offset, in float as the sticky stage computes it. Requires n_stuck[i] > 0.
std::array<double, 3> anchorTarget(const ClothWorld& w, int i) {
  std::array<double, 3> sum{0, 0, 0};
  int n = 0;
  for (const StickEntry& e : w.anchors.entries) {
    if (e.particle != i) continue;
    for (int k = 0; k < 3; ++k) sum[k] += double(w.anchors.slots[e.slot].p[k] + e.offset[k]);
    ++n;
  }
  for (auto& v : sum) v /= n;
  return sum;
}

// Largest distance of a stuck particle from its anchors' target, m.
double worstAnchorError(const ClothWorld& w) {
  double worst = 0;
  for (int i = 0; i < w.model.particles(); ++i) {
    if (w.state.n_stuck[i] == 0) continue;
    const auto t = anchorTarget(w, i);
    const auto p = pos(w, i);
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (p[k] - t[k]) * (p[k] - t[k]);
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

}  // namespace

// ---- 1. tearing cascade ----

TEST_CASE("tearing cascade: six fingers tear a cloth apart at 20 and 50 m/s", "[cloth][hard][tear]") {
  const double speed = GENERATE(20.0, 50.0);  // m/s, every finger, radially outwards
  const int cap = GENERATE(64, 1 << 20);      // the default tear cap, and none
  CAPTURE(speed, cap);
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.4, 0.4);
  d.material.tear_ratio = {2.0f, 2.0f, 2.0f};
  const ClothId id = addGridCloth(w, d);
  StepSettings s;
  s.max_tears_per_frame = cap;
  const double frame = s.frame_dt_s;
  // Six fingers on a ring of radius 0.12 m, in the floor plane.
  const int nf = 6;
  std::vector<AnchorId> fs;
  std::vector<std::array<float, 3>> vel;
  for (int k = 0; k < nf; ++k) {
    const double a = 2 * M_PI * k / nf;
    const std::array<float, 3> p{float(0.12 * std::cos(a)), float(0.12 * std::sin(a)), 0.002f};
    fs.push_back(createAnchor(w.anchors, AnchorKind::Finger, p, 0.03f));
    REQUIRE(stickParticles(w.model, w.state, w.anchors, fs.back(), StickSelect::AllLayers) > 0);
    vel.push_back({float(speed * std::cos(a)), float(speed * std::sin(a)), 0.0f});
  }
  // Bounds of the scene: the finger paths' box grown by the cloth's diagonal (a piece
  // is never farther from its finger than it is long, and floor friction stops a
  // free one within a substep's travel); nothing is thrown off the floor: a piece
  // snapping back buckles up a few centimetres, a thrown one would fly metres.
  const int move_frames = 5;
  const double reach = 0.12 + speed * frame * move_frames, diag = 0.4 * std::sqrt(2.0);
  const double z_top = 0.25 * diag;
  double v_peak = 0;
  int alive = aliveConstraints(w);
  auto checkFrame = [&](const StepReport& r) {
    REQUIRE(allFinite(w.state));
    const int now = aliveConstraints(w);
    CHECK(now == alive - r.torn);  // the count only falls, by exactly what the tear stage reports
    alive = now;
    const Box3 b = bounds(w);
    CHECK(b.lo[0] >= -reach - diag);
    CHECK(b.hi[0] <= reach + diag);
    CHECK(b.lo[1] >= -reach - diag);
    CHECK(b.hi[1] <= reach + diag);
    CHECK(b.lo[2] >= s.floor_z_m);
    CHECK(b.hi[2] <= z_top);
    v_peak = std::max(v_peak, maxSpeed(w));
  };
  // Tear stage: fingers move 5 frames at full speed.
  for (int f = 0; f < move_frames; ++f) {
    for (int k = 0; k < nf; ++k) {
      auto p = findAnchor(w.anchors, fs[k])->p;
      for (int j = 0; j < 3; ++j) p[j] += static_cast<float>(vel[k][j] * frame);
      moveAnchor(w.anchors, fs[k], p);
    }
    const StepReport r = stepWorld(w, s, frame);
    checkFrame(r);
    if (f == 0) REQUIRE(r.torn > 0);
    // After the tear stage no alive constraint is past its ratio, unless the cap
    // stopped the stage (then it tore exactly cap of them plus spanned bends).
    const double worst = worstTearFraction(w);
    if (cap > w.model.constraints()) CHECK(worst <= 1.0 + 1e-6);
    else CHECK((worst <= 1.0 + 1e-6 || r.torn >= cap));
  }
  const auto pieces = pieceSizes(w.model, w.state, Selection{id.index});
  CHECK(pieces.size() >= static_cast<size_t>(nf));  // torn apart: a piece per finger at least
  // Nothing is flung much faster than the fingers pull it (in the floor plane the
  // peak is the fingers' own speed; a projection that overshot would double it).
  CHECK(v_peak <= 1.5 * speed);
  // Fingers stop (hold 10 frames), then let go; the fragments settle 2 s.
  for (int f = 0; f < 10; ++f) checkFrame(stepWorld(w, s, frame));
  const double ke_release = kineticEnergy(w.model, w.state);
  for (AnchorId f : fs) releaseAnchor(w.model, w.state, w.anchors, f);
  double ke_peak = ke_release;
  for (int f = 0; f < 120; ++f) {
    checkFrame(stepWorld(w, s, frame));
    ke_peak = std::max(ke_peak, kineticEnergy(w.model, w.state));
  }
  const Box3 b = bounds(w);
  // Recovery: every fragment lies on the floor (a crumpled one a few centimetres high
  // at most), nearly still, every remaining constraint back within its ratio.
  CHECK(b.lo[2] >= s.floor_z_m + s.surface_offset_m - kFloatOneOpM);
  CHECK(b.hi[2] <= 0.05);
  CHECK(kineticEnergy(w.model, w.state) <= 1e-2 * ke_peak);
  CHECK(maxSpeed(w) < 0.1);
  CHECK(worstTearFraction(w) <= 1.0);
}

// ---- 2. stiff shear and bend, one iteration, many substeps ----

namespace {

// A 1 m x 1 m cloth of side x side particles held in the air by one corner, every
// constraint type rigid (stiffness 1, no tearing), one iteration and `substeps`
// substeps: it drops and swings from the corner (1 s), the finger jerks it 0.3 m
// sideways and back at 3 m/s twice (0.4 s), holds still (1.6 s), then lets go and
// the cloth falls 2 m to the floor and settles (1 s).
void stiffCornerHang(int side, int substeps) {
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 1.0, 1.0, 1.0 / (side - 1));
  d.origin[2] = 2.0f;
  d.material.stiffness = {1.0f, 1.0f, 1.0f};
  d.material.tear_ratio = {0.0f, 0.0f, 0.0f};
  const ClothId id = addGridCloth(w, d);
  REQUIRE(w.cloths[id.index].cols == side);
  StepSettings s;
  s.iterations = 1;
  s.substeps = substeps;
  s.max_substeps = std::max(s.max_substeps, substeps);
  const double frame = s.frame_dt_s;
  const int corner = gridParticle(w, id, 0, 0);
  const auto p0 = pos(w, corner);
  const AnchorId f = createAnchor(w.anchors, AnchorKind::Finger, p0, 1e-3f);
  REQUIRE(stickParticles(w.model, w.state, w.anchors, f, StickSelect::AllLayers) == 1);
  auto finger = [&](double t) {
    std::array<float, 3> p = p0;
    const double tj = t - 1.0;  // triangle wave, 0.3 m out and back in 0.2 s, twice
    if (tj > 0 && tj < 0.4) p[0] += static_cast<float>(0.3 * (1 - std::fabs(std::fmod(tj, 0.2) - 0.1) / 0.1));
    return p;
  };
  const double mass = d.mass_kg, g = 9.81, diag = std::sqrt(2.0), v_finger = 3.0;
  // Energy bound: a fall of the whole diagonal plus every particle moving at three
  // times the finger's speed. A diverging solver passes it within frames.
  const double ke_bound = mass * g * diag + 0.5 * mass * (3 * v_finger) * (3 * v_finger);
  auto energy = [&] { return kineticEnergy(w.model, w.state) + mass * g * meanZ(w); };  // J, floor at 0
  double ke_peak = 0, stretch_peak = 0, e_hold_start = 0, ke_hold_first = 0, ke_hold_last = 0;
  int k = 0;
  for (; k < 180; ++k) {
    const double t = (k + 1) * frame;
    moveAnchor(w.anchors, f, finger(t));
    stepWorld(w, s, frame);
    REQUIRE(allFinite(w.state));
    CHECK(dist(pos(w, corner), finger(t)) == 0.0);  // the held corner is exactly at the finger
    double far = 0;
    for (int i = 0; i < w.model.particles(); ++i) far = std::max(far, dist(pos(w, i), pos(w, corner)));
    CHECK(far <= 1.25 * diag);  // nothing stretches far beyond the cloth's diagonal
    const double ke = kineticEnergy(w.model, w.state), st = stretchStats(w.model, w.state).max;
    CHECK(ke <= ke_bound);
    CHECK(st <= 4.0);  // no stretch constraint longer than 5x its rest
    ke_peak = std::max(ke_peak, ke);
    stretch_peak = std::max(stretch_peak, st);
    if (k == 83) e_hold_start = energy();
    if (k >= 84 && k < 99) ke_hold_first += ke / 15;
    if (k >= 165) ke_hold_last += ke / 15;
  }
  // Recovery while held still: the finger does no work, so drag and the projections
  // only take energy out; the swinging dies down.
  const double e_hold_end = energy();
  const double stretch_hold_end = stretchStats(w.model, w.state).max;
  CHECK(e_hold_end < e_hold_start);
  CHECK(ke_hold_last < 0.5 * ke_hold_first);
  CHECK(stretch_hold_end < stretch_peak);
  releaseAnchor(w.model, w.state, w.anchors, f);
  for (; k < 240; ++k) {
    stepWorld(w, s, frame);
    REQUIRE(allFinite(w.state));
    CHECK(kineticEnergy(w.model, w.state) <= ke_bound);
  }
  const Box3 b = bounds(w);
  CHECK(b.lo[2] >= s.floor_z_m + s.surface_offset_m - kFloatOneOpM);
  CHECK(b.hi[2] <= 0.3);  // on the floor (crumpled: no cloth-cloth collision keeps it flat)
  CHECK(kineticEnergy(w.model, w.state) < 0.05 * ke_peak);
}

}  // namespace

TEST_CASE("cloth with stiff shear and bend at 64x64, 1 iteration x 16 substeps: finite, bounded, recovers",
          "[cloth][hard][stiff]") {
  stiffCornerHang(64, 16);
}

TEST_CASE("cloth with stiff shear and bend at 64x64, 1 iteration x 32 substeps: finite, bounded, recovers",
          "[cloth][hard][stiff]") {
  stiffCornerHang(64, 32);
}

// ---- 3. twenty fingers on one cloth ----

namespace {

// Twenty fingers grab a 0.6 m cloth on the floor at the points `at` (world xy) with
// radius r, each moves along its own direction (and some up, one down into the
// floor) for 0.5 s, they hold 0.25 s, let go, and the cloth settles 2 s. Checks that
// every stuck particle is at its anchors' mean target after every frame (floor and
// constraints never move it), and recovery after release.
void twentyFingers(const std::vector<std::array<float, 2>>& at, float r, int min_shared) {
  REQUIRE(at.size() == 20);
  ClothWorld w;
  addGridCloth(w, flatCloth(0, 0, 0.6, 0.6));
  StepSettings s;
  const double frame = s.frame_dt_s;
  std::vector<AnchorId> fs;
  std::vector<std::array<float, 3>> vel;
  for (size_t k = 0; k < at.size(); ++k) {
    fs.push_back(createAnchor(w.anchors, AnchorKind::Finger, {at[k][0], at[k][1], 0.0f}, r));
    REQUIRE(stickParticles(w.model, w.state, w.anchors, fs.back(), StickSelect::AllLayers) > 0);
    const double a = 2 * M_PI * (7 * k % 20) / 20.0;  // twenty different headings
    const float vz = k % 5 == 0 ? 0.3f : (k == 7 ? -0.1f : 0.0f);  // four rise, one sinks into the floor
    vel.push_back({float(0.4 * std::cos(a)), float(0.4 * std::sin(a)), vz});
  }
  int shared = 0;
  for (int i = 0; i < w.model.particles(); ++i) shared += w.state.n_stuck[i] > 1;
  CHECK(shared >= min_shared);
  if (min_shared == 0) CHECK(shared == 0);  // distinct spots: no particle held twice
  double worst = 0;
  for (int f = 1; f <= 45; ++f) {
    if (f <= 30)
      for (size_t k = 0; k < fs.size(); ++k) {
        auto p = findAnchor(w.anchors, fs[k])->p;
        for (int j = 0; j < 3; ++j) p[j] += static_cast<float>(vel[k][j] * frame);
        moveAnchor(w.anchors, fs[k], p);
      }
    stepWorld(w, s, frame);
    REQUIRE(allFinite(w.state));
    worst = std::max(worst, worstAnchorError(w));
  }
  CHECK(worst <= kFloatOneOpM);
  // The finger that went 5 cm into the floor holds its particles below it (the floor
  // never moves a stuck particle).
  double zmin = INFINITY;
  for (int i = 0; i < w.model.particles(); ++i) zmin = std::min(zmin, double(w.state.x[3 * i + 2]));
  CHECK(zmin < s.floor_z_m);
  const double stretch_held = stretchStats(w.model, w.state).mean;
  for (AnchorId f : fs) releaseAnchor(w.model, w.state, w.anchors, f);
  for (int i = 0; i < w.model.particles(); ++i) {
    CHECK(w.state.n_stuck[i] == 0);
    CHECK(w.state.w[i] == w.model.inv_mass[i]);
  }
  CHECK(w.anchors.entries.empty());
  double ke_peak = 0;
  for (int f = 0; f < 120; ++f) {
    stepWorld(w, s, frame);
    REQUIRE(allFinite(w.state));
    ke_peak = std::max(ke_peak, kineticEnergy(w.model, w.state));
    // The particles held below the floor are pushed out on the first step.
    if (f == 0) CHECK(bounds(w).lo[2] >= s.floor_z_m + s.surface_offset_m - kFloatOneOpM);
  }
  const Box3 b = bounds(w);
  const StretchStats st = stretchStats(w.model, w.state);
  CHECK(b.lo[2] >= s.floor_z_m + s.surface_offset_m - kFloatOneOpM);
  CHECK(b.hi[2] <= 0.05);  // back on the floor
  CHECK(kineticEnergy(w.model, w.state) <= 1e-2 * ke_peak);
  // The stretch the fingers left relaxes (floor friction holds some of it), and no
  // remaining constraint is past the default tear ratio of 3.
  CHECK(st.mean < 0.5 * stretch_held);
  CHECK(st.max < 2.0);
}

}  // namespace

TEST_CASE("twenty fingers at distinct spots follow exactly and the cloth recovers after release",
          "[cloth][hard][anchors]") {
  std::vector<std::array<float, 2>> at;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) at.push_back({-0.24f + 0.12f * i, -0.18f + 0.12f * j});
  twentyFingers(at, 0.02f, 0);
}

TEST_CASE("twenty fingers in five overlapping groups on one cloth: shared particles go to the mean target",
          "[cloth][hard][anchors]") {
  std::vector<std::array<float, 2>> at;
  for (int g = 0; g < 5; ++g) {
    const double a = 2 * M_PI * g / 5;
    const float cx = float(0.18 * std::cos(a)), cy = float(0.18 * std::sin(a));
    for (int j = 0; j < 4; ++j) at.push_back({cx + 0.015f * (j % 2), cy + 0.015f * (j / 2)});
  }
  twentyFingers(at, 0.03f, 10);
}

// ---- 4. cloth pressed into a box and released ----

TEST_CASE("cloth pressed down into a box and released: nothing stays inside, it rests on or beside the box",
          "[cloth][hard][collide]") {
  const float depth = GENERATE(0.05f, 0.098f);   // half-way, and down to the floor
  const float radius = GENERATE(0.04f, 0.09f);   // a fingertip, and most of the box top
  const int substeps = GENERATE(1, 4);
  CAPTURE(depth, radius, substeps);
  ClothWorld w;
  const Collider box = boxCollider({0, 0, 0.05f}, {0.1f, 0.1f, 0.05f});  // 0.2 x 0.2 x 0.1 m, on the floor
  const float top = 0.1f;
  w.colliders.push_back(box);
  GridDef d = flatCloth(0, 0, 0.4, 0.4);
  d.origin[2] = 0.12f;
  addGridCloth(w, d);
  StepSettings s;
  s.substeps = substeps;
  const double frame = s.frame_dt_s;
  const float off = s.surface_offset_m;
  const float slack = 1e-4f;  // friction moves along the face plane: rounding only
  auto inside = [&] {
    int n = 0;
    for (int i = 0; i < w.model.particles(); ++i) {
      std::array<float, 3> p = pos(w, i), nrm{};
      n += projectOut(box, off - slack, p, nrm);  // deeper than the offset, less slack
    }
    return n;
  };
  for (int f = 0; f < 60; ++f) stepWorld(w, s, frame);  // drop and drape, 1 s
  REQUIRE(inside() == 0);
  // Press: down by `depth` in 1/3 s, hold 1/6 s.
  const AnchorId f = createAnchor(w.anchors, AnchorKind::Finger, {0, 0, top + off}, radius);
  const int held = stickParticles(w.model, w.state, w.anchors, f, StickSelect::AllLayers);
  REQUIRE(held > 0);
  for (int k = 1; k <= 30; ++k) {
    moveAnchor(w.anchors, f, {0, 0, top + off - depth * std::min(1.0f, k / 20.0f)});
    stepWorld(w, s, frame);
    REQUIRE(allFinite(w.state));
  }
  CHECK(inside() >= held);  // the held patch is in the box (colliders skip stuck particles)
  releaseAnchor(w.model, w.state, w.anchors, f);
  stepWorld(w, s, frame);
  CHECK(inside() == 0);  // pushed out on the first step after release
  double z_peak = 0, ke_peak = 0, pen_max = 0;
  for (int k = 0; k < 180; ++k) {  // 3 s
    stepWorld(w, s, frame);
    REQUIRE(allFinite(w.state));
    CHECK(inside() == 0);
    for (int i = 0; i < w.model.particles(); ++i) {
      std::array<float, 3> p = pos(w, i), nrm{};
      if (projectOut(box, off, p, nrm)) pen_max = std::max(pen_max, dist(p, pos(w, i)));
    }
    z_peak = std::max(z_peak, bounds(w).hi[2]);
    ke_peak = std::max(ke_peak, kineticEnergy(w.model, w.state));
  }
  // Bounded: pushed out, not launched. A patch freed of its neighbours would leave at
  // depth / h (up to 24 m/s at 4 substeps); held by the draped rest it rises a few cm.
  CHECK(z_peak <= top + 0.25);
  CHECK(pen_max <= kFloatOneOpM);  // not even the slack: nothing past the offset surface
  // At rest (root-mean-square speed under 2 cm/s: what is left is cloth sliding
  // slowly off an edge) on or beside the box: every particle over the box top lies on
  // it (within 2 cm of the top plus offset: a crease can stand up, there is no
  // cloth-cloth collision to flatten it), every other one no higher.
  const double mass = d.mass_kg, v_rest = 0.02;
  CHECK(kineticEnergy(w.model, w.state) <= 0.5 * mass * v_rest * v_rest);
  int on_top = 0;
  for (int i = 0; i < w.model.particles(); ++i) {
    const auto p = pos(w, i);
    const bool over = std::fabs(p[0]) < 0.1f && std::fabs(p[1]) < 0.1f;
    if (over) {
      ++on_top;
      CHECK(p[2] >= top + off - slack);
      CHECK(p[2] <= top + off + 0.02f);
    } else {
      CHECK(p[2] <= top + off + 0.02f);
    }
  }
  CHECK(on_top > 0);
}
