// Cloth stability sweep: where does each solver setting stop being stable?
//
// Case "two-corner-jerk": a 1 m x 1 m cloth lies flat 1.5 m up and is held by two
// fingers at the corners of one edge (each holds one particle). It drops and hangs
// from them (1 s), one finger jerks 0.3 m along the edge and back at 3 m/s, twice
// (0.4 s), both hold still (0.6 s): 120 frames of 1/60 s, no floor contact, no
// tearing. Swept: iterations x substeps x resolution x constraint types (stretch
// only, + shear, + shear + bend, all rigid; and the app's default material with a
// soft bend).
//
// A setting is stable if, at the end of every frame, every position is finite, no
// stretch constraint is longer than twice its rest length (stretch < 1; the app's
// default tear ratio is 3), the kinetic energy stays under the energy of a fall of
// the cloth's diagonal plus every particle moving at three times the finger's speed
// (M g sqrt(2) + M (9 m/s)^2 / 2 = 10.9 J for 0.2 kg), and no particle is farther
// than twice the diagonal from the nearer finger.
//
// Methods: "gs" is the thesis's solver (Gauss-Seidel passes only); "tethers" adds
// long-range attachments to the held particles (StepSettings::anchor_tethers);
// "tethers+limit" also limits stretch to 4% (StepSettings::stretch_limit, 4 passes);
// "tethers+hlimit" limits it hierarchically (StepSettings::stretch_limit_levels: every
// coarse level of each column and row, 2 passes each, then 4 passes; 2 such sweeps a
// substep); "tethers+hlimit+holds" is that with the coarse levels at a quarter of the
// limit (StepSettings::stretch_limit_coarse_scale: a grid-scale zigzag hides link
// stretch from their chords) and 16 passes more a substep over the stretch constraints
// within 0.09 m (11 links at 128 x 128) of a held particle (stretch_limit_hold_radius_m);
// "+smooth" also straightens every line over 4 links in each sweep's coarse part
// (stretch_limit_smooth_levels 2: a bending filter, the cloth stiff below 4 spacings).
// The full sweep runs "gs" over the whole grid and the new methods over the settings
// a frame budget allows, at 16 to 128 per side; "gs" at 128 only where it can hold.
//
// Row: time_us is the median wall time of one frame of the run; error is the max
// stretch fraction (|d| - r)/r over the stretch constraints at the end of the hold;
// settings carries substeps, the method, the type set, stability (stable=yes/no and
// the first failed criterion), the peak stretch, the peak stretch over the last 0.5 s
// of the hold (after the jerk's waves), where the peak sat (peak_at=fF:(r,c)-(r,c): the
// frame and the grid cells of the most stretched constraint then), and the peak
// kinetic energy.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench.h"
#include "cloth/cloth_world.h"
#include "cloth/measures.h"
#include "cloth/step.h"
#include "touch/text.h"

namespace sticky::bench {

namespace {

constexpr double kFrameS = 1.0 / 60.0;
constexpr int kFrames = 120;
constexpr float kSideM = 1.0f, kMassKg = 0.2f, kHeightM = 1.5f;
constexpr double kJerkSpeed = 3.0;  // m/s, triangle wave amplitude 0.3 m, period 0.2 s

// The constraint types a setting uses, with their stiffness.
struct TypeSet {
  const char* name;
  bool shear, bend;
  std::array<float, 3> stiffness;
};

const std::vector<TypeSet>& typeSets() {
  static const std::vector<TypeSet> sets = {
      {"stretch", false, false, {1.0f, 1.0f, 1.0f}},
      {"stretch+shear", true, false, {1.0f, 1.0f, 1.0f}},
      {"stretch+shear+bend", true, true, {1.0f, 1.0f, 1.0f}},
      {"default(bend=0.1)", true, true, {1.0f, 1.0f, 0.1f}},
  };
  return sets;
}

// How the constraints are satisfied (see the header).
enum class Method { Gs, Tethers, TethersLimit, TethersHLimit, TethersHLimitHolds, TethersHLimitHoldsSmooth };
const char* methodName(Method m) {
  switch (m) {
    case Method::Gs: return "gs";
    case Method::Tethers: return "tethers";
    case Method::TethersLimit: return "tethers+limit";
    case Method::TethersHLimit: return "tethers+hlimit";
    case Method::TethersHLimitHolds: return "tethers+hlimit+holds";
    case Method::TethersHLimitHoldsSmooth: return "tethers+hlimit+holds+smooth";
  }
  return "?";
}

struct Setting {
  int n;           // particles per side
  int iterations;
  int substeps;
  const TypeSet* types;
  Method method = Method::Gs;
};

// Thread CPU time, microseconds: beside the wall time, as it is less sensitive to a
// shared machine's load (time_us stays the wall-time median of the row format).
double threadCpuUs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}

// Largest distance of any particle from the nearer of two points, m (inf if not finite).
double farthest(const cloth::ClothWorld& w, const std::array<float, 3>& a, const std::array<float, 3>& b) {
  double worst = 0;
  for (int i = 0; i < w.model.particles(); ++i) {
    double da = 0, db = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = w.state.x[3 * i + k];
      da += (x - a[k]) * (x - a[k]);
      db += (x - b[k]) * (x - b[k]);
    }
    const double d = std::sqrt(std::min(da, db));
    worst = std::max(worst, std::isfinite(d) ? d : INFINITY);
  }
  return worst;
}

// The grid cells "(r,c)-(r,c)" of the most stretched stretch constraint of a world
// holding one n x n grid cloth.
std::string worstStretchCells(const cloth::ClothWorld& w, int n) {
  int worst = -1;
  double worst_e = -INFINITY;
  for (int c = 0; c < w.model.constraints(); ++c) {
    if (w.model.type[c] != static_cast<std::uint8_t>(cloth::ConstraintType::Stretch) || !(w.model.rest[c] > 0)) continue;
    const float* a = &w.state.x[3 * static_cast<size_t>(w.model.ci[c])];
    const float* b = &w.state.x[3 * static_cast<size_t>(w.model.cj[c])];
    const double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
    const double e = std::sqrt(dx * dx + dy * dy + dz * dz) / w.model.rest[c];
    if (e > worst_e) {
      worst_e = e;
      worst = c;
    }
  }
  if (worst < 0) return "-";
  const int i = w.model.ci[worst], j = w.model.cj[worst];
  return "(" + std::to_string(i / n) + "," + std::to_string(i % n) + ")-(" + std::to_string(j / n) + "," +
         std::to_string(j % n) + ")";
}

Row runSetting(const Setting& st) {
  cloth::ClothWorld world;
  cloth::GridDef def;
  def.cols = def.rows = st.n;
  def.origin = {-0.5f * kSideM, -0.5f * kSideM, kHeightM};
  def.edge_u = {kSideM, 0, 0};
  def.edge_v = {0, kSideM, 0};
  def.mass_kg = kMassKg;
  def.shear = st.types->shear;
  def.bend = st.types->bend;
  def.material.stiffness = st.types->stiffness;
  def.material.tear_ratio = {0.0f, 0.0f, 0.0f};
  const cloth::ClothId id = cloth::addGridCloth(world, def);
  cloth::StepSettings s;
  s.iterations = st.iterations;
  s.substeps = st.substeps;
  s.max_substeps = std::max(s.max_substeps, st.substeps);
  s.max_substep_dt_s = kFrameS;
  s.tearing = false;
  s.anchor_tethers = st.method != Method::Gs;
  const bool holds = st.method == Method::TethersHLimitHolds || st.method == Method::TethersHLimitHoldsSmooth;
  if (st.method == Method::TethersLimit || st.method == Method::TethersHLimit || holds) {
    s.stretch_limit = 0.04f;
    s.stretch_limit_passes = 4;
  }
  if (st.method == Method::TethersHLimit || holds) {
    s.stretch_limit_levels = 16;  // all of them
    s.stretch_limit_coarse_passes = 2;
    s.stretch_limit_sweeps = 2;
  }
  if (holds) {
    s.stretch_limit_coarse_scale = 0.25f;
    s.stretch_limit_hold_radius_m = 0.09f * kSideM;
    s.stretch_limit_hold_passes = 16;
  }
  if (st.method == Method::TethersHLimitHoldsSmooth) s.stretch_limit_smooth_levels = 2;
  // Fingers on the corners (0, 0) and (0, n-1): tiny radius, one particle each.
  auto corner = [&](int c) {
    const int i = cloth::gridParticle(world, id, 0, c);
    return std::array<float, 3>{world.state.x[3 * i], world.state.x[3 * i + 1], world.state.x[3 * i + 2]};
  };
  const std::array<float, 3> a0 = corner(0), b0 = corner(st.n - 1);
  const cloth::AnchorId fa = cloth::createAnchor(world.anchors, cloth::AnchorKind::Finger, a0, 1e-4f);
  const cloth::AnchorId fb = cloth::createAnchor(world.anchors, cloth::AnchorKind::Finger, b0, 1e-4f);
  cloth::stickParticles(world.model, world.state, world.anchors, fa, cloth::StickSelect::AllLayers);
  cloth::stickParticles(world.model, world.state, world.anchors, fb, cloth::StickSelect::AllLayers);
  const double diag = std::sqrt(2.0) * kSideM;
  const double ke_bound = kMassKg * 9.81 * diag + 0.5 * kMassKg * (3 * kJerkSpeed) * (3 * kJerkSpeed);
  double peak_stretch = 0, peak_ke = 0, late_stretch = 0;
  std::string peak_at = "-";
  std::string why;
  std::vector<double> frame_us, frame_cpu_us;
  frame_us.reserve(kFrames);
  frame_cpu_us.reserve(kFrames);
  for (int f = 0; f < kFrames; ++f) {
    const double t = (f + 1) * kFrameS, tj = t - 1.0;
    std::array<float, 3> a = a0;
    if (tj > 0 && tj < 0.4) a[0] += static_cast<float>(0.3 * (1 - std::fabs(std::fmod(tj, 0.2) - 0.1) / 0.1));
    cloth::moveAnchor(world.anchors, fa, a);
    const double c0 = threadCpuUs();
    const auto t0 = std::chrono::steady_clock::now();
    cloth::stepWorld(world, s, kFrameS);
    const auto t1 = std::chrono::steady_clock::now();
    frame_cpu_us.push_back(threadCpuUs() - c0);
    frame_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    const double stretch = cloth::stretchStats(world.model, world.state).max;
    const double ke = cloth::kineticEnergy(world.model, world.state);
    if (std::isfinite(stretch) && stretch > peak_stretch) {
      peak_stretch = stretch;
      peak_at = "f" + std::to_string(f) + ":" + worstStretchCells(world, st.n);
    }
    if (std::isfinite(stretch) && f >= kFrames - 30) late_stretch = std::max(late_stretch, stretch);
    if (std::isfinite(ke)) peak_ke = std::max(peak_ke, ke);
    if (!why.empty()) continue;  // the first failed criterion is the verdict
    if (!cloth::allFinite(world.state) || !std::isfinite(stretch) || !std::isfinite(ke)) why = "nonfinite";
    else if (!(stretch < 1.0)) why = "stretch";
    else if (!(ke <= ke_bound)) why = "energy";
    else if (!(farthest(world, a, b0) <= 2 * diag)) why = "spread";
  }
  std::nth_element(frame_us.begin(), frame_us.begin() + frame_us.size() / 2, frame_us.end());
  std::nth_element(frame_cpu_us.begin(), frame_cpu_us.begin() + frame_cpu_us.size() / 2, frame_cpu_us.end());
  const double end_stretch = cloth::stretchStats(world.model, world.state).max;
  const double projections = static_cast<double>(world.model.constraints()) * st.iterations * st.substeps;
  Row r;
  r.suite = "cloth-stability";
  r.case_name = "two-corner-jerk";
  r.impl = "sticky";
  r.size = st.n;
  r.iterations = st.iterations;
  r.time_us = frame_us[frame_us.size() / 2];
  r.sim_s = kFrameS;
  r.error = std::isfinite(end_stretch) ? end_stretch : 1e30;
  r.error_unit = "fraction";
  const auto& k = st.types->stiffness;
  r.settings = "substeps=" + std::to_string(st.substeps) + " method=" + methodName(st.method) +
               " types=" + st.types->name + " stiffness=" +
               text::number("%g", k[0]) + "/" + (st.types->shear ? text::number("%g", k[1]) : "-") + "/" +
               (st.types->bend ? text::number("%g", k[2]) : "-") + " stable=" + (why.empty() ? "yes" : "no") +
               (why.empty() ? "" : " unstable_by=" + why) + " peak_stretch=" + text::number("%.4f", peak_stretch) +
               " late_peak_stretch=" + text::number("%.4f", late_stretch) + " peak_at=" + peak_at +
               " peak_ke_J=" + text::number("%.4f", peak_ke) +
               " cpu_us=" + text::number("%.1f", frame_cpu_us[frame_cpu_us.size() / 2]) +
               " constraints=" + std::to_string(world.model.constraints()) +
               " Mproj_per_frame=" + text::number("%.3f", projections * 1e-6);
  return r;
}

}  // namespace

std::vector<Row> runClothStabilityBench(const SuiteOptions& opt) {
  // Quick (CI): two resolutions, three iteration counts, three substep counts, every
  // type set, plus the 64x64 one-iteration many-substep corner of the rigid set.
  std::vector<Setting> grid;
  const std::vector<int> sizes = opt.quick ? std::vector<int>{16, 32} : std::vector<int>{16, 32, 64};
  const std::vector<int> iters = opt.quick ? std::vector<int>{1, 2, 5} : std::vector<int>{1, 2, 5, 10};
  const std::vector<int> subs = opt.quick ? std::vector<int>{1, 4, 16} : std::vector<int>{1, 2, 4, 8, 16, 32};
  for (int n : sizes)
    for (const TypeSet& ts : typeSets())
      for (int it : iters)
        for (int sub : subs) {
          // Full sweep: past 80 projection passes a frame the 64x64 runs take seconds
          // each and tell nothing new (every such setting is stable).
          if (!opt.quick && it * sub > 80) continue;
          grid.push_back({n, it, sub, &ts});
        }
  if (opt.quick)
    for (int sub : {16, 32}) grid.push_back({64, 1, sub, &typeSets()[2]});
  // The new methods where a frame budget allows (4 ms at 128x128, 1 ms at 64x64 is
  // about 16 passes of 1 iteration), every type set, 16 to 128 per side; and the
  // thesis's solver at 128x128 at its cheapest settings that can hold there.
  const std::vector<int> new_sizes = opt.quick ? std::vector<int>{64, 128} : std::vector<int>{16, 32, 64, 128};
  const std::vector<std::pair<int, int>> new_settings =
      opt.quick ? std::vector<std::pair<int, int>>{{1, 8}}
                : std::vector<std::pair<int, int>>{{5, 1}, {1, 4}, {2, 4}, {1, 8}, {2, 8}, {1, 12}, {1, 16}};
  for (Method m : {Method::Tethers, Method::TethersLimit})
    for (int n : new_sizes)
      for (const TypeSet& ts : typeSets()) {
        if (opt.quick && &ts != &typeSets()[3]) continue;
        for (const auto& [it, sub] : new_settings) grid.push_back({n, it, sub, &ts, m});
      }
  // The hierarchical limit costs about two plain substeps a substep: fewer substeps.
  const std::vector<int> h_subs = opt.quick ? std::vector<int>{2} : std::vector<int>{1, 2, 3, 4};
  for (int n : new_sizes)
    for (const TypeSet& ts : typeSets()) {
      if (opt.quick && &ts != &typeSets()[3]) continue;
      for (int sub : h_subs) grid.push_back({n, 1, sub, &ts, Method::TethersHLimit});
      for (int sub : h_subs) grid.push_back({n, 1, sub, &ts, Method::TethersHLimitHolds});
      for (int sub : h_subs) grid.push_back({n, 1, sub, &ts, Method::TethersHLimitHoldsSmooth});
    }
  if (!opt.quick)
    for (const TypeSet& ts : typeSets())
      for (int sub : {8, 16, 32, 64}) grid.push_back({128, 1, sub, &ts, Method::Gs});
  std::vector<Row> rows;
  rows.reserve(grid.size());
  for (const Setting& st : grid) {
    const std::string words = "size=" + std::to_string(st.n) + " iterations=" + std::to_string(st.iterations) +
                              " substeps=" + std::to_string(st.substeps) + " method=" + methodName(st.method) +
                              " types=" + st.types->name;
    if (mayMatchOnly(opt.only, words)) rows.push_back(runSetting(st));  // the rest after the run
  }
  return rows;
}

}  // namespace sticky::bench
