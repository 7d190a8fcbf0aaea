// Writes every OSC message a session receives in oscdump text (oscdump_format.h),
// with its arrival time as the time tag. Flushed at least once a second, so a crash
// loses under a second of input. After /sticky/start comes /sticky/settings, the
// receiver settings the session ran with (replay.h), so a replay needs no flags.
// The file is capped at max_bytes (a flood cannot fill the disk): past it, messages
// are counted as dropped, not written, and the end marker still closes the file.
// A write error (a full disk) stops writing and is kept for error().
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "touch/tuio/oscdump_format.h"
#include "touch/tuio/tuio_tracker.h"

namespace sticky::touch::tuio {

class Recorder {
 public:
  // Opens `path` for writing and writes the /sticky/start and /sticky/settings
  // markers at `start`. Throws std::runtime_error if the file cannot be opened.
  Recorder(const std::string& path, TimeTag start, const TuioSettings& settings = {},
           std::uint64_t max_bytes = UINT64_MAX);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // A message from `sender` (a /sticky/sender marker precedes it when the sender changes).
  void write(TimeTag tag, const std::string& sender, const OscMessage& m);
  // A marker of the session itself (e.g. /sticky/key), not attributed to a sender.
  void writeMarker(TimeTag tag, const OscMessage& m);
  // Flushes if the last flush is at least a second old (call it often).
  void tick(TimeTag now);
  // Writes /sticky/end and closes the file.
  void close(TimeTag end);
  std::uint64_t messagesWritten() const { return written_; }
  std::uint64_t messagesDropped() const { return dropped_; }  // past max_bytes or after an error
  // Empty, or what went wrong writing ("cannot write r.osc: No space left on device").
  const std::string& error() const { return error_; }

 private:
  void put(const std::string& line, bool counted);
  void check(int rc);

  std::FILE* file_ = nullptr;
  std::string path_;
  std::string last_sender_;
  TimeTag last_flush_ = 0;
  std::uint64_t written_ = 0, dropped_ = 0;
  std::uint64_t bytes_ = 0, max_bytes_;
  std::string error_;
};

}  // namespace sticky::touch::tuio
