// Verlet integration (eq. 2.1-2.2) and initial-velocity seeding.
#pragma once

#include <array>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::cloth {

// Eq. 2.1-2.2 with air drag over one substep of h_s seconds:
//   x_new = x + (x - x_old)·(1 - drag·h) + a·h²,  x_old = x.
// If h_s differs from the substep the state was last stepped with, the implicit
// displacement x - x_old is first converted to the new length (exactly, for constant
// acceleration), so a change of substep (a frame-time spike) keeps velocities. Fixed particles (inv_mass 0) do not move.
// Requires h_s > 0.
void integrateVerlet(const ClothModel& model, ClothState& state, const std::array<float, 3>& gravity,
                     float air_drag, double h_s);

// Seeds particles [first, first + count) with velocity v (m/s) for a first substep
// of h_s under constant acceleration a: x_prev = x - v·h + ½·a·h² (then free fall
// under a is exact). Sets state.h_last_s = h_s.
void seedVelocity(const ClothModel& model, ClothState& state, int first, int count,
                  const std::array<float, 3>& v, const std::array<float, 3>& a, double h_s);

}  // namespace sticky::cloth
