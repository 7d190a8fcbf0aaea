#include "app/sweep_files.h"

#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "touch/input_error.h"
#include "version/version.h"

namespace sticky::app {

namespace fs = std::filesystem;

fs::path resultKey(const std::string& scenario_file) {
  const fs::path given = fs::path(scenario_file).lexically_normal();
  fs::path key = given.is_absolute() ? given.lexically_relative(fs::current_path()) : given;
  if (key.empty() || *key.begin() == "..") key = fs::absolute(given).lexically_normal().relative_path();
  key.replace_extension();
  return key;
}

fs::path resultPathOfKey(const fs::path& dir, const fs::path& key, long seed) {
  fs::path p = dir / key;
  p += ".seed" + std::to_string(seed) + ".json";
  return p;
}

fs::path resultPath(const fs::path& dir, const std::string& scenario_file, long seed) {
  return resultPathOfKey(dir, resultKey(scenario_file), seed);
}

namespace {
// FNV-1a, 64 bits: a stable hash (std::hash may differ between builds).
void fnv(std::uint64_t& h, const std::string& s) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  h = (h ^ 0xff) * 1099511628211ULL;  // separator: "ab","c" differs from "a","bc"
}
}  // namespace

std::string sweepId(const std::vector<std::string>& files, SeedRange seeds) {
  std::uint64_t h = 14695981039346656037ULL;
  fnv(h, kVersion);
  fnv(h, kGitCommit);
  for (const std::string& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    fnv(h, resultKey(f).string());
    fnv(h, ss.str());
  }
  fnv(h, std::to_string(seeds.first) + ".." + std::to_string(seeds.last));
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
  return buf;
}

std::optional<SweepManifest> readManifest(const fs::path& dir) {
  const fs::path p = dir / "sweep.json";
  if (!fs::exists(p)) return std::nullopt;
  std::ifstream in(p);
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    SweepManifest m;
    m.sweep_id = j.at("sweep_id").get<std::string>();
    m.files = j.at("files").get<std::vector<std::string>>();
    m.keys = j.at("keys").get<std::vector<std::string>>();
    m.seeds = {j.at("seeds").at(0).get<long>(), j.at("seeds").at(1).get<long>()};
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(p.string(), 0, "", std::string("not a sweep manifest: ") + e.what());
  }
}

void writeManifest(const fs::path& dir, const SweepManifest& m) {
  nlohmann::ordered_json j;
  j["sweep_id"] = m.sweep_id;
  j["files"] = m.files;
  j["keys"] = m.keys;
  j["seeds"] = {m.seeds.first, m.seeds.last};
  j["sticky_version"] = kVersion;
  j["sticky_commit"] = kGitCommit;
  const fs::path tmp = dir / ("sweep.json.tmp" + std::to_string(getpid()));
  {
    std::ofstream out(tmp);
    out << j.dump(1) << '\n';
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, dir / "sweep.json");
}

}  // namespace sticky::app
