// Closing an output file so that a write error (a full disk, /dev/full) is an error
// and not a silently short file.
#pragma once

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace sticky::io {

// Flushes and closes `out`; throws std::runtime_error naming `path` if any write failed.
inline void closeOutput(std::ofstream& out, const std::string& path) {
  errno = 0;
  out.flush();
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path + (errno ? std::string(": ") + std::strerror(errno) : ""));
}

// The same for any stream: a file stream is closed, another (standard output for "-")
// flushed; throws if any write failed.
inline void closeOutput(std::ostream& out, const std::string& path) {
  if (auto* f = dynamic_cast<std::ofstream*>(&out)) return closeOutput(*f, path);
  errno = 0;
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + path + (errno ? std::string(": ") + std::strerror(errno) : ""));
}

}  // namespace sticky::io
