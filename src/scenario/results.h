// A scenario's outcome: the DESIGN.md results object and the one-line verdict.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "scenario/scenario_def.h"

namespace sticky::scenario {

struct CriterionResult {
  std::string name;
  double value = 0;
  double limit = 0;       // the bound checked (the violated one when failing)
  std::optional<double> min, max;
  bool pass = false;
};

struct RunResult {
  std::string scenario;   // the scenario's name
  std::string file;
  long seed = 0;
  bool success = false;
  std::vector<CriterionResult> criteria;
  double sim_time_s = 0;
  double wall_time_s = 0;
  std::map<std::string, double> values;  // the random values drawn from the seed
  int video_frames = 0;
  long mujoco_warnings = 0;  // teleop: warnings MuJoCo raised in the physics (d->warning)
  std::optional<double> stall_fraction;  // teleop: stalled control steps / all (ik.h: a
                                         // step refused by the §3.4 rule)
  std::optional<double> refused_fraction;  // teleop: control steps whose solve ended on a
                                           // refused iteration (ik.h IkData::refused) / all
  std::string sweep_id;      // the sweep that ran it ("" for `sticky run`)
  // teleop tasks with hidden conditions: what the seed drew (mass_scale, friction_scale,
  // tip_friction, errant_touch 0/1 and its errant_t_s, ...); the start and goal are in values.
  std::map<std::string, double> hidden;
  // the watching operator: corrections, reregistrations, gave_up (0/1), done_s (when it
  // finished, -1 if it did not)
  std::map<std::string, double> operator_stats;
  // Teleop, not in the JSON: wall time of the control steps, and of the towel's part
  // of them (its cloth step, contacts and coupling), s.
  double step_wall_s = 0;
  double towel_wall_s = 0;
};

// The result of a finished run: the scenario's identity, the judged criteria
// (success = all pass), the simulated time, the video frame count and the wall time
// since wall_start.
RunResult finishRun(const ScenarioDef& def, std::vector<CriterionResult> criteria, double sim_time_s,
                    int video_frames, std::chrono::steady_clock::time_point wall_start);
// Checks value against the criterion's bounds.
CriterionResult judge(const Criterion& c, double value);
// The DESIGN.md results object (plus "file", "values" and per-criterion min/max).
// `with_wall_time` false leaves wall_time_s at 0 so two runs give identical bytes.
std::string resultsToJson(const RunResult& r, bool with_wall_time = true);
RunResult resultsFromJson(const std::string& text, const std::string& file = "");
// "PASS cloth_translate seed 0: centroid_error 0.031 <= 0.1, ..."
std::string verdictLine(const RunResult& r);

}  // namespace sticky::scenario
