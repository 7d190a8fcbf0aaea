// Particle-particle repulsion (thesis ch. 4: "a particle-to-particle repulsion
// scheme ... may suffice ... to drape cloths over a laundry line modeled as a thin
// rope"): self-collision and cloth-cloth collision kept to a minimum distance, the
// cloth's thickness. Particles are binned in a hashed uniform grid of cells
// kRepulsionSearch thicknesses wide (Teschner et al. 2003's hash of the cell's integer
// coordinates), so only a particle's own cell and its 13 neighbours after it are
// searched: O(n) for a cloth that is not crumpled into one cell.
#pragma once

#include <cstdint>
#include <vector>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::cloth {

// Scratch of the hash grid; sized on first use and whenever the particle count
// changes (so a steady world allocates nothing).
struct RepulsionGrid {
  std::vector<std::int32_t> cell;   // (3n) integer cell coordinates of each particle
  std::vector<std::int32_t> start;  // (T + 1) first slot of each hash bucket in `order`
  std::vector<std::int32_t> order;  // (n) particle indices sorted by bucket, ascending within one
  std::vector<std::uint32_t> key;   // (n) bucket of each particle
  std::vector<std::int32_t> pair_i, pair_j;  // candidate pairs (findRepulsionPairs), i < j
};

// Pairs are searched out to this many thicknesses, so that a pair closing in during
// a substep's passes is already listed.
constexpr float kRepulsionSearch = 1.5f;

struct RepulsionReport {
  int pairs = 0;  // pairs closer than the thickness, pushed apart
};

// Lists in `grid` every pair of particles closer than kRepulsionSearch · thickness_m
// (m, >= 1e-4) that are not both held (state.w), in particle order, lower index
// first. Two particles of one cloth closer
// than the thickness at rest (model.rest_x) are not listed: their constraints keep
// them apart (on a grid finer than the thickness, listing them cost 5x, measured at
// 128 x 128).
void findRepulsionPairs(const ClothModel& model, const ClothState& state, float thickness_m, RepulsionGrid& grid);

// One Gauss-Seidel pass over the listed pairs: a pair closer than thickness_m (m, the
// value the pairs were found with) is pushed apart along the line between them to it,
// each end moving by its share of
// the inverse weights state.w (stuck and fixed particles do not move), so momentum is
// conserved. `friction` in [0, 1] removes that fraction of the pair's relative
// tangential motion this substep (x - x_prev), as the floor's friction does. Two
// particles at one point part along +z (the higher index up). Returns pairs pushed.
int projectRepulsionPairs(ClothState& state, float thickness_m, float friction, const RepulsionGrid& grid);

// findRepulsionPairs, then one projectRepulsionPairs pass (the tests' one-call form).
RepulsionReport repelParticles(const ClothModel& model, ClothState& state, float thickness_m, float friction,
                               RepulsionGrid& grid);

}  // namespace sticky::cloth
