// Evaluates a scenario's criteria over a run: at a given time, as the worst value in
// a window, or at the end. The runner calls sample() once per simulation sample.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "scenario/results.h"
#include "scenario/scenario_def.h"

namespace sticky::scenario {

using MeasureFn = std::function<double(const Criterion&)>;

class CriteriaEval {
 public:
  explicit CriteriaEval(const std::vector<Criterion>& criteria);
  // The state at time t: measures the criteria due now (at-time ones once, windowed
  // ones at every sample inside their window).
  void sample(double t_s, const MeasureFn& measure);
  // The end of the run: measures the end-time criteria and judges every one.
  std::vector<CriterionResult> finish(const MeasureFn& measure) const;

 private:
  const std::vector<Criterion>& criteria_;
  std::vector<std::optional<double>> value_;  // per criterion, once known
};

}  // namespace sticky::scenario
