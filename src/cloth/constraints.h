// Iterative constraint satisfaction (§2.3.3-2.3.4, eq. 2.3-2.6).
#pragma once

#include <cmath>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"
#include "cloth/projection_plan.h"

namespace sticky::cloth {

// One projection of constraint c, Gauss-Seidel in place. With d = x_j - x_i and the
// inverse weights w (0 = stuck) it moves
//   x_i += w_i/(w_i+w_j) · k·(|d| - r)·d/|d|,   x_j -= w_j/(w_i+w_j) · k·(|d| - r)·d/|d|
// which, for the uniform masses of a grid, is eq. 2.3-2.4 when both are free (half
// each), eq. 2.5-2.6 when one is stuck (it moves 0, the other the full correction),
// and nothing when both are stuck. Coincident particles (|d| = 0) and dead
// constraints (k = 0) are left alone.
void projectConstraint(const ClothModel& model, ClothState& state, int c, float relaxation);

// `iterations` passes over every constraint in model order (colour order). O(m) each.
// Colour batches are projected `width` lanes at a time: 0 = preferredWidth(), 1 = one
// at a time, 4 (SSE2), 8 (AVX2), 16 (AVX-512F); a width the CPU lacks
// falls back to the widest it has below it, and 8 or 16 need a current `plan`
// (buildProjectionPlan; its scratch holds the positions as planes during the call),
// else 4. Every width gives bit-identical results (same operations in the same
// order, no fused multiply-add), so the width only changes speed. Returns the width
// used. Allocates nothing.
int solveConstraints(const ClothModel& model, ClothState& state, int iterations, float relaxation,
                     int width = 0, ProjectionPlan* plan = nullptr);

// The width used for a request (0 = preferredWidth(); else the widest this CPU runs
// not above it), before any fallback for a missing plan.
int resolveWidth(int requested);

// The widest width this CPU runs: 16, 8, 4 (or 1 off x86).
int widestSupportedWidth();
// The width solveConstraints uses by default: 8 where the CPU has AVX2 (faster than
// 16 on the AMD Zen 4 measured), else the widest.
int preferredWidth();

// One tether: if particle p (xyz, world, m) is farther than len_max from a, moves it
// along the line to a onto the sphere of radius len_max about a; else leaves it.
inline void pullWithin(float* p, const float* a, float len_max) {
  const float dx = p[0] - a[0], dy = p[1] - a[1], dz = p[2] - a[2];
  const float len = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (len > len_max && len > 1e-20f) {
    const float s = len_max / len;
    p[0] = a[0] + dx * s;
    p[1] = a[1] + dy * s;
    p[2] = a[2] + dz * s;
  }
}

// Tether pass: moves every free, unstuck tethered particle back onto the sphere of
// radius tether_len about its anchor when it is outside. O(k). Does nothing once any
// constraint has torn (state.tears > 0): a torn-off piece must be free to fall.
void applyTethers(const ClothModel& model, ClothState& state);

}  // namespace sticky::cloth
