#include "scenario/criteria_eval.h"

#include <algorithm>
#include <cmath>

namespace sticky::scenario {

CriteriaEval::CriteriaEval(const std::vector<Criterion>& criteria)
    : criteria_(criteria), value_(criteria.size()) {}

void CriteriaEval::sample(double t, const MeasureFn& measure) {
  constexpr double kEps = 1e-9;  // sample times are k·dt: compare with a tolerance
  for (size_t i = 0; i < criteria_.size(); ++i) {
    const Criterion& c = criteria_[i];
    if (c.at_s) {
      if (!value_[i] && t >= *c.at_s - kEps) value_[i] = measure(c);
    } else if (c.during_s) {
      if (t < (*c.during_s)[0] - kEps || t > (*c.during_s)[1] + kEps) continue;
      const double v = measure(c);
      if (!value_[i] || std::isnan(v)) value_[i] = v;
      else value_[i] = c.min ? std::min(*value_[i], v) : std::max(*value_[i], v);
    }
  }
}

std::vector<CriterionResult> CriteriaEval::finish(const MeasureFn& measure) const {
  std::vector<CriterionResult> out;
  for (size_t i = 0; i < criteria_.size(); ++i) {
    const Criterion& c = criteria_[i];
    // A window or time the run never reached counts as not met (NaN fails).
    const double v = value_[i] ? *value_[i] : (c.at_s || c.during_s ? std::nan("") : measure(c));
    out.push_back(judge(c, v));
  }
  return out;
}

}  // namespace sticky::scenario
