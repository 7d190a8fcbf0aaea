// Anchors: sticky fingers and pins. Both hold a set of particles at fixed offsets from
// the anchor's position; stuck particles are never moved by a constraint (eq. 2.5-2.6)
// or a collider. Fingers move; pins stay. Users hold AnchorIds (slot + generation),
// never pointers: slots are reused after release and the generation tells a stale id.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cloth/cloth_model.h"
#include "cloth/cloth_state.h"

namespace sticky::cloth {

enum class AnchorKind : std::uint8_t { Finger, Pin };

struct AnchorId {
  std::int32_t slot = -1;
  std::uint32_t generation = 0;
  bool valid() const { return slot >= 0; }
  bool operator==(const AnchorId& o) const { return slot == o.slot && generation == o.generation; }
};

struct Anchor {
  AnchorKind kind = AnchorKind::Finger;
  bool alive = false;
  std::uint32_t generation = 0;
  std::array<float, 3> p{0, 0, 0};        // position now, world frame, metres
  std::array<float, 3> p_start{0, 0, 0};  // position at the start of the frame being stepped
  float radius = 0;                       // capture radius, metres (xy distance)
  int stuck = 0;                          // particles held
};

// One (particle, anchor) hold. A particle held by several anchors goes to the mean
// of their targets.
struct StickEntry {
  std::int32_t particle = 0;
  std::int32_t slot = 0;
  std::array<float, 3> offset{0, 0, 0};  // particle position - anchor position at capture
};

struct AnchorSet {
  std::vector<Anchor> slots;
  std::vector<StickEntry> entries;
  std::vector<float> acc;       // (3n) scratch: summed targets (sized by ensureAnchorScratch)
  std::vector<float> acc_prev;  // (3n) scratch: summed targets one substep earlier
};

// Sizes the scratch arrays for n particles (called when a cloth is added).
void ensureAnchorScratch(AnchorSet& set, int n_particles);

// A new anchor at p_world holding nothing yet.
AnchorId createAnchor(AnchorSet& set, AnchorKind kind, const std::array<float, 3>& p_world,
                      float radius_m);
bool anchorAlive(const AnchorSet& set, AnchorId id);
const Anchor* findAnchor(const AnchorSet& set, AnchorId id);

// Which particles an anchor captures.
enum class StickSelect : std::uint8_t {
  AllLayers,  // every particle within the radius, whatever its cloth (default, fig. 2.5)
  TopOnly,    // only those of the topmost layer among the particles within the radius
};

// The plane an anchor captures in: a particle's offset d from the anchor counts by
// its components (d·u, d·v) along the touch plane's unit axes, so the capture volume
// is a cylinder along the plane's normal. The default (level) is world x and y: the
// thesis's xy distance, by the original code path bit for bit.
struct CaptureFrame {
  std::array<float, 3> u{1, 0, 0};  // world, unit: the touch plane's u axis
  std::array<float, 3> v{0, 1, 0};  // world, unit: its v axis
  bool level = true;                // u, v are world x, y: the xy code path
};

// Sticks every particle whose in-plane distance (xy by default) to the anchor is <=
// its radius (and, for TopOnly, of the topmost layer there). Returns the number stuck.
int stickParticles(const ClothModel& model, ClothState& state, AnchorSet& set, AnchorId id,
                   StickSelect select, const CaptureFrame& frame = {});

// A contact shape in the touch plane: a particle at in-plane offset q from the anchor
// (xy by default; (d·u, d·v) in a CaptureFrame) lies inside when |M·q|² <= 1 (M row-major 2 x 2, 1/m). A disc of radius r is M = I/r; an
// ellipse of semi-axes (a, b) with its a-axis at angle θ from world +x is
// M = diag(1/a, 1/b)·R(-θ).
struct ContactShape {
  std::array<float, 4> m{0, 0, 0, 0};
  bool inside(float dx, float dy) const {
    const float s = m[0] * dx + m[1] * dy, t = m[2] * dx + m[3] * dy;
    return s * s + t * t <= 1.0f;
  }
};
ContactShape ellipseShape(float semi_a_m, float semi_b_m, float angle_rad);

// Sticks every particle inside the shape around the anchor's position at the start of
// the frame being prepared (p_start: where the state's particles saw it) (and, for TopOnly, of the
// topmost layer there) that the anchor does not hold yet; with `release_outside`,
// first lets go of the anchor's particles now outside it (a contact that changes
// shape as the touch's blob does). Returns the number the anchor holds after.
int restickParticles(const ClothModel& model, ClothState& state, AnchorSet& set, AnchorId id,
                     StickSelect select, const ContactShape& shape, bool release_outside,
                     const CaptureFrame& frame = {});

// Moves a finger (takes effect over the next stepped frame, interpolated per substep).
void moveAnchor(AnchorSet& set, AnchorId id, const std::array<float, 3>& p_world);

// Releases an anchor and its particles. They keep the implicit velocity they had while
// following it (the finger's velocity over the last substep). No-op for a stale id.
void releaseAnchor(const ClothModel& model, ClothState& state, AnchorSet& set, AnchorId id);

// Sticky stage: puts every stuck particle at its anchors' target for substep fraction
// a1 of the frame and x_prev at fraction a0, so its implicit velocity is the anchor's.
void applyAnchors(const ClothModel& model, ClothState& state, AnchorSet& set, float a0, float a1);

// End of a stepped frame: p_start = p for every anchor. Returns true if any finger moved.
bool finishAnchorFrame(AnchorSet& set);

// Largest finger displacement over the current frame, metres.
float maxFingerMotion(const AnchorSet& set);

// A hash of what structures built from the held set depend on (anchor tethers, hold
// patches): the particle count, the size of the rest shape (ClothModel::rest_x) and
// every (particle, anchor slot, slot generation) hold. Never 0. O(entries).
std::uint64_t heldSetSignature(const ClothModel& model, const AnchorSet& set);

}  // namespace sticky::cloth
