#include "app/monitor.h"

#include <cstdio>
#include <stdexcept>

#include "touch/text.h"

namespace sticky::app {

std::string describeFrame(const touch::TouchFrame& f) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "t=%8.3f touches=%zu", f.t_s, f.touches.size());
  std::string s = buf;
  for (const touch::Touch& t : f.touches) {
    std::snprintf(buf, sizeof buf, " [#%lld %s:%d u=%.3f v=%.3f]", static_cast<long long>(t.uid),
                  text::printable(t.source, 64).c_str(), t.id, t.u, t.v);
    s += buf;
  }
  if (f.tilt_rad) {
    std::snprintf(buf, sizeof buf, " tilt=%.4f", *f.tilt_rad);
    s += buf;
  }
  return s;
}

Monitor::Monitor(const std::string& frames_path, bool print, std::uint64_t max_frames_bytes) : print_(print) {
  if (!frames_path.empty()) writer_ = std::make_unique<touch::FramesWriter>(frames_path, max_frames_bytes);
}

void Monitor::onFrame(const touch::TouchFrame& f) {
  ++n_;
  if (writer_) writer_->write(f);
  if (print_) std::printf("%s\n", describeFrame(f).c_str());
}

void Monitor::flush() {
  if (writer_) writer_->flush();
  std::fflush(stdout);
}

void Monitor::finish() {
  std::fflush(stdout);
  if (!writer_) return;
  writer_->close();
  if (!writer_->error().empty()) throw std::runtime_error(writer_->error());
  if (writer_->dropped())
    std::fprintf(stderr, "sticky: warning: %llu frames not written: the frames file reached its size budget (--max-output-mb)\n",
                 static_cast<unsigned long long>(writer_->dropped()));
}

}  // namespace sticky::app
