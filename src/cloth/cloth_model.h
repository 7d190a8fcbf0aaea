// ClothModel: the topology and material of every cloth in a world, as flat arrays
// (structure of arrays). It changes only when a cloth is added (which appends to
// every array and so invalidates any pointer into them); the step reads it const.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace sticky::cloth {

// The three stick-like constraint kinds of thesis §2.3.1 (fig. 2.8).
enum class ConstraintType : std::uint8_t {
  Stretch = 0,  // grid neighbours (one apart along a row or a column)
  Shear = 1,    // the two diagonals of each cell
  Bend = 2,     // two apart along a row or a column
};
constexpr int kConstraintTypes = 3;

// Per-type material of one cloth.
struct ClothMaterial {
  // Fraction of the eq. 2.3-2.6 correction applied per projection, [0, 1];
  // 1 = the thesis's rigid sticks. Bend defaults soft: rigid bend sticks make a cloth
  // that springs open after a fold and will not bunch; 0.1 drapes and folds.
  std::array<float, kConstraintTypes> stiffness{1.0f, 1.0f, 0.1f};
  // A constraint tears (§2.3.5) when its length exceeds tear_ratio · rest length.
  // 0 or below = this type never tears.
  std::array<float, kConstraintTypes> tear_ratio{3.0f, 3.0f, 3.0f};
};

struct ClothModel {
  // ---- particles (n) ----
  std::vector<float> inv_mass;         // (n) 1/kg; 0 = fixed in space, never integrated
  std::vector<float> movable;          // (n) 1 if inv_mass > 0 else 0 (multiplier in integrate)
  std::vector<std::int32_t> cloth_of;  // (n) index of the particle's cloth in the world
  std::vector<std::int32_t> layer_of;  // (n) layer order of that cloth; larger lies on top
  // (3n) rest shape: each particle's position, world frame, metres, when its cloth was
  // made (flat); NaN where the maker gave none. Read by the anchor tethers only.
  std::vector<float> rest_x;

  // ---- constraints (m), stored colour by colour per cloth (see colorConstraints) ----
  std::vector<std::int32_t> ci, cj;    // (m) endpoint particle indices, ci != cj
  std::vector<float> rest;             // (m) rest length, metres (may be 0)
  std::vector<std::uint8_t> type;      // (m) ConstraintType
  std::vector<float> stiffness;        // (m) stiffness of the constraint's type and cloth
  std::vector<float> tear_ratio;       // (m) tear ratio of the constraint's type and cloth
  // Colour batches: constraint index where each batch starts, then the end of the
  // last one. No particle appears twice within a batch (the solver projects four at a
  // time there). Constraints from batch_begin.back() on are not batched.
  std::vector<std::int32_t> batch_begin;
  // (m) for a bend constraint: the two stretch constraints it spans (torn with them);
  // -1 for other types.
  std::vector<std::int32_t> span_a, span_b;

  // ---- triangles for rendering (t) ----
  std::vector<std::int32_t> tris;       // (3t) particle indices, counter-clockwise seen from +z
  std::vector<std::int32_t> tri_edges;  // (3t) constraint index of each edge; a triangle is
                                        // shown while all three are alive

  // ---- tethers (long-range attachments, Kim et al. 2012), used if enabled ----
  // Each free particle of a cloth with fixed particles may be at most tether_len from
  // the nearest fixed particle (rest distance). One-sided: never pushes inwards.
  std::vector<std::int32_t> tether_p;       // (k) the free particle
  std::vector<std::int32_t> tether_anchor;  // (k) its nearest fixed particle
  std::vector<float> tether_len;            // (k) their rest distance, metres

  int particles() const { return static_cast<int>(inv_mass.size()); }
  int constraints() const { return static_cast<int>(ci.size()); }
  int triangles() const { return static_cast<int>(tris.size() / 3); }
};

// Reorders constraints [first, end) so that no two constraints of one colour share a
// particle (greedy colouring, colours in increasing order). Gauss-Seidel over that
// order converges like the natural order but consecutive projections are
// independent, so the CPU overlaps them. Remaps span_a/span_b and tri_edges that point
// into the range, and appends the range's colours to batch_begin (the range must start
// where the batches end). Returns the number of colours used.
int colorConstraints(ClothModel& model, int first, int first_tri);

}  // namespace sticky::cloth
