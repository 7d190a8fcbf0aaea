// Scenarios suite: every scenario file, headless over seeds 0..19 (--quick: seed 0):
// its real-time factor (simulated seconds per wall second: sim_s / time_us) and
// failure rate; then (not --quick) one run of seed 0 writing a 640x360 video without
// shadows (impl "sticky+video"), for the real-time factor with video.
// time_us is the median wall time of one run; error the fraction of seeds that failed.
// Scenes with a towel add towel_share: the towel's wall time (cloth step, contacts,
// coupling) over the control steps' (IK, physics and towel), summed over the seeds.
// Then case towel_step: one towel physics step alone (the scenarios' 24 x 24, 0.1 kg
// towel lying on the table, a fingertip pressing it and one hovering), its cloth
// integration, constraint passes on the grid and contacts (impl "sticky"), beside the
// same step with the cloth's own solver and every contact by the general path
// ("sticky+cloth_solver", how it was computed before); error: the largest difference
// of a particle coordinate between the two after the run, m (0: the same bits).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <mujoco/mujoco.h>

#include "bench/bench.h"
#include "cloth/cloth_world.h"
#include "cloth/constraints.h"
#include "cloth/step.h"
#include "data/data_dir.h"
#include "mj/mj.h"
#include "scenario/scenario_file.h"
#include "scenario/towel_contact.h"
#include "scenario/towel_grid.h"
#include "session/run.h"


namespace sticky::bench {

namespace {

// The towel of the scenarios on the teleop table (top at z = 0.66 m), a fingertip
// capsule (mocap) pressing 1 mm into it near its edge and one hovering over it, as in
// a drag; the towel step as Towel::physicsStep runs it, without MuJoCo's step (the
// fingertips are posed, not simulated), timed per step.
struct TowelStep {
  mj::ModelPtr m;
  mj::DataPtr d;
  cloth::ClothWorld w;
  cloth::StepSettings rest_of_step, full_step;
  scenario::TowelGrid grid;
  scenario::TowelContactModel tm;
  scenario::TowelContactState ts;
  double h = 0.002;
  bool grid_solver = true;

  explicit TowelStep(bool new_way) : grid_solver(new_way) {
    m = mj::loadModelFromString(R"(<mujoco><option timestep="0.002"/><worldbody>
      <geom name="table_top" type="box" pos="0.9 -0.33 0.64" size="0.4 0.5 0.02" friction="0.5 0.005 0.0001"/>
      <body name="press" mocap="true" pos="0.79 -0.30 0.671"><geom name="tip_a" type="capsule"
        fromto="0 -0.01 0 0 0.01 0" size="0.008" friction="1.2 0.02 0.0001"/></body>
      <body name="hover" mocap="true" pos="0.79 -0.36 0.69"><geom name="tip_b" type="capsule"
        fromto="0 -0.01 0 0 0.01 0" size="0.008" friction="1.2 0.02 0.0001"/></body>
      </worldbody></mujoco>)");
    d.reset(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    cloth::GridDef g;
    g.cols = g.rows = 24;
    g.origin = {0.75f, -0.48f, 0.662f};
    g.edge_u = {0.3f, 0, 0};
    g.edge_v = {0, 0.3f, 0};
    g.mass_kg = 0.1f;
    g.material.tear_ratio = {0, 0, 0};
    cloth::addGridCloth(w, g, h);
    full_step.frame_dt_s = full_step.max_substep_dt_s = h;
    full_step.substeps = 1;
    full_step.floor = false;
    rest_of_step = full_step;
    rest_of_step.iterations = 0;
    scenario::buildTowelGrid(w.model, w.state, g.cols, g.rows, grid);
    scenario::TowelContactSettings cs;
    cs.vector_path = new_way;
    tm = scenario::makeTowelContactModel(m.get(), {0, 1, 2}, {1, 2}, 0.09 / 576, cs);
    ts = scenario::makeTowelContactState(tm, w.model.particles());
  }
  void step() {
    if (grid_solver) {
      cloth::stepWorld(w, rest_of_step, h);
      scenario::solveTowelGrid(grid, w.state, full_step.iterations, full_step.relaxation);
    } else {
      cloth::stepWorld(w, full_step, h);
    }
    scenario::collideTowel(tm, ts, m.get(), d.get(), w.model, w.state, h);
  }
};

std::vector<Row> towelStepRows(const SuiteOptions& opt) {
  const int reps = opt.quick ? 200 : 2000;
  TowelStep now(true), before(false);
  for (int k = 0; k < 250; ++k) now.step(), before.step();  // settle under the pressing tip
  Row r;
  r.suite = "scenarios";
  r.case_name = "towel_step";
  r.size = now.w.model.particles();
  r.iterations = now.full_step.iterations;
  r.sim_s = now.h;
  r.error_unit = "m";
  std::vector<Row> rows;
  for (TowelStep* t : {&now, &before}) {
    Row row = r;
    row.impl = t == &now ? "sticky" : "sticky+cloth_solver";
    row.time_us = medianTimeUs([&] { t->step(); }, reps, 50);
    rows.push_back(row);
  }
  double diff = 0;
  for (size_t i = 0; i < now.w.state.x.size(); ++i)
    diff = std::max(diff, static_cast<double>(std::fabs(now.w.state.x[i] - before.w.state.x[i])));
  char buf[160];
  std::snprintf(buf, sizeof buf, "towel=24x24 0.1kg h=2ms passes=5 lanes=%d grid_ops=%zu contacts=%d",
                now.grid.width, now.grid.op_i0.size(), now.ts.contacts);
  for (Row& row : rows) row.error = diff, row.settings = buf;
  return rows;
}

}  // namespace

std::vector<Row> runScenarioBench(const SuiteOptions& opt) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dataPath("scenarios")))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  const int seeds = opt.quick ? 1 : 20;
  const std::string video = (fs::temp_directory_path() / "sticky_bench_scenario.mp4").string();
  std::vector<Row> rows;
  for (const std::string& f : files) {
    std::vector<double> wall;
    int failed = 0;
    double sim = 0;
    std::string name;
    size_t drawn = 0;  // values drawn from the seed: 0 means every seed gives the same run
    double towel_s = 0, steps_s = 0;  // teleop towel scenes: towel time, control-step time
    for (int seed = 0; seed < seeds; ++seed) {
      const auto def = scenario::loadScenario(f, seed);
      drawn = def.values.size();
      const auto r = session::runScenario(def, {});
      wall.push_back(r.wall_time_s * 1e6);
      failed += r.success ? 0 : 1;
      sim = r.sim_time_s;
      towel_s += r.towel_wall_s;
      steps_s += r.step_wall_s;
      name = r.scenario;
    }
    std::nth_element(wall.begin(), wall.begin() + static_cast<long>(wall.size() / 2), wall.end());
    Row row;
    row.suite = "scenarios";
    row.case_name = name;
    row.impl = "sticky";
    row.size = 0;
    row.iterations = seeds;
    row.time_us = wall[wall.size() / 2];
    row.sim_s = sim;
    row.error = static_cast<double>(failed) / seeds;
    row.error_unit = "failure rate";
    char buf[128];
    std::snprintf(buf, sizeof buf, "rtf=%.1f seeds=0..%d random=%zu", sim / (row.time_us * 1e-6), seeds - 1, drawn);
    row.settings = buf;
    if (towel_s > 0 && steps_s > 0) {  // the towel's share of a control step, all seeds
      std::snprintf(buf, sizeof buf, " towel_share=%.1f%%", 100 * towel_s / steps_s);
      row.settings += buf;
    }
    rows.push_back(row);
    if (opt.quick) continue;
    scenario::RunOptions with_video;
    with_video.video_path = video;
    with_video.width = 640;
    with_video.height = 360;
    with_video.shadows = false;
    const auto r = session::runScenario(scenario::loadScenario(f, 0), with_video);
    Row v = row;
    v.impl = "sticky+video";
    v.iterations = 1;
    v.time_us = r.wall_time_s * 1e6;
    v.error = r.success ? 0 : 1;
    std::snprintf(buf, sizeof buf, "rtf=%.1f seed=0 video=640x360@30 shadows=off frames=%d",
                  sim / r.wall_time_s, r.video_frames);
    v.settings = buf;
    rows.push_back(v);
  }
  std::remove(video.c_str());
  for (Row& row : towelStepRows(opt)) rows.push_back(row);
  return rows;
}

}  // namespace sticky::bench
