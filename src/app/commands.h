// The subcommands of `sticky`. Each registers its options on a CLI11 subcommand and
// returns the function that runs it; the function's result is the exit code
// (0 done, 1 task failed, 2 bad input or usage).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace sticky::app {

using Runner = std::function<int()>;

Runner addLive(CLI::App& app);
Runner addReplay(CLI::App& app);
Runner addBench(CLI::App& app);
Runner addRun(CLI::App& app);
Runner addSweep(CLI::App& app);
Runner addMerge(CLI::App& app);
// The default demo when `sticky` is run with no subcommand.
int runDefaultDemo();

}  // namespace sticky::app
