// Where a sweep keeps its results, and which sweep they belong to.
//
// A sweep's results folder holds one results file per run, named after the scenario
// file's path (never its `name:`, which two files may share) and the seed:
// `DIR/scenarios/cloth/tear.seed3.json` for `scenarios/cloth/tear.yaml` seed 3, and
// `sweep.json`, the manifest: the sweep id, the files and the seed range. The sweep
// id is a hash of what decides the results (sticky's version and commit, each file's
// path and contents, the seeds), so every shard of one sweep, on any machine, computes
// the same id, and results of another sweep are recognised.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_checks.h"

namespace sticky::app {

struct SweepManifest {
  std::string sweep_id;            // 16 hex digits
  std::vector<std::string> files;  // scenario files as given on the command line
  std::vector<std::string> keys;   // their resultKey()s: DIR/<key>.seed<N>.json
  SeedRange seeds;
};

// The scenario file's path relative to the working folder, without its extension
// and without any ".." (a file outside the working folder keeps its absolute path
// below the results folder): results never land outside the results folder.
std::filesystem::path resultKey(const std::string& scenario_file);
// DIR/<key>.seed<N>.json
std::filesystem::path resultPathOfKey(const std::filesystem::path& dir, const std::filesystem::path& key, long seed);
// DIR/<resultKey(scenario_file)>.seed<N>.json
std::filesystem::path resultPath(const std::filesystem::path& dir, const std::string& scenario_file, long seed);
// The sweep id of these files and seeds (reads the files).
std::string sweepId(const std::vector<std::string>& files, SeedRange seeds);

// DIR/sweep.json; nullopt when absent. Throws InputError when it is unreadable.
std::optional<SweepManifest> readManifest(const std::filesystem::path& dir);
// Writes DIR/sweep.json atomically (shards running at once write the same bytes).
void writeManifest(const std::filesystem::path& dir, const SweepManifest& m);

}  // namespace sticky::app
