// ClothState: everything the step changes, as flat arrays sized by the model.
// Positions are interleaved xyz per particle (3n floats, like Eigen's Matrix3Xf):
// one cache line serves all three coordinates of a particle in the constraint loop.
#pragma once

#include <cstdint>
#include <vector>

namespace sticky::cloth {

struct ClothState {
  // ---- particles ----
  std::vector<float> x;       // (3n) current positions, world frame, metres
  std::vector<float> x_prev;  // (3n) positions one substep ago (Verlet's implicit velocity)
  std::vector<float> w;       // (n) inverse weight the constraints use: inv_mass, or 0
                              // while stuck (finger or pin): eq. 2.5-2.6 as w = 0
  std::vector<std::uint16_t> n_stuck;  // (n) anchors (fingers and pins) holding the particle
  // ---- constraints ----
  std::vector<std::uint8_t> alive;     // (m) 1 until torn
  std::vector<float> k_live;           // (m) stiffness if alive, else 0 (hot copy for the solver)
  // ---- bookkeeping ----
  double h_last_s = 0;        // substep length x - x_prev refers to; 0 = not yet stepped
  std::int64_t frame = 0;     // frames stepped
  std::int64_t tears = 0;     // constraints torn since creation
};

}  // namespace sticky::cloth
