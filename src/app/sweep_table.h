// Tables over many runs' results: the success table, the per-run CSV and the
// summary (failing seeds, each criterion's min/median/max), shared by `sweep` and
// `merge`.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "scenario/results.h"

namespace sticky::app {

// Per scenario file: successes, runs, rate; then "all".
void printSuccessTable(std::ostream& out, const std::vector<scenario::RunResult>& runs);
// Per scenario file: the seeds that failed, and each criterion's min/median/max
// over its runs (NaN values, which never pass, are counted apart).
void printSummary(std::ostream& out, const std::vector<scenario::RunResult>& runs);
// One row per run: file,seed,pass, then one column per criterion name (the union
// over all runs, in order of first appearance; empty where a run has none). Numbers
// at full precision (%.17g, they read back to the same double).
void writeRunsCsv(std::ostream& out, const std::vector<scenario::RunResult>& runs);
// Fraction of runs that passed (1 for no runs).
double successFraction(const std::vector<scenario::RunResult>& runs);

}  // namespace sticky::app
