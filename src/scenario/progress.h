// Progress of a long task on stderr. On a terminal: a one-line bar redrawn at most
// ten times a second. Elsewhere (a log file, a batch job, CI): a line each time
// another 10% is done or 10 s have passed since the last line, with an ETA.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace sticky::scenario {

enum class ProgressMode { off, bar, lines };

// When the next progress line is due without a terminal: each 10% step of the done
// fraction, or 10 s since the last line, whichever comes first (never twice for
// one fraction). Also the elapsed time and the ETA by linear extrapolation.
class ProgressPacer {
 public:
  ProgressPacer() : start_(std::chrono::steady_clock::now()), last_(start_) {}
  bool due(double fraction) {
    const auto now = std::chrono::steady_clock::now();
    const int step = static_cast<int>(fraction * 10 + 1e-9);
    const bool ok = step > last_step_ || (now - last_ >= std::chrono::seconds(10) && fraction > last_fraction_);
    if (ok) last_step_ = std::max(last_step_, step), last_ = now, last_fraction_ = fraction;
    return ok;
  }
  double elapsedS() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  // Seconds left at this done fraction (negative when unknown: nothing done yet).
  double etaS(double fraction) const { return fraction > 0 ? elapsedS() * (1 - fraction) / fraction : -1; }

 private:
  std::chrono::steady_clock::time_point start_, last_;
  int last_step_ = 0;
  double last_fraction_ = 0;
};

class Progress {
 public:
  Progress(ProgressMode mode, std::string label) : mode_(mode), label_(std::move(label)) {}
  // Simulated time t_s of end_s done.
  void update(double t_s, double end_s) {
    const double f = end_s > 0 ? std::min(1.0, t_s / end_s) : 1.0;
    if (mode_ == ProgressMode::lines) {
      if (pacer_.due(f))
        std::fprintf(stderr, "%s: t=%.2f/%.2f s simulated (%d%%), %.0f s elapsed, ETA %.0f s\n", label_.c_str(), t_s,
                     end_s, static_cast<int>(f * 100), pacer_.elapsedS(), std::max(0.0, pacer_.etaS(f)));
      return;
    }
    if (mode_ != ProgressMode::bar) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(100) && t_s < end_s) return;
    last_ = now;
    const int width = 30;
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < static_cast<int>(f * width) ? '#' : '.';
    bar[width] = '\0';
    std::fprintf(stderr, "\r[%s] %3d%%  t=%.2f/%.2f s", bar, static_cast<int>(f * 100), t_s, end_s);
    std::fflush(stderr);
  }
  ~Progress() {
    if (mode_ == ProgressMode::bar) std::fprintf(stderr, "\n");
  }

 private:
  ProgressMode mode_;
  std::string label_;
  ProgressPacer pacer_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace sticky::scenario
