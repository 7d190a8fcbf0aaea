// `sticky run`, `sweep` and `merge`: scenarios headless, over seeds, and their tables.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/commands.h"
#include "scenario/run.h"
#include "scenario/scenario_file.h"
#include "touch/input_error.h"
#include "touch/io/output_file.h"
#include "render/video_writer.h"

namespace sticky::app {

namespace fs = std::filesystem;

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

void parseSize(const std::string& s, int& w, int& h) {
  int a = 0, b = 0;
  char x = 0;
  std::istringstream in(s);
  if (!(in >> a >> x >> b) || x != 'x' || a < 16 || b < 16 || a > 8192 || b > 8192 || a % 2 || b % 2)
    throw InputError("", 0, "--size", "expected WxH with even sizes in 16..8192, got '" + s + "'");
  w = a;
  h = b;
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << text << '\n';
  io::closeOutput(out, path);
}

int runOne(RunCmd& c) {
  parseSize(c.size, c.opt.width, c.opt.height);
  if (!c.opt.video_path.empty()) render::checkVideoPath(c.opt.video_path);
  c.opt.progress = isatty(STDERR_FILENO) != 0;
  const scenario::ScenarioDef def =
      scenario::loadScenario(c.scenario, c.seed >= 0 ? std::optional<long>(c.seed) : std::nullopt, c.budgets);
  const scenario::RunResult r = scenario::runScenario(def, c.opt);
  std::printf("%s\n", scenario::verdictLine(r).c_str());
  if (!c.results.empty()) writeFile(c.results, scenario::resultsToJson(r));
  return r.success ? 0 : 1;
}

// "A..B" -> [A, B]
std::pair<long, long> parseSeeds(const std::string& s) {
  const auto dots = s.find("..");
  try {
    if (dots == std::string::npos) {
      const long a = std::stol(s);
      return {a, a};
    }
    const long a = std::stol(s.substr(0, dots)), b = std::stol(s.substr(dots + 2));
    if (a < 0 || b < a) throw std::invalid_argument("order");
    return {a, b};
  } catch (const std::exception&) {
    throw InputError("", 0, "--seeds", "expected A..B with 0 <= A <= B, got '" + s + "'");
  }
}

std::pair<int, int> parseShard(const std::string& s) {
  if (s.empty()) return {0, 1};
  const auto slash = s.find('/');
  try {
    const int i = std::stoi(s.substr(0, slash)), n = std::stoi(s.substr(slash + 1));
    if (slash == std::string::npos || n < 1 || i < 0 || i >= n) throw std::invalid_argument("range");
    return {i, n};
  } catch (const std::exception&) {
    throw InputError("", 0, "--shard", "expected I/N with 0 <= I < N, got '" + s + "'");
  }
}

// Success table: scenario -> (successes, runs).
void printTable(const std::vector<scenario::RunResult>& rs) {
  std::map<std::string, std::pair<int, int>> t;
  for (const auto& r : rs) {
    auto& e = t[r.scenario];
    e.first += r.success ? 1 : 0;
    e.second += 1;
  }
  std::printf("%-36s %8s %6s %8s\n", "scenario", "success", "runs", "rate");
  int s = 0, n = 0;
  for (const auto& [name, e] : t) {
    std::printf("%-36s %8d %6d %7.0f%%\n", name.c_str(), e.first, e.second, 100.0 * e.first / e.second);
    s += e.first;
    n += e.second;
  }
  if (n) std::printf("%-36s %8d %6d %7.0f%%\n", "all", s, n, 100.0 * s / n);
}

struct SweepCmd {
  std::vector<std::string> files;
  std::string seeds, shard, dir = "sweep";
  scenario::Budgets budgets;
};

int runSweep(const SweepCmd& c) {
  const auto [a, b] = parseSeeds(c.seeds);
  const auto [shard, shards] = parseShard(c.shard);
  // Validate every file before running anything: a typo fails fast, with exit 2.
  for (const auto& f : c.files) scenario::loadScenario(f, std::nullopt, c.budgets);
  fs::create_directories(c.dir);
  std::vector<scenario::RunResult> all;
  long job = 0;
  for (const auto& f : c.files)
    for (long seed = a; seed <= b; ++seed, ++job) {
      if (job % shards != shard) continue;
      const auto def = scenario::loadScenario(f, seed, c.budgets);
      const auto r = scenario::runScenario(def, {});
      std::printf("%s\n", scenario::verdictLine(r).c_str());
      std::fflush(stdout);
      writeFile(c.dir + "/" + def.name + "." + std::to_string(seed) + ".json", scenario::resultsToJson(r));
      all.push_back(r);
    }
  printTable(all);
  return 0;
}

int runMerge(const std::string& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir, 0, "", "not a directory");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<scenario::RunResult> all;
  std::ofstream merged(dir + "/merged.jsonl");
  for (const auto& p : files) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    all.push_back(scenario::resultsFromJson(ss.str(), p.string()));
    std::string line = ss.str();
    line.erase(std::remove(line.begin(), line.end(), '\n'), line.end());
    merged << line << '\n';
  }
  printTable(all);
  std::fprintf(stderr, "sticky merge: %zu results, written to %s/merged.jsonl\n", all.size(), dir.c_str());
  return 0;
}

}  // namespace

Runner addRun(CLI::App& app) {
  auto o = std::make_shared<RunCmd>();
  app.add_option("SCENARIO", o->scenario, "scenario file (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--seed", o->seed, "random seed (overrides the scenario's)")->check(CLI::Range(0L, 1L << 40));
  app.add_option("--video", o->opt.video_path, "render to FILE.mp4");
  app.add_option("--size", o->size, "video size WxH")->capture_default_str();
  app.add_option("--fps", o->opt.fps, "video frame rate")->check(CLI::Range(1, 240))->capture_default_str();
  app.add_flag("!--no-shadows", o->opt.shadows, "render the video without shadows (faster)");
  app.add_option("--results", o->results, "write results to FILE.json");
  app.add_option("--trace", o->opt.trace_path, "write a trace to FILE.jsonl");
  app.add_option("--save-scene", o->opt.save_scene_path, "write the composed scene to FILE.xml");
  addBudgetOptions(app, o->budgets);
  return [o] { return runOne(*o); };
}

Runner addSweep(CLI::App& app) {
  auto o = std::make_shared<SweepCmd>();
  app.add_option("SCENARIO", o->files, "scenario files")->required()->check(CLI::ExistingFile);
  app.add_option("--seeds", o->seeds, "seed range A..B")->required();
  app.add_option("--shard", o->shard, "run only jobs J with J mod N = I (I/N)");
  app.add_option("--results-dir", o->dir, "directory for the JSON results")->capture_default_str();
  addBudgetOptions(app, o->budgets);
  return [o] { return runSweep(*o); };
}

Runner addMerge(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  app.add_option("DIR", *dir, "directory of sweep results")->required();
  return [dir] { return runMerge(*dir); };
}

}  // namespace sticky::app
