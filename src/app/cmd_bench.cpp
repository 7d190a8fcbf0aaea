// `sticky bench SUITE`: benchmark suites writing DESIGN.md bench rows.
#include <algorithm>
#include <cstdio>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "bench/bench.h"

namespace sticky::app {

namespace {

struct BenchOptions {
  std::string suite;
  std::string json_path, jsonl_path;
  std::string csv_path;
  bench::SuiteOptions suite_options;
};

int runBench(const BenchOptions& o) {
  std::vector<const bench::Suite*> chosen;
  std::string known;
  for (const bench::Suite& s : bench::suites()) {
    known += " " + s.name;
    if (o.suite == "all" || o.suite == s.name) chosen.push_back(&s);
  }
  if (chosen.empty()) {
    std::fprintf(stderr, "sticky bench: suite '%s' is not available (available:%s all)\n",
                 o.suite.c_str(), known.c_str());
    return 2;
  }
  // The human-readable table goes to stderr when stdout carries rows.
  std::FILE* table = o.json_path == "-" || o.jsonl_path == "-" || o.csv_path == "-" ? stderr : stdout;
  std::vector<bench::Row> rows;
  for (const bench::Suite* s : chosen) {
    std::fprintf(stderr, "sticky bench: running %s%s\n", s->name.c_str(),
                 o.suite_options.quick ? " (quick)" : "");
    std::vector<bench::Row> r = s->run(o.suite_options);
    r.erase(std::remove_if(r.begin(), r.end(),
                           [&](const bench::Row& row) {
                             return !bench::matchesOnly(o.suite_options.only, bench::rowWords(row));
                           }),
            r.end());
    const std::string machine = bench::machineDescription();  // load as the suite ends
    for (bench::Row& row : r) row.machine = machine;
    std::fprintf(table, "%s", bench::formatTable(r).c_str());
    std::fflush(table);
    rows.insert(rows.end(), r.begin(), r.end());
  }
  if (!o.suite_options.only.empty() && rows.empty())
    std::fprintf(stderr, "sticky bench: no row carries every word of --only\n");
  if (!o.json_path.empty()) bench::writeJsonArray(o.json_path, rows);
  if (!o.jsonl_path.empty()) bench::writeJsonLines(o.jsonl_path, rows);
  if (!o.csv_path.empty()) bench::writeCsv(o.csv_path, rows);
  return 0;
}

}  // namespace

Runner addBench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  app.add_option("SUITE", o->suite, "cloth | cloth-stability | ik | touch | render | scenarios | live | all")->required();
  app.add_option("--json", o->json_path, "write rows as one JSON array ('-': standard output)")
      ->check(outputFileCheck());
  app.add_option("--jsonl", o->jsonl_path, "write rows as JSON lines, one a line ('-': standard output)")
      ->check(outputFileCheck());
  app.add_option("--csv", o->csv_path, "write rows as CSV, numbers at full precision ('-': standard output)")
      ->check(outputFileCheck());
  app.add_flag("--quick", o->suite_options.quick, "a short run (as in CI)");
  app.add_option("--only", o->suite_options.only,
                 "keep only rows carrying every one of these key=value words, comma-separated "
                 "(e.g. size=128,method=gs,substeps=8); cloth-stability runs only the settings its "
                 "size, iterations, substeps, method and types words allow; a word not of the form key=value is refused")
      ->delimiter(',')
      ->check(CLI::Validator(
          [](std::string& w) -> std::string {
            const size_t eq = w.find('=');
            if (eq == std::string::npos || eq == 0 || eq + 1 == w.size() || w.find(' ') != std::string::npos)
              return "'" + w + "' is not a key=value word (e.g. size=128)";
            return "";
          },
          "KEY=VALUE"));
  return [o] { return runBench(*o); };
}

}  // namespace sticky::app
