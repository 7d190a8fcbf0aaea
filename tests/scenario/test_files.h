// Files the scenario tests write and read back. ctest runs each case as its own
// process, two at a time, so a name carries the process id: two cases never share one.
#pragma once

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

// "stem.<pid>.ext" in the working directory.
inline std::string tempPath(const std::string& stem, const std::string& ext = ".yaml") {
  return stem + "." + std::to_string(getpid()) + ext;
}

// A whole file ("" if missing).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
