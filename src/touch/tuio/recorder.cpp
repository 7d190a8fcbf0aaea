#include "touch/tuio/recorder.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "version/version.h"
#include "touch/tuio/replay.h"

namespace sticky::touch::tuio {

Recorder::Recorder(const std::string& path, TimeTag start, const TuioSettings& settings,
                   std::uint64_t max_bytes)
    : path_(path), max_bytes_(max_bytes) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot write recording " + path + ": " + std::strerror(errno));
  OscMessage m;
  m.path = "/sticky/start";
  m.args.push_back(OscArg::str("sticky"));
  m.args.push_back(OscArg::str(kVersion));
  m.args.push_back(OscArg::str(kGitCommit));
  put(formatOscdumpLine(start, m), false);
  put(formatOscdumpLine(start, settingsMarker(settings)), false);
  check(std::fflush(file_));
  last_flush_ = start;
}

Recorder::~Recorder() {
  if (file_) std::fclose(file_);
}

void Recorder::check(int rc) {
  if (rc >= 0 && !std::ferror(file_)) return;
  if (error_.empty()) error_ = "cannot write recording " + path_ + ": " + std::strerror(errno);
}

// One line, unless the file is full or broken; `counted` lines are messages.
void Recorder::put(const std::string& line, bool counted) {
  if (!file_ || !error_.empty() || bytes_ + line.size() + 1 > max_bytes_) {
    dropped_ += counted;
    return;
  }
  check(std::fprintf(file_, "%s\n", line.c_str()));
  bytes_ += line.size() + 1;
  written_ += counted;
}

void Recorder::write(TimeTag tag, const std::string& sender, const OscMessage& m) {
  if (!file_) return;
  if (sender != last_sender_) {
    OscMessage s;
    s.path = "/sticky/sender";
    s.args.push_back(OscArg::str(sender));
    put(formatOscdumpLine(tag, s), false);
    last_sender_ = sender;
  }
  put(formatOscdumpLine(tag, m), true);
  tick(tag);
}

void Recorder::writeMarker(TimeTag tag, const OscMessage& m) {
  put(formatOscdumpLine(tag, m), true);
  tick(tag);
}

void Recorder::tick(TimeTag now) {
  if (file_ && timeTagDiff(now, last_flush_) >= 1.0) {
    check(std::fflush(file_));
    last_flush_ = now;
  }
}

void Recorder::close(TimeTag end) {
  if (!file_) return;
  // One argument, the count of messages recorded: liblo's oscsendfile cannot send a
  // line without a type string (it reuses the previous line's and fails).
  OscMessage m;
  m.path = "/sticky/end";
  m.args.push_back(OscArg::i32(static_cast<std::int32_t>(written_)));
  max_bytes_ = UINT64_MAX;  // the end marker always fits: the cap is on messages
  put(formatOscdumpLine(end, m), false);
  check(std::fflush(file_));
  if (std::fclose(file_) != 0 && error_.empty())
    error_ = "cannot write recording " + path_ + ": " + std::strerror(errno);
  file_ = nullptr;
}

}  // namespace sticky::touch::tuio
