#include "touch/tuio/recorder.h"

#include <stdexcept>

#include "version/version.h"

namespace sticky::touch::tuio {

Recorder::Recorder(const std::string& path, TimeTag start) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot write recording " + path);
  OscMessage m;
  m.path = "/sticky/start";
  m.args.push_back(OscArg::str("sticky"));
  m.args.push_back(OscArg::str(kVersion));
  m.args.push_back(OscArg::str(kGitCommit));
  std::fprintf(file_, "%s\n", formatOscdumpLine(start, m).c_str());
  std::fflush(file_);
  last_flush_ = start;
}

Recorder::~Recorder() {
  if (file_) std::fclose(file_);
}

void Recorder::write(TimeTag tag, const std::string& sender, const OscMessage& m) {
  if (!file_) return;
  if (sender != last_sender_) {
    OscMessage s;
    s.path = "/sticky/sender";
    s.args.push_back(OscArg::str(sender));
    std::fprintf(file_, "%s\n", formatOscdumpLine(tag, s).c_str());
    last_sender_ = sender;
  }
  std::fprintf(file_, "%s\n", formatOscdumpLine(tag, m).c_str());
  ++written_;
  tick(tag);
}

void Recorder::tick(TimeTag now) {
  if (file_ && timeTagDiff(now, last_flush_) >= 1.0) {
    std::fflush(file_);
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
  std::fprintf(file_, "%s\n", formatOscdumpLine(end, m).c_str());
  std::fclose(file_);
  file_ = nullptr;
}

}  // namespace sticky::touch::tuio
