// The scripted operator: turns a scenario's steps (gesture primitives in world
// coordinates) into touch frames on the pad, sampled at the pad's rate, through the
// same TouchFrame path live touches take. It looks at the scene only through the
// region it is given each sample (world points map to the pad through it).
// Application commands (modes, hot-keys) come out as events in time order with the
// frames, so the application sees them between the right two frames.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario_def.h"
#include "touch/tilt.h"
#include "touch/touch_frame.h"

namespace sticky::scenario {

struct OperatorEvent {
  double t_s = 0;
  std::optional<touch::TouchFrame> frame;  // a new touch state, or
  std::string command;                     // "mode:NAME" or "hotkey:NAME" (with on)
  bool on = true;
};

// Appends frame f as an event unless it holds the same state as the last one sent.
inline void pushIfChanged(std::vector<OperatorEvent>& out, std::optional<touch::TouchFrame>& last, touch::TouchFrame f) {
  if (last && f.sameState(*last)) return;
  last = f;
  const double t = f.t_s;
  out.push_back({t, std::move(f), "", true});
}

// Drags to points beyond the pad in an application whose region scrolls when a touch
// dwells at the pad's edge (teleop, §3.5.3). Such a drag goes straight toward its
// target until the hold line, waits there while the region scrolls along the drag's
// direction, and takes its fingers to their targets once every target lies inside the
// clear line (clear of the application's scroll margin, so the scrolling stops).
// Pad units from the pad's edges; hold < the application's margin < clear.
struct EdgeScrollSettings {
  bool enabled = false;     // off: targets beyond the pad are clamped to its edge
  double hold = 0.01;       // where a drag waits while the region scrolls
  double clear = 0.05;      // targets this far inside every edge end the wait
  double timeout_s = 30.0;  // longest wait (the region may never scroll)
};

// Where an object is now (world xy), for steps that touch or drag relative to one.
using ObjectLocator = std::function<std::optional<std::array<double, 2>>(const std::string&)>;

class ScriptedOperator {
 public:
  ScriptedOperator(const std::vector<Step>& steps, double rate_hz, double tilt_alpha = 0.1,
                   ObjectLocator locate = nullptr, EdgeScrollSettings edge = {});

  // Events of every pad sample at times <= t_s not yet taken, oldest first.
  std::vector<OperatorEvent> advance(double t_s, const touch::Region& region);
  bool done() const { return step_ >= steps_.size(); }
  // Time at which the last step ended (valid once done()).
  double endTime() const { return end_s_; }

 private:
  struct Finger {
    std::int64_t uid = 0;
    std::int32_t id = 0;
    double u = 0, v = 0;    // pad position
    double du = 0, dv = 0;  // pad velocity over the last sample
    double raise_dv = 0;    // pad v added by Raise steps (lift): later moves keep it
  };
  struct Motion {           // the running step's start and end pad positions
    std::map<std::string, std::array<double, 2>> from, to;
    std::map<std::string, std::array<double, 2>> target_world;  // Move: where each goes
    double reach = 1;       // Move: fraction of the way to the targets inside the hold line
    bool scrolling = false; // Move: waiting at the hold line for the region to scroll
    double scroll_t0 = 0;
  };
  void begin(const Step& s, double t, const touch::Region& region, std::vector<OperatorEvent>& out);
  void apply(const Step& s, double frac, const touch::Region& region);
  // Move: the targets' pad points under `region` (unclamped, raised fingers included).
  std::map<std::string, std::array<double, 2>> moveTargets(const touch::Region& region) const;
  // Move past its duration: true while it still waits for the region to scroll.
  bool holdForScroll(double t, const touch::Region& region);
  void press(const std::string& name, double u, double v);
  touch::TouchFrame snapshot(double t) const;

  std::vector<Step> steps_;
  ObjectLocator locate_;
  EdgeScrollSettings edge_;
  double dt_s_;
  size_t step_ = 0;
  bool step_started_ = false;
  double step_t0_ = 0;
  Motion motion_;
  std::map<std::string, Finger> fingers_;
  std::int64_t next_uid_ = 1;
  std::int32_t next_id_ = 1;
  touch::TiltFilter tilt_filter_;
  std::optional<double> tilt_raw_, tilt_from_;
  std::optional<double> tilt_;
  long sample_ = 0;
  double end_s_ = 0;
  std::optional<touch::TouchFrame> last_;
};

}  // namespace sticky::scenario
