// One parser for the command line's compound values: sizes "WxH", seed ranges
// "A..B", shards "I/N", fractions and output paths. Each has a CLI11 validator, so
// every subcommand rejects the same bad text the same way (exit code 2, before
// anything runs), and a parse function for the validated text.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace sticky::app {

struct FrameSize {
  int width = 0, height = 0;  // pixels, even, in 16..8192
};
struct SeedRange {
  long first = 0, last = 0;  // inclusive, 0 <= first <= last
};
struct Shard {
  int index = 0, count = 1;  // this process runs jobs j with j mod count == index
};

// The parsers: nullopt for text that is not exactly the form (no trailing junk).
std::optional<FrameSize> parseFrameSize(const std::string& s);
std::optional<SeedRange> parseSeedRange(const std::string& s);
std::optional<Shard> parseShard(const std::string& s);

// Validators for add_option(...)->check(...).
CLI::Validator frameSizeCheck();
CLI::Validator seedRangeCheck();
CLI::Validator shardCheck();
// An output file: "-" (standard output) when allow_stdout, else a path whose folder
// exists and is writable and which is not itself a folder.
CLI::Validator outputFileCheck(bool allow_stdout = true);

// The shard a Slurm array task runs: from SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN
// (default 0), SLURM_ARRAY_TASK_STEP (default 1) and SLURM_ARRAY_TASK_COUNT; nullopt
// outside a job array. Throws InputError when the variables are inconsistent.
std::optional<Shard> shardFromSlurm();

}  // namespace sticky::app
