// A one-line progress bar on stderr, redrawn at most ten times a second.
#pragma once

#include <chrono>
#include <cstdio>

namespace sticky::scenario {

class Progress {
 public:
  explicit Progress(bool on) : on_(on) {}
  void update(double t_s, double end_s) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100) && t_s < end_s) return;
    last_ = now;
    const int width = 30;
    const double f = end_s > 0 ? std::min(1.0, t_s / end_s) : 1.0;
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < static_cast<int>(f * width) ? '#' : '.';
    bar[width] = '\0';
    std::fprintf(stderr, "\r[%s] %3d%%  t=%.2f/%.2f s", bar, static_cast<int>(f * 100), t_s, end_s);
    std::fflush(stderr);
  }
  ~Progress() {
    if (on_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace sticky::scenario
