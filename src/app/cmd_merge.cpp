// `sticky merge DIR`: every run's results of one sweep as one table (merged.jsonl,
// merged.csv), a summary, and a verdict CI can gate on.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/sweep_files.h"
#include "app/sweep_table.h"
#include "touch/input_error.h"

namespace sticky::app {

namespace fs = std::filesystem;

namespace {

struct MergeCmd {
  std::string dir, csv;
  double min_success = 1.0;
  bool any_sweep = false;
};

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int runMerge(const MergeCmd& c) {
  if (!fs::is_directory(c.dir)) throw InputError(c.dir, 0, "", "not a folder");
  const auto manifest = readManifest(c.dir);
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(c.dir); it != fs::recursive_directory_iterator(); ++it)
    if (it->is_regular_file() && it->path().extension() == ".json" &&
        !(it.depth() == 0 && it->path().filename() == "sweep.json"))
      files.push_back(it->path().lexically_normal());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(c.dir, 0, "", "no results (*.json) in the folder");
  std::vector<scenario::RunResult> all;
  std::string id = manifest ? manifest->sweep_id : "";
  for (const auto& p : files) {
    scenario::RunResult r = scenario::resultsFromJson(readText(p), p.string());
    if (id.empty() && all.empty()) id = r.sweep_id;
    if (r.sweep_id != id && !c.any_sweep)
      throw InputError(p.string(), 0, "sweep_id",
                       "from sweep '" + r.sweep_id + "', not '" + id + "' (pass --any-sweep to merge them anyway)");
    all.push_back(std::move(r));
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return a.file != b.file ? a.file < b.file : a.seed < b.seed;
  });
  // Runs the manifest plans but no results file holds count as failures.
  std::vector<std::string> missing;
  if (manifest && !c.any_sweep) {
    std::set<fs::path> have(files.begin(), files.end());
    for (size_t k = 0; k < manifest->keys.size(); ++k)
      for (long s = manifest->seeds.first; s <= manifest->seeds.last; ++s)
        if (!have.count(resultPathOfKey(c.dir, manifest->keys[k], s).lexically_normal()))
          missing.push_back(manifest->files[k] + " seed " + std::to_string(s));
  }
  {
    std::ofstream merged(fs::path(c.dir) / "merged.jsonl");
    for (const auto& r : all) {
      std::string line = scenario::resultsToJson(r);
      line.erase(std::remove(line.begin(), line.end(), '\n'), line.end());
      merged << line << '\n';
    }
  }
  const std::string csv = c.csv.empty() ? (fs::path(c.dir) / "merged.csv").string() : c.csv;
  if (csv == "-") {
    writeRunsCsv(std::cout, all);
  } else {
    std::ofstream out(csv);
    writeRunsCsv(out, all);
    if (!out) throw std::runtime_error("cannot write " + csv);
  }
  std::ostream& text = csv == "-" ? std::cerr : std::cout;
  printSuccessTable(text, all);
  printSummary(text, all);
  for (const auto& m : missing) text << "missing: " << m << '\n';
  const double planned = static_cast<double>(all.size() + missing.size());
  const double rate = (successFraction(all) * static_cast<double>(all.size())) / planned;
  std::fprintf(stderr, "sticky merge: %zu results of sweep %s (%zu missing), %.1f%% passed; merged.jsonl, %s\n",
               all.size(), id.empty() ? "(none)" : id.c_str(), missing.size(), 100 * rate, csv.c_str());
  if (rate < c.min_success) {
    std::fprintf(stderr, "sticky merge: below --min-success %.1f%%\n", 100 * c.min_success);
    return 1;
  }
  return 0;
}

}  // namespace

Runner addMerge(CLI::App& app) {
  auto o = std::make_shared<MergeCmd>();
  app.add_option("DIR", o->dir, "folder of sweep results")->required();
  app.add_option("--csv", o->csv, "one row per run (file,seed,pass,criteria...) to FILE (default DIR/merged.csv)")
      ->check(outputFileCheck());
  app.add_option("--min-success", o->min_success,
                 "exit 1 when fewer of the sweep's planned runs pass (fraction; missing runs count as failed)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_flag("--any-sweep", o->any_sweep, "merge results of different sweeps (no sweep id check, no missing runs)");
  return [o] { return runMerge(*o); };
}

}  // namespace sticky::app
