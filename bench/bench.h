// Benchmarks: suites that time a fixed unit of work and measure its error, writing
// rows in the DESIGN.md bench format. Benchmarks are programs, not tests: they
// assert nothing; their numbers go in reports and notes.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace sticky::bench {

// One measured setting, as in DESIGN.md "bench rows".
struct Row {
  std::string suite;       // "cloth", "ik", "touch", "scenarios"
  std::string case_name;   // what was measured, e.g. "curtain"
  std::string impl;        // "sticky", or the peer's name ("mujoco-composite", "kdl")
  int size = 0;            // suite-specific size (cloth grid side, active fingertips)
  int iterations = 0;      // solver iterations of the setting
  double time_us = 0;      // median wall time of one unit of work, microseconds
  double sim_s = 0;        // simulated time one unit covers, seconds (0 if none)
  double error = 0;        // the suite's error measure
  std::string error_unit;  // e.g. "fraction", "m"
  std::string settings;    // free text: the rest of the setting (substeps, damping...)
  std::string machine;     // where it was measured (machineDescription(), set by the writers)
};

// CPU model, core count and load average at the time of the call: every row carries
// it, so numbers from different machines (or a loaded one) are not compared blindly.
std::string machineDescription();

struct SuiteOptions {
  bool quick = false;      // a short run (CI): fewer sizes and repetitions
  // key=value words a row must all carry (size=, iterations= or a word of its
  // settings, e.g. method=gs); empty = every row. Suites that know a row's words
  // before running it skip the others (cloth-stability); `sticky bench` drops any
  // other row that does not match after the suite has run.
  std::vector<std::string> only;
};

// The words a row is matched against: "size=N iterations=I " + its settings.
std::string rowWords(const Row& r);
// True if every word of `only` is one of the space-separated words of `words`.
bool matchesOnly(const std::vector<std::string>& only, const std::string& words);
// For a suite's choice before a run, when `words` are only some of the row's words:
// true unless a word of `only` whose key (the part before '=') is the key of one of
// `words` is not itself one of them. Words with other keys (known only after the run,
// such as stable=yes) are left to matchesOnly on the finished row.
bool mayMatchOnly(const std::vector<std::string>& only, const std::string& words);

using SuiteFn = std::function<std::vector<Row>(const SuiteOptions&)>;

struct Suite {
  std::string name;
  SuiteFn run;
};

// Every suite `sticky bench` knows, in the order `bench all` runs them (suites.cpp).
const std::vector<Suite>& suites();

// Median of `reps` timed calls of fn, in microseconds. Calls fn `warmup` times first.
double medianTimeUs(const std::function<void()>& fn, int reps, int warmup = 3);

// Row writers. JSON: one object per line (.jsonl style); CSV with a header line.
// A row as one JSON object: the Row fields, "params" (the key=value words of
// `settings` as fields, numbers as numbers), sticky_version and sticky_commit.
std::string rowToJson(const Row& r);
// The writers; path "-" is standard output.
void writeJsonArray(const std::string& path, const std::vector<Row>& rows);  // --json: one JSON document
void writeJsonLines(const std::string& path, const std::vector<Row>& rows);  // --jsonl: one row a line
void writeCsv(const std::string& path, const std::vector<Row>& rows);        // numbers at full precision
// A fixed-width table for the terminal.
std::string formatTable(const std::vector<Row>& rows);

}  // namespace sticky::bench
