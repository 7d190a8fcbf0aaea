#include "cloth/tear.h"

#include <algorithm>
#include <cmath>

namespace sticky::cloth {

void removeConstraint(ClothState& state, int c) {
  if (c < 0 || c >= static_cast<int>(state.alive.size()) || !state.alive[c]) return;
  state.alive[c] = 0;
  state.k_live[c] = 0;
  state.tears += 1;
}

int tearOverstretched(const ClothModel& model, ClothState& state, int max_tears,
                      std::vector<std::int32_t>& scratch) {
  if (max_tears <= 0) return 0;
  scratch.clear();
  const int m = model.constraints();
  const float* x = state.x.data();
  auto ratio = [&](int c) {
    const float* a = x + 3 * model.ci[c];
    const float* b = x + 3 * model.cj[c];
    const float dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz) / model.rest[c];
  };
  for (int c = 0; c < m; ++c) {
    if (!state.alive[c] || !(model.tear_ratio[c] > 0) || !(model.rest[c] > 0)) continue;
    if (ratio(c) > model.tear_ratio[c]) scratch.push_back(c);
  }
  if (scratch.empty()) return 0;
  if (static_cast<int>(scratch.size()) > max_tears) {
    // Most stretched (relative to its threshold) first; ties by index (deterministic).
    auto key = [&](int c) { return ratio(c) / model.tear_ratio[c]; };
    std::partial_sort(scratch.begin(), scratch.begin() + max_tears, scratch.end(),
                      [&](int a, int b) {
                        const float ka = key(a), kb = key(b);
                        return ka > kb || (ka == kb && a < b);
                      });
    scratch.resize(static_cast<size_t>(max_tears));
  }
  int removed = 0;
  for (int c : scratch) {
    removeConstraint(state, c);
    ++removed;
  }
  // Bend constraints spanning a torn stretch constraint go with it.
  for (int c = 0; c < m; ++c) {
    if (!state.alive[c] || model.span_a[c] < 0) continue;
    if (!state.alive[model.span_a[c]] || !state.alive[model.span_b[c]]) {
      removeConstraint(state, c);
      ++removed;
    }
  }
  return removed;
}

}  // namespace sticky::cloth
