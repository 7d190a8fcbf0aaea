// `sticky run`: one scenario headless (video, results, trace on request). `sweep`
// and `merge` are in cmd_sweep.cpp and cmd_merge.cpp.
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/budget_options.h"
#include "app/cli_checks.h"
#include "app/commands.h"
#include "session/run.h"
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
  const scenario::RunResult r = session::runScenario(def, c.opt);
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
