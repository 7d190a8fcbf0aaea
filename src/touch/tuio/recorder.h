// Writes every OSC message a session receives in oscdump text (oscdump_format.h),
// with its arrival time as the time tag. Flushed at least once a second, so a crash
// loses under a second of input.
#pragma once

#include <cstdio>
#include <string>

#include "touch/tuio/oscdump_format.h"

namespace sticky::touch::tuio {

class Recorder {
 public:
  // Opens `path` for writing and writes the /sticky/start marker at `start`.
  // Throws std::runtime_error if the file cannot be opened.
  Recorder(const std::string& path, TimeTag start);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void write(TimeTag tag, const std::string& sender, const OscMessage& m);
  // Flushes if the last flush is at least a second old (call it often).
  void tick(TimeTag now);
  // Writes /sticky/end and closes the file.
  void close(TimeTag end);
  std::uint64_t messagesWritten() const { return written_; }

 private:
  std::FILE* file_ = nullptr;
  std::string last_sender_;
  TimeTag last_flush_ = 0;
  std::uint64_t written_ = 0;
};

}  // namespace sticky::touch::tuio
