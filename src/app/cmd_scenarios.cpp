// `sticky run`: one scenario headless (video, results, trace on request). `sweep`
// and `merge` are in cmd_sweep.cpp and cmd_merge.cpp.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "scenario/run.h"
#include "scenario/scenario_file.h"
#include "touch/input_error.h"
#include "touch/io/output_file.h"
#include "render/video_writer.h"

namespace sticky::app {

namespace {

struct RunCmd {
  std::string scenario, size = "1280x720", results;
  long seed = -1;
  scenario::RunOptions opt;
  scenario::Budgets budgets;
};

// The --max-... overrides of the resource budgets (docs/budgets.md).
void addBudgetOptions(CLI::App& app, scenario::Budgets& b) {
  app.add_option("--max-particles", b.max_particles, "budget: particles of all cloths and the towel")
      ->check(CLI::Range(4L, 1L << 40))->capture_default_str();
  app.add_option("--max-cloths", b.max_cloths, "budget: cloths in a scene")->check(CLI::Range(1L, 1L << 20))->capture_default_str();
  app.add_option("--max-time-limit", b.max_time_limit_s, "budget: a scenario's time_limit, s")
      ->check(CLI::Range(0.01, 1e7))->capture_default_str();
  app.add_option("--max-steps", b.max_steps, "budget: operator steps")->check(CLI::Range(1L, 1L << 40))->capture_default_str();
  app.add_option("--max-samples", b.max_track_samples, "budget: samples of a raw track")
      ->check(CLI::Range(1L, 1L << 40))->capture_default_str();
  app.add_option_function<double>(
         "--max-file-kb", [&b](double kb) { b.yaml.max_bytes = static_cast<std::size_t>(kb * 1024); },
         "budget: scenario file size, KB (default 1024)")
      ->check(CLI::Range(1.0, 1e9));
}

// Writes text to path, or to standard output for "-".
void writeOutput(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << '\n' << std::flush;
    return;
  }
  std::ofstream out(path);
  out << text << '\n';
  io::closeOutput(out, path);
}

int runOne(RunCmd& c) {
  const FrameSize size = *parseFrameSize(c.size);
  c.opt.width = size.width;
  c.opt.height = size.height;
  if (!c.opt.video_path.empty()) render::checkVideoPath(c.opt.video_path);
  c.opt.progress = isatty(STDERR_FILENO) ? scenario::ProgressMode::bar : scenario::ProgressMode::lines;
  const scenario::ScenarioDef def =
      scenario::loadScenario(c.scenario, c.seed >= 0 ? std::optional<long>(c.seed) : std::nullopt, c.budgets);
  const scenario::RunResult r = scenario::runScenario(def, c.opt);
  // The verdict goes to stdout unless stdout carries the results or the trace.
  std::FILE* verdict = c.results == "-" || c.opt.trace_path == "-" ? stderr : stdout;
  std::fprintf(verdict, "%s\n", scenario::verdictLine(r).c_str());
  std::fflush(verdict);
  if (!c.results.empty()) writeOutput(c.results, scenario::resultsToJson(r));
  return r.success ? 0 : 1;
}

}  // namespace

Runner addRun(CLI::App& app) {
  auto o = std::make_shared<RunCmd>();
  app.add_option("SCENARIO", o->scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--seed", o->seed, "random seed (overrides the scenario's)")->check(CLI::Range(0L, 1L << 40));
  app.add_option("--video", o->opt.video_path, "render to FILE.mp4")->check(outputFileCheck(false));
  app.add_option("--size", o->size, "video size WxH")->check(frameSizeCheck())->capture_default_str();
  app.add_option("--fps", o->opt.fps, "video frame rate")->check(CLI::Range(1, 240))->capture_default_str();
  app.add_flag("!--no-shadows", o->opt.shadows, "render the video without shadows (faster)");
  app.add_option("--results", o->results, "write results to FILE.json ('-': standard output)")
      ->check(outputFileCheck());
  app.add_option("--trace", o->opt.trace_path, "write a trace to FILE.jsonl ('-': standard output)")
      ->check(outputFileCheck());
  app.add_option("--save-scene", o->opt.save_scene_path, "write the composed scene to FILE.xml")
      ->check(outputFileCheck(false));
  addBudgetOptions(app, o->budgets);
  return [o] { return runOne(*o); };
}

}  // namespace sticky::app
