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
  // max_frames_bytes: the --frames file's size budget.
  Monitor(const std::string& frames_path, bool print, std::uint64_t max_frames_bytes = UINT64_MAX);
  void onFrame(const touch::TouchFrame& f);
  std::uint64_t frames() const { return n_; }
  void flush();
  // Closes the frames file; throws std::runtime_error if any of it could not be
  // written. Warns on stderr when frames were dropped by the size budget.
  void finish();

 private:
  std::unique_ptr<touch::FramesWriter> writer_;
  bool print_;
  std::uint64_t n_ = 0;
};

std::string describeFrame(const touch::TouchFrame& f);

}  // namespace sticky::app
