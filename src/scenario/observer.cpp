#include "scenario/observer.h"

namespace sticky::scenario {

void Observer::record(Observation truth) {
  next_s_ = truth.t_s + 1.0 / s_.rate_hz;
  pending_.push_back(std::move(truth));
}

const Observation& Observer::seen(double t_s) {
  while (!pending_.empty() && pending_.front().t_s + s_.delay_s <= t_s + 1e-9) {
    seen_ = std::move(pending_.front());
    pending_.pop_front();
  }
  return seen_;
}

}  // namespace sticky::scenario
