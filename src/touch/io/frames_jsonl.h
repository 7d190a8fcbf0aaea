// TouchFrames as JSON lines, the DESIGN.md "frames" format:
// {"t": s, "touches": [{"id", "source", "u", "v", "du", "dv", "area"}], "tilt": f|null}
// plus "uid", "width" and "height" (added fields; readers ignore what they don't know).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "touch/touch_frame.h"

namespace sticky::touch {

std::string frameToJson(const TouchFrame& f);
// Parses one line written by frameToJson. Throws sticky::InputError on bad input.
TouchFrame frameFromJson(const std::string& line, const std::string& file = "", int lineno = 0);
std::vector<TouchFrame> readFramesJsonl(const std::string& path);

// Appends frames to a file as they come, up to max_bytes (the size budget: later
// frames are counted as dropped). A write error (a full disk) stops writing and is
// kept for error(), which the caller turns into exit code 2.
class FramesWriter {
 public:
  // Throws std::runtime_error if the file cannot be opened.
  explicit FramesWriter(const std::string& path, std::uint64_t max_bytes = UINT64_MAX);
  ~FramesWriter();
  FramesWriter(const FramesWriter&) = delete;
  FramesWriter& operator=(const FramesWriter&) = delete;
  void write(const TouchFrame& f);
  void flush();
  void close();  // flushes and closes; error() then tells whether every byte got out
  const std::string& error() const { return error_; }
  std::uint64_t dropped() const { return dropped_; }  // frames past max_bytes or an error

 private:
  void check(int rc);
  std::FILE* file_ = nullptr;
  std::string path_;
  std::uint64_t max_bytes_, bytes_ = 0, dropped_ = 0;
  std::string error_;
};

}  // namespace sticky::touch
