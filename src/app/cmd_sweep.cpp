// `sticky sweep`: scenarios over a range of seeds, one results file per run, as one
// shard of a larger sweep (--shard, or a Slurm array task) if asked.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/budget_options.h"
#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/sweep_files.h"
#include "app/sweep_table.h"
#include "scenario/progress.h"
#include "session/run.h"
#include "scenario/scenario_file.h"
#include "touch/input_error.h"

namespace sticky::app {

namespace fs = std::filesystem;

namespace {

struct SweepCmd {
  std::vector<std::string> files;
  std::string seeds, shard, dir = "sweep";
  double min_success = 1.0;
  bool resume = false;
  scenario::Budgets budgets;  // --max-... overrides, applied to every file of the sweep
};

// A previous result of this run of this sweep, if --resume finds one.
std::optional<scenario::RunResult> previousResult(const fs::path& p, const std::string& sweep_id) {
  std::ifstream in(p);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    scenario::RunResult r = scenario::resultsFromJson(ss.str(), p.string());
    if (r.sweep_id == sweep_id) return r;
  } catch (const InputError&) {  // a half-written file from a killed run: run it again
  }
  return std::nullopt;
}

void writeResult(const fs::path& p, const scenario::RunResult& r) {
  fs::create_directories(p.parent_path());
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << scenario::resultsToJson(r) << '\n';
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, p);  // a killed run leaves no truncated results file behind
}

int runSweep(const SweepCmd& c) {
  const SeedRange seeds = *parseSeedRange(c.seeds);
  Shard shard;
  if (!c.shard.empty()) shard = *parseShard(c.shard);
  else if (auto s = shardFromSlurm()) shard = *s;
  // Validate every file before running anything: a typo or a file over a budget
  // fails fast, with exit 2.
  for (const auto& f : c.files) scenario::loadScenario(f, std::nullopt, c.budgets);
  SweepManifest manifest{sweepId(c.files, seeds), c.files, {}, seeds};
  for (const auto& f : c.files) manifest.keys.push_back(resultKey(f).string());
  fs::create_directories(c.dir);
  if (const auto old = readManifest(c.dir); old && old->sweep_id != manifest.sweep_id)
    throw InputError((fs::path(c.dir) / "sweep.json").string(), 0, "sweep_id",
                     "the folder holds sweep " + old->sweep_id + " (other files, seeds or sticky build), this is " +
                         manifest.sweep_id + ": choose another --results-dir");
  writeManifest(c.dir, manifest);
  std::vector<std::pair<std::string, long>> jobs;  // this shard's runs
  long job = 0;
  for (const auto& f : c.files)
    for (long seed = seeds.first; seed <= seeds.last; ++seed, ++job)
      if (job % shard.count == shard.index) jobs.emplace_back(f, seed);
  std::fprintf(stderr, "sticky sweep %s: shard %d/%d, %zu of %ld runs, results in %s\n", manifest.sweep_id.c_str(),
               shard.index, shard.count, jobs.size(), job, c.dir.c_str());
  std::vector<scenario::RunResult> all;
  scenario::ProgressPacer pacer;
  size_t done = 0, passed = 0, resumed = 0;
  for (const auto& [f, seed] : jobs) {
    const fs::path out = resultPath(c.dir, f, seed);
    std::optional<scenario::RunResult> r = c.resume ? previousResult(out, manifest.sweep_id) : std::nullopt;
    const bool was_resumed = r.has_value();
    if (was_resumed) {
      ++resumed;
    } else {
      r = session::runScenario(scenario::loadScenario(f, seed, c.budgets), {});
      r->sweep_id = manifest.sweep_id;
      writeResult(out, *r);
    }
    std::printf("%s%s\n", scenario::verdictLine(*r).c_str(), was_resumed ? " (resumed)" : "");
    std::fflush(stdout);
    passed += r->success ? 1 : 0;
    all.push_back(std::move(*r));
    const double f_done = static_cast<double>(++done) / static_cast<double>(jobs.size());
    if (pacer.due(f_done))
      std::fprintf(stderr, "sticky sweep: %zu/%zu runs done (%zu passed, %zu resumed), %.0f s elapsed, ETA %.0f s\n",
                   done, jobs.size(), passed, resumed, pacer.elapsedS(), pacer.etaS(f_done));
  }
  printSuccessTable(std::cout, all);
  const double rate = successFraction(all);
  if (rate < c.min_success) {
    std::fprintf(stderr, "sticky sweep: %.1f%% of runs passed, below --min-success %.1f%%\n", 100 * rate,
                 100 * c.min_success);
    return 1;
  }
  return 0;
}

}  // namespace

Runner addSweep(CLI::App& app) {
  auto o = std::make_shared<SweepCmd>();
  app.add_option("SCENARIO", o->files, "scenario files")->required()->check(CLI::ExistingFile);
  app.add_option("--seeds", o->seeds, "seed range A..B")->required()->check(seedRangeCheck());
  app.add_option("--shard", o->shard,
                 "run only jobs J with J mod N = I (I/N; jobs are files x seeds in order); default: the Slurm "
                 "array task (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT), else 0/1")
      ->check(shardCheck());
  app.add_option("--results-dir", o->dir, "folder for the results: DIR/<file path>.seed<N>.json and sweep.json")
      ->capture_default_str();
  app.add_option("--min-success", o->min_success, "exit 1 when fewer of this shard's runs pass (fraction)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_flag("--resume", o->resume, "skip runs whose results of this sweep exist");
  addBudgetOptions(app, o->budgets);
  return [o] { return runSweep(*o); };
}

}  // namespace sticky::app
