// Cloth benchmark: a curtain hanging from its top edge, sticky's Verlet cloth at
// several sizes, iteration counts and substeps, beside MuJoCo 2.2.2's own
// <composite type="grid"> cloth of the same size in the same run.
//
// Unit of work: one 60 Hz frame (sim_s = 1/60). Error: max stretch fraction
// (|d| - r)/r over the stretch constraints (sticky) or grid-neighbour distances
// (MuJoCo) after the curtain has hung for settle_s; mean stretch goes in settings.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "bench/bench.h"
#include "cloth/cloth_world.h"
#include "cloth/constraints.h"
#include "cloth/measures.h"
#include "cloth/step.h"
#include "touch/text.h"

namespace sticky::bench {

namespace {

constexpr double kFrameS = 1.0 / 60.0;
constexpr float kCurtainSideM = 1.0f;  // every curtain is 1 m x 1 m whatever its resolution

struct StickySetting {
  int iterations;
  int substeps;
  float relaxation;
  bool tethers = false;
  int simd_width = 0;  // StepSettings::simd_width: 0 = the default width
  float repulsion_m = 0;  // StepSettings::repulsion_m: 0 = off
};

Row runSticky(int n, const StickySetting& s, double settle_s, int reps) {
  cloth::ClothWorld world;
  cloth::GridDef def;
  def.cols = def.rows = n;
  def.origin = {-0.5f * kCurtainSideM, 0.0f, 1.2f};
  def.edge_u = {kCurtainSideM, 0, 0};
  def.edge_v = {0, 0, -kCurtainSideM};
  def.fix_first_row = true;
  def.mass_kg = 0.2f;
  // The thesis's cloth: every constraint a rigid stick (the app's default bends softer).
  def.material.stiffness = {1.0f, 1.0f, 1.0f};
  cloth::addGridCloth(world, def);
  cloth::StepSettings st;
  st.iterations = s.iterations;
  st.substeps = s.substeps;
  st.relaxation = s.relaxation;
  st.tethers = s.tethers;
  st.simd_width = s.simd_width;
  st.repulsion_m = s.repulsion_m;
  st.max_substep_dt_s = kFrameS;  // no spike splitting: substeps as set
  st.floor = false;
  st.tearing = false;
  const int settle_frames = static_cast<int>(std::lround(settle_s / kFrameS));
  for (int f = 0; f < settle_frames; ++f) cloth::stepWorld(world, st, kFrameS);
  const cloth::StretchStats err = cloth::stretchStats(world.model, world.state);
  const double us = medianTimeUs([&] { cloth::stepWorld(world, st, kFrameS); }, reps, 5);
  const double projections =
      static_cast<double>(world.model.constraints()) * s.iterations * s.substeps;
  Row r;
  r.suite = "cloth";
  r.case_name = "curtain";
  r.impl = "sticky";
  r.size = n;
  r.iterations = s.iterations;
  r.time_us = us;
  r.sim_s = kFrameS;
  r.error = err.max;
  r.error_unit = "fraction";
  r.settings = "substeps=" + std::to_string(s.substeps) + " relax=" + text::number("%.2f", s.relaxation) +
               " stiffness=1/1/1" + (s.tethers ? " tethers=on" : "") +
               (s.repulsion_m > 0 ? " repulsion=" + text::number("%.1f", s.repulsion_m * 1000) + "mm" : std::string()) +
               " constraints=" + std::to_string(world.model.constraints()) +
               " mean_stretch=" + text::number("%.5f", err.mean) +
               " Mproj_per_s=" + text::number("%.1f", us > 0 ? projections / us : 0.0) +
               " simd=" + std::to_string(cloth::solveConstraints(world.model, world.state, 0, 1.0f, s.simd_width,
                                                                 &world.projection));
  return r;
}

// MuJoCo's grid composite, pinned along its top row, hung in the x-z plane.
std::string mujocoCurtainXml(int n, double timestep_s) {
  const double sp = kCurtainSideM / (n - 1);
  std::ostringstream x;
  x << "<mujoco model='curtain'>\n"
    << "  <option timestep='" << timestep_s << "'/>\n"
    // Room for the equality row of every grid tendon, 2n(n-1) (2.2's default 500 is
    // too small from 16x16 on: the cloth then falls apart).
    << "  <size njmax='" << 2 * n * (n - 1) + 200 << "' nconmax='" << n * n + 100 << "'/>\n"
    << "  <worldbody>\n"
    << "    <body name='rod' pos='0 0 1.2' euler='90 0 0'>\n"
    << "      <composite type='grid' count='" << n << " " << n << " 1' spacing='" << sp << "'>\n"
    << "        <geom size='" << sp / 4 << "'/>\n";
  for (int i = 0; i < n; ++i) x << "        <pin coord='" << i << " " << n - 1 << "'/>\n";
  x << "      </composite>\n    </body>\n  </worldbody>\n</mujoco>\n";
  return x.str();
}

// Max and mean neighbour-distance stretch of the grid bodies "B<i>_<j>".
void mujocoStretch(const mjModel* m, const mjData* d, int n, double& max_e, double& mean_e) {
  std::vector<int> id(static_cast<size_t>(n * n), -1);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      id[i * n + j] = mj_name2id(m, mjOBJ_BODY, ("B" + std::to_string(i) + "_" + std::to_string(j)).c_str());
  const double rest = kCurtainSideM / (n - 1);
  max_e = -1e300;
  double sum = 0;
  int count = 0;
  auto edge = [&](int a, int b) {
    if (a < 0 || b < 0) return;
    const double* p = d->xpos + 3 * a;
    const double* q = d->xpos + 3 * b;
    const double e = (std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                (p[2] - q[2]) * (p[2] - q[2])) - rest) / rest;
    max_e = std::max(max_e, e);
    sum += std::fabs(e);
    ++count;
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i + 1 < n) edge(id[i * n + j], id[(i + 1) * n + j]);
      if (j + 1 < n) edge(id[i * n + j], id[i * n + j + 1]);
    }
  mean_e = count ? sum / count : 0;
  if (!count) max_e = 0;
}

bool runMujoco(int n, double settle_s, int reps, Row& row) {
  const double timestep = 0.002;  // MuJoCo's default
  char path[] = "/tmp/sticky_cloth_bench_XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return false;
  close(fd);
  {
    std::ofstream out(path);
    out << mujocoCurtainXml(n, timestep);
  }
  char err[1024] = "";
  mjModel* m = mj_loadXML(path, nullptr, err, sizeof err);
  std::remove(path);
  if (!m) {
    std::fprintf(stderr, "cloth bench: MuJoCo composite %d: %s\n", n, err);
    return false;
  }
  mjData* d = mj_makeData(m);
  const int steps_per_frame = static_cast<int>(std::lround(kFrameS / timestep));  // 8
  const int settle_steps = static_cast<int>(std::lround(settle_s / timestep));
  for (int k = 0; k < settle_steps; ++k) mj_step(m, d);
  double max_e = 0, mean_e = 0;
  mujocoStretch(m, d, n, max_e, mean_e);
  const double step_us = medianTimeUs([&] { mj_step(m, d); }, reps, 2);
  row.suite = "cloth";
  row.case_name = "curtain";
  row.impl = "mujoco-composite";
  row.size = n;
  row.iterations = m->opt.iterations;
  row.time_us = step_us * steps_per_frame;
  row.sim_s = steps_per_frame * timestep;
  row.error = max_e;
  row.error_unit = "fraction";
  row.settings = "timestep=" + text::number("%.4f", timestep) + " steps_per_frame=" +
                 std::to_string(steps_per_frame) + " settle_s=" + text::number("%.2f", settle_s) +
                 " nv=" + std::to_string(m->nv) + " mean_stretch=" + text::number("%.5f", mean_e) +
                 " step_us=" + text::number("%.1f", step_us);
  mj_deleteData(d);
  mj_deleteModel(m);
  return true;
}

}  // namespace

std::vector<Row> runClothBench(const SuiteOptions& opt) {
  std::vector<int> sizes = opt.quick ? std::vector<int>{32} : std::vector<int>{16, 32, 64, 128};
  const std::vector<StickySetting> settings = {
      {1, 1, 1.0f},  {2, 1, 1.0f},  {5, 1, 1.0f},  {10, 1, 1.0f}, {20, 1, 1.0f},
      {5, 2, 1.0f},  {2, 4, 1.0f},  {1, 8, 1.0f},  {1, 12, 1.0f}, {1, 16, 1.0f},
      {5, 1, 1.5f},  {2, 1, 1.0f, true}, {5, 1, 1.0f, true}, {1, 4, 1.0f, true},
      // Particle-particle repulsion at the scenarios' 8 mm (drape_rope, fold_layers):
      // its cost over the same solver is the hash grid's, once a substep, plus a pass
      // after each constraint pass.
      {5, 1, 1.0f, false, 0, 0.008f}, {1, 8, 1.0f, false, 0, 0.008f},
  };
  // The projection kernel at every width this CPU runs (same results, bit for bit):
  // 1 = one at a time, 4 = SSE2 (the kernel before), 8 = AVX2, 16 = AVX-512F.
  std::vector<StickySetting> widths;
  for (int w : {1, 4, 8, 16})
    if (w <= cloth::widestSupportedWidth())
      for (const StickySetting& base : {StickySetting{20, 1, 1.0f}, StickySetting{1, 16, 1.0f}}) {
        StickySetting s = base;
        s.simd_width = w;
        widths.push_back(s);
      }
  std::vector<Row> rows;
  for (int n : sizes) {
    const int reps = opt.quick ? 15 : (n >= 128 ? 40 : 120);
    const double settle_s = opt.quick ? 2.0 : 4.0;
    for (const StickySetting& s : settings) rows.push_back(runSticky(n, s, settle_s, reps));
    for (const StickySetting& s : widths) rows.push_back(runSticky(n, s, settle_s, reps));
    // MuJoCo's composite is a rigid body per particle with 3 slide joints and an
    // equality-constrained tendon per edge: 32x32 costs ~30 ms per 2 ms step here, and
    // from 64x64 on MuJoCo 2.2.2 cannot even allocate its mjData (njmax x nv arrays),
    // so the peer is measured at 16 and 32 only.
    if (n > 32) {
      std::fprintf(stderr, "cloth bench: mujoco-composite %dx%d skipped (2.2.2 cannot allocate mjData)\n", n, n);
      continue;
    }
    // Quick (CI): a short settle, so the MuJoCo row's error is not of a settled curtain.
    const double mj_settle = opt.quick ? 0.25 : (n >= 32 ? 1.0 : 2.0);
    const int mj_reps = opt.quick ? 5 : 20;
    Row r;
    if (runMujoco(n, mj_settle, mj_reps, r)) rows.push_back(r);
  }
  return rows;
}

}  // namespace sticky::bench
