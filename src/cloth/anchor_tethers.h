// Anchor tethers: long-range attachments (Kim, Chentanez and Müller 2012) to the
// particles fingers and pins hold, which move. Each free particle may be at most its
// rest distance from the nearest held particle of each holding anchor (up to
// kMaxTetherAnchors anchors, the nearest ones), so a cloth held by fingers cannot sag
// beyond its rest shape however few the projection passes; plain Gauss-Seidel needs
// O(side^2) passes for that. One-sided: a tether never pushes a particle inwards.
//
// The tethers are rebuilt when the set of held particles changes (a capture or a
// release): O(n · held) once, then O(n · anchors) per substep. Rest distances are
// straight lines in the rest shape (ClothModel::rest_x), which is the geodesic for
// the flat, convex grid cloths; particles without a rest position get no tethers.
#pragma once

#include <cstdint>
#include <vector>

#include "cloth/anchors.h"
#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::cloth {

constexpr int kMaxTetherAnchors = 4;  // tethers per particle: to its nearest holding anchors

struct AnchorTethers {
  // The held set these tethers were built for (a hash of the anchor entries and
  // slots' generations, the particle count); 0 = not built.
  std::uint64_t built_for = 0;
  int n_particles = 0;                 // particles the arrays are sized for
  // (kMaxTetherAnchors · n): for particle p, slot t in [0, kMaxTetherAnchors): the
  // held particle it is tied to (-1 = none; the used slots come first) and the rest
  // distance, metres.
  std::vector<std::int32_t> target;
  std::vector<float> length;
  // Rebuild scratch (capacity n, so a rebuild allocates nothing unless an anchor set
  // holds more than n entries): the anchors holding particles and what they hold.
  std::vector<std::int32_t> group_slot;  // (groups) distinct anchor slots holding particles
  std::vector<std::int32_t> held;        // (n) held particles ordered by group
  std::vector<std::int32_t> held_begin;  // (groups + 1) start of each group in `held`
};

// Sizes the arrays for n particles (called when a cloth is added; the step then
// allocates nothing unless more than n anchor entries exist).
void ensureAnchorTetherScratch(AnchorTethers& tethers, int n_particles);

// Rebuilds the tethers if the held set changed since they were built. O(entries) to
// check; O(n · held) to rebuild.
void updateAnchorTethers(const ClothModel& model, const ClothState& state, const AnchorSet& anchors,
                         AnchorTethers& tethers);

// Moves every free particle (w > 0) outside one of its tether spheres back onto it,
// tether by tether. Held particles must already be at their anchors' targets
// (applyAnchors). Does nothing once any constraint has torn (state.tears > 0): the
// rest distances no longer hold for a torn cloth. O(n · kMaxTetherAnchors).
void applyAnchorTethers(const ClothModel& model, ClothState& state, const AnchorTethers& tethers);

}  // namespace sticky::cloth
