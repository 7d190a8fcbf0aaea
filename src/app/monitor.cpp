#include "app/monitor.h"

#include <cstdio>

namespace sticky::app {

std::string describeFrame(const touch::TouchFrame& f) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "t=%8.3f touches=%zu", f.t_s, f.touches.size());
  std::string s = buf;
  for (const touch::Touch& t : f.touches) {
    std::snprintf(buf, sizeof buf, " [#%lld %s:%d u=%.3f v=%.3f]", static_cast<long long>(t.uid),
                  t.source.c_str(), t.id, t.u, t.v);
    s += buf;
  }
  if (f.tilt_rad) {
    std::snprintf(buf, sizeof buf, " tilt=%.4f", *f.tilt_rad);
    s += buf;
  }
  return s;
}

Monitor::Monitor(const std::string& frames_path, bool print) : print_(print) {
  if (!frames_path.empty()) writer_ = std::make_unique<touch::FramesWriter>(frames_path);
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

}  // namespace sticky::app
