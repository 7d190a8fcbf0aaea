#include "data/data_dir.h"

#include <cstdlib>
#include <filesystem>

#ifndef STICKY_SOURCE_DIR
#define STICKY_SOURCE_DIR "."
#endif

namespace sticky {

namespace fs = std::filesystem;

namespace {

std::string& overrideDir() {
  static std::string dir;
  return dir;
}

// <folder of /proc/self/exe>/../share/sticky when it holds models/, else "".
std::string installedDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path share = (exe.parent_path() / ".." / "share" / "sticky").lexically_normal();
  return fs::is_directory(share / "models", ec) ? share.string() : "";
}

}  // namespace

std::string dataDir() {
  if (!overrideDir().empty()) return overrideDir();
  if (const char* env = std::getenv("STICKY_DATA"); env && *env) return env;
  static const std::string installed = installedDir();
  if (!installed.empty()) return installed;
  return STICKY_SOURCE_DIR;
}

void setDataDir(const std::string& dir) { overrideDir() = dir; }

std::string dataPath(const std::string& relative) { return dataDir() + "/" + relative; }

}  // namespace sticky
