// Strain limiting of the stretch constraints (Provot 1995): after the projection
// passes, every stretch constraint longer than (1 + limit) · rest is shortened to that
// length, in passes until none is or the pass cap is reached. The ordinary passes
// leave most constraints within the limit; the few over it (near fingers, in the
// waves a jerk sends through the cloth) get passes of their own, which cost a scan.
#pragma once

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"
#include "cloth/projection_plan.h"

namespace sticky::cloth {

// max_passes passes over the stretch constraints in model order: each longer than
// (1 + limit) · rest is shortened to that length, moving its ends by their weights
// as projectConstraint does (stuck particles do not move); shorter and torn ones are
// left alone. At width 8 or 16 (resolveWidth(width), with a current plan) on the
// plan's planes with the wide kernels, else one at a time: the same result, bit for
// bit, at every width. O(s) per pass; allocates nothing.
void limitStretch(const ClothModel& model, ClothState& state, ProjectionPlan& plan, float limit, int max_passes,
                  int width = 0);

// One pair of that limit on interleaved positions x (3 floats a particle) with inverse
// masses w: if |x_j - x_i| > len_max, both ends move along the line by their weights
// until it is len_max; a pair that is not live (torn) does not move. The same
// operations as kernels::limitRangePlanes, lane for lane (the hierarchy's coarse pairs
// use it too, stretch_hierarchy.h).
void limitPair(float* x, const float* w, int i, int j, float len_max, bool live = true);

}  // namespace sticky::cloth
