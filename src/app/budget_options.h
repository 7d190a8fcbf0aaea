// The --max-... overrides of a scenario file's resource budgets (docs/budgets.md),
// shared by `run` and `sweep` so both accept the same flags and refuse the same files.
#pragma once

#include <CLI/CLI.hpp>

#include "scenario/budgets.h"

namespace sticky::app {

// Adds --max-particles, --max-cloths, --max-time-limit, --max-steps, --max-samples and
// --max-file-kb to `app`; each writes its field of `b` (defaults: scenario::Budgets).
void addBudgetOptions(CLI::App& app, scenario::Budgets& b);

}  // namespace sticky::app
