// TouchFrames as JSON lines, the DESIGN.md "frames" format:
// {"t": s, "touches": [{"id", "source", "u", "v", "du", "dv", "area"}], "tilt": f|null}
// plus "uid", "width" and "height" (added fields; readers ignore what they don't know).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "touch/touch_frame.h"

namespace sticky::touch {

std::string frameToJson(const TouchFrame& f);
// Parses one line written by frameToJson. Throws sticky::InputError on bad input.
TouchFrame frameFromJson(const std::string& line, const std::string& file = "", int lineno = 0);
std::vector<TouchFrame> readFramesJsonl(const std::string& path);

// Appends frames to a file as they come.
class FramesWriter {
 public:
  explicit FramesWriter(const std::string& path);  // throws std::runtime_error
  ~FramesWriter();
  FramesWriter(const FramesWriter&) = delete;
  FramesWriter& operator=(const FramesWriter&) = delete;
  void write(const TouchFrame& f);
  void flush();

 private:
  std::FILE* file_ = nullptr;
};

}  // namespace sticky::touch
