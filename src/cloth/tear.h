// Tearing (§2.3.5): a constraint stretched past its type's threshold is removed.
#pragma once

#include <cstdint>
#include <vector>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::cloth {

// Removes alive constraints with |x_j - x_i| > tear_ratio · rest (tear_ratio > 0,
// rest > 0), the most stretched first, at most max_tears of them; then removes every
// bend constraint whose spanned stretch constraint is gone. `scratch` holds candidates
// (reserved to m by the world, so no allocation). Returns the constraints removed.
int tearOverstretched(const ClothModel& model, ClothState& state, int max_tears,
                      std::vector<std::int32_t>& scratch);

// Removes constraint c (no-op if already gone).
void removeConstraint(ClothState& state, int c);

}  // namespace sticky::cloth
