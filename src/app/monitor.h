// The monitor: prints touch frames as they come, and writes them to --frames.
// It is the input layer on its own, with no application behind it.
#pragma once

#include <memory>
#include <string>

#include "touch/io/frames_jsonl.h"
#include "touch/touch_frame.h"

namespace sticky::app {

class Monitor {
 public:
  Monitor(const std::string& frames_path, bool print);
  void onFrame(const touch::TouchFrame& f);
  std::uint64_t frames() const { return n_; }
  void flush();

 private:
  std::unique_ptr<touch::FramesWriter> writer_;
  bool print_;
  std::uint64_t n_ = 0;
};

std::string describeFrame(const touch::TouchFrame& f);

}  // namespace sticky::app
