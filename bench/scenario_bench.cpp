// Scenarios suite: every scenario file, headless over seeds 0..19 (--quick: seed 0):
// its real-time factor (simulated seconds per wall second: sim_s / time_us) and
// failure rate; then (not --quick) one run of seed 0 writing a 640x360 video without
// shadows (impl "sticky+video"), for the real-time factor with video.
// time_us is the median wall time of one run; error the fraction of seeds that failed.
// Scenes with a towel add towel_share: the towel's wall time (cloth step, contacts,
// coupling) over the control steps' (IK, physics and towel), summed over the seeds.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "bench/bench.h"
#include "data/data_dir.h"
#include "session/run.h"
#include "scenario/scenario_file.h"


namespace sticky::bench {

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
  return rows;
}

}  // namespace sticky::bench
