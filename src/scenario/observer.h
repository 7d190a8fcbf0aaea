// What the watching operator sees: object poses and fingertip positions, sampled at a
// person's rate and delivered with a person's delay (TaskDef::observe). The runner
// records the true state when a sample is due; the operator reads the latest sample
// whose delay has passed. Nothing else of the simulation reaches the operator.
#pragma once

#include <array>
#include <deque>
#include <map>
#include <string>

#include "scenario/scenario_def.h"

namespace sticky::scenario {

struct SeenPose {
  double x = 0, y = 0, z = 0;  // world, m (the body's origin)
  double yaw = 0;              // about world z, rad
};

struct Observation {
  double t_s = -1;                            // when the scene looked like this; -1: nothing seen yet
  std::map<std::string, SeenPose> objects;    // by object name
  std::array<std::array<double, 3>, 5> tips{};  // fingertip sites, thumb..little, world m
};

class Observer {
 public:
  explicit Observer(const ObserveSettings& s) : s_(s) {}
  // True when the scene at time t should be recorded (one sample per 1/rate_hz).
  bool due(double t_s) const { return t_s + 1e-9 >= next_s_; }
  // Records the true state at its time (call when due()).
  void record(Observation truth);
  // The latest observation seen by time t_s (recorded at least delay_s earlier).
  const Observation& seen(double t_s);

 private:
  ObserveSettings s_;
  double next_s_ = 0;
  std::deque<Observation> pending_;  // recorded, not yet seen; oldest first
  Observation seen_;
};

}  // namespace sticky::scenario
