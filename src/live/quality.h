// The live window's picture quality, stepped down when drawing is too slow for the
// display rate the operator needs and back up when there is headroom:
//   level 0  full: the size asked for, shadows as asked
//   level 1  shadows off (skipped when shadows were off already)
//   level 2  half the width and height, scaled up to the window (nearest pixel)
// Judged by the frame rate drawing can reach (past the first frames at a level): 1 / the mean time from the start of a
// render to the end of its present (an exponential mean over ~1 s), so a scene that
// has nothing new to draw is not mistaken for a slow one.
// The touch-to-picture latency this allows is predicted from the same mean: a touch
// waits for the physics step (at most step_dt_s), for the render under way (half a
// cycle on average, one at worst) and for its own: at worst (the p95 the latency
// target is about) kLatencyCycles = 2 cycles + a step.
// Down: that rate below min_fps, or that latency above max_latency_s, for hold_down_s.
// Up: the rate predicted for the level above (the rate here divided by that level's
// cost ratio, measured when it was left) at least min_fps · up_margin, and its latency
// at most max_latency_s / up_margin, for hold_up_s. Hysteresis against flapping: each
// time a level is left downwards within flap_s of being entered upwards, the hold
// before stepping up into it again doubles (up to max_hold_up_s).
#pragma once

#include <array>
#include <string>

namespace sticky::live {

struct QualitySettings {
  double min_fps = 20;         // 0: never step down (by either rule)
  double max_latency_s = 0.06; // predicted touch-to-picture latency above this steps down (0: not judged)
  double step_dt_s = 0;        // the scene's fixed step (its part of the latency)
  bool shadows = true;         // level 0 draws shadows
  double hold_down_s = 2.0;
  double hold_up_s = 3.0;
  double up_margin = 1.25;
  double flap_s = 10.0;
  double max_hold_up_s = 120.0;
  double mean_tau_s = 1.0;     // time constant of the mean frame time
};

struct Quality {
  int level = 0;
  bool shadows = true;
  int divisor = 1;             // render size = window size / divisor
};

class QualityGovernor {
 public:
  explicit QualityGovernor(const QualitySettings& s);
  // One frame drawn and shown: it took cycle_s (render start to present end) and
  // ended at now_s. Returns true when the level changed (read quality()).
  bool onFrame(double now_s, double cycle_s);
  Quality quality() const;
  // The frames to come are measured afresh at this level (a new renderer: its first
  // frames are slow), without changing it.
  void restartMeasure();
  int level() const { return level_; }
  int changes() const { return changes_; }
  double meanCycleS() const { return mean_cycle_s_; }
  // "full", "no shadows", "half size"
  static std::string levelName(int level);

 private:
  bool change(int to, double now_s);
  double predictedLatencyS(double cycle_s) const { return kLatencyCycles * cycle_s + s_.step_dt_s; }
  bool latencyOk(double cycle_s, double margin) const {
    return s_.max_latency_s <= 0 || predictedLatencyS(cycle_s) * margin <= s_.max_latency_s;
  }
  static constexpr double kLatencyCycles = 2;
  static constexpr int kLevels = 3;
  static constexpr int kSkipFrames = 2;  // at a new level (and the first), not measured
  QualitySettings s_;
  int level_ = 0;
  int changes_ = 0;
  int frames_at_level_ = 0;
  double mean_cycle_s_ = 0;        // exponential mean at this level (0: no frame yet)
  double last_frame_s_ = -1;
  double level_since_s_ = 0;
  double slow_since_s_ = -1;       // the rate has been below min_fps since (-1: it is not)
  double headroom_since_s_ = -1;   // the level above has been predicted fast enough since
  std::array<double, kLevels> cost_ratio_{};    // mean cycle at level L-1 / at L (0: not measured)
  std::array<double, kLevels> leaving_cycle_{}; // mean cycle at L when it was left downwards
  std::array<double, kLevels> hold_up_s_{};     // hold before stepping up into level L
  std::array<double, kLevels> entered_up_s_{};  // when level L was last entered from below (-1: never)
};

}  // namespace sticky::live
