#include "live/quality.h"

#include <algorithm>
#include <cmath>

namespace sticky::live {

QualityGovernor::QualityGovernor(const QualitySettings& s) : s_(s) {
  hold_up_s_.fill(s.hold_up_s);
  entered_up_s_.fill(-1);
}

std::string QualityGovernor::levelName(int level) {
  return level == 0 ? "full" : level == 1 ? "no shadows" : "half size";
}

Quality QualityGovernor::quality() const {
  Quality q;
  q.level = level_;
  q.shadows = s_.shadows && level_ == 0;
  q.divisor = level_ >= 2 ? 2 : 1;
  return q;
}

bool QualityGovernor::change(int to, double now_s) {
  const int from = level_;
  if (to > from) {  // down: remember what this level cost, and flapping
    leaving_cycle_[static_cast<size_t>(from)] = mean_cycle_s_;
    const double up_at = entered_up_s_[static_cast<size_t>(from)];
    if (up_at >= 0 && now_s - up_at < s_.flap_s)
      hold_up_s_[static_cast<size_t>(from)] = std::min(s_.max_hold_up_s, 2 * hold_up_s_[static_cast<size_t>(from)]);
    cost_ratio_[static_cast<size_t>(to)] = 0;  // measured afresh below
  } else {
    entered_up_s_[static_cast<size_t>(to)] = now_s;
  }
  level_ = to;
  ++changes_;
  level_since_s_ = now_s;
  slow_since_s_ = headroom_since_s_ = -1;
  mean_cycle_s_ = 0;
  frames_at_level_ = 0;
  return true;
}

void QualityGovernor::restartMeasure() {
  frames_at_level_ = 0;
  mean_cycle_s_ = 0;
  slow_since_s_ = headroom_since_s_ = -1;
}

bool QualityGovernor::onFrame(double now_s, double cycle_s) {
  if (!(cycle_s > 0) || !std::isfinite(cycle_s)) return false;
  // The first frames at a new level pay for its set-up (llvmpipe compiles shaders on
  // first use): they would misstate its cost.
  if (++frames_at_level_ <= kSkipFrames) {
    level_since_s_ = now_s;
    return false;
  }
  // Exponential mean over time, not frames: a 1 fps display is judged over ~1 s too.
  if (mean_cycle_s_ <= 0) {
    mean_cycle_s_ = cycle_s;
  } else {
    const double dt = std::max(0.0, now_s - last_frame_s_);
    const double a = 1 - std::exp(-std::max(dt, cycle_s) / s_.mean_tau_s);
    mean_cycle_s_ += a * (cycle_s - mean_cycle_s_);
  }
  last_frame_s_ = now_s;
  if (s_.min_fps <= 0) return false;
  const double fps = 1 / mean_cycle_s_;
  // The first mean_tau_s at a new level only measures it.
  if (now_s - level_since_s_ < s_.mean_tau_s) return false;
  const size_t L = static_cast<size_t>(level_);
  int down = level_ + 1, up = level_ - 1;
  if (down == 1 && !s_.shadows) down = 2;  // level 1 would change nothing
  if (up == 1 && !s_.shadows) up = 0;
  if (L > 0 && cost_ratio_[L] == 0 && leaving_cycle_[static_cast<size_t>(up)] > 0)
    cost_ratio_[L] = leaving_cycle_[static_cast<size_t>(up)] / mean_cycle_s_;
  if ((fps < s_.min_fps || !latencyOk(mean_cycle_s_, 1)) && down < kLevels) {
    if (slow_since_s_ < 0) slow_since_s_ = now_s;
    if (now_s - slow_since_s_ >= s_.hold_down_s) return change(down, now_s);
  } else {
    slow_since_s_ = -1;
  }
  if (L > 0) {
    // The level above costs cost_ratio_ times this one (as measured when it was left;
    // until measured: 4 for half size, 2 for shadows, 8 for both).
    const double ratio = cost_ratio_[L] > 0 ? cost_ratio_[L] : (L == 2 && up == 1 ? 4.0 : L == 2 ? 8.0 : 2.0);
    const double predicted_fps = fps / ratio;
    if (predicted_fps >= s_.min_fps * s_.up_margin && latencyOk(mean_cycle_s_ * ratio, s_.up_margin)) {
      if (headroom_since_s_ < 0) headroom_since_s_ = now_s;
      if (now_s - headroom_since_s_ >= hold_up_s_[static_cast<size_t>(up)]) return change(up, now_s);
    } else {
      headroom_since_s_ = -1;
    }
  }
  return false;
}

}  // namespace sticky::live
