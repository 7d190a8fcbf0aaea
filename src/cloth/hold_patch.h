// Hold patches: extra strain-limit passes where fingers and pins hold the cloth. A
// finger holding one particle carries the whole cloth's weight, and every jerk, through
// the few stretch constraints around it; the sweeps of the (hierarchical) strain limit
// leave their largest stretch there (hold-and-jerk at 128 x 128 with coarse levels at a
// quarter of the limit: 13-14% on the links next to the held corners). At the end of
// each substep the stretch constraints within a rest distance of a held particle get
// passes of their own. Local: the stretch they remove goes to the patch's rim, so a
// patch alone (full coarse limit) made the peak worse there (0.19 against 0.12).
//
// The list is rebuilt when the held set changes (heldSetSignature, or a different
// radius or constraint count): O(stretch constraints · held particles) once; the
// passes cost O(patch) each.
#pragma once

#include <cstdint>
#include <vector>

#include "cloth/anchors.h"
#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::cloth {

struct HoldPatch {
  std::uint64_t built_for = 0;  // held-set signature the list is for (mixed with the
                                // constraint count and radius); 0 = not built
  // (k) the stretch constraints with both ends within the radius (rest distance,
  // ClothModel::rest_x) of a held particle of their cloth, in model order.
  std::vector<std::int32_t> constraints;
};

// Reserves room for n_constraints entries (called when a cloth is added, so a rebuild
// allocates nothing).
void ensureHoldPatchScratch(HoldPatch& patch, int n_constraints);

// Rebuilds the list if the held set, the radius or the constraint count changed since
// it was built. Particles without a rest position are in no patch. radius_m <= 0
// gives an empty list.
void updateHoldPatch(const ClothModel& model, const AnchorSet& anchors, float radius_m, HoldPatch& patch);

// `passes` passes over the patch's constraints in list order: each live one longer
// than (1 + limit) · rest is shortened to that (limitPair, stretch_limit.h; stuck and
// fixed particles do not move). Scalar: the same at every simd width. Allocates nothing.
void limitHoldPatch(const ClothModel& model, ClothState& state, const HoldPatch& patch, float limit, int passes);

}  // namespace sticky::cloth
