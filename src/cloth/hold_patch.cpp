#include "cloth/hold_patch.h"

#include <cmath>
#include <cstring>

#include "cloth/stretch_limit.h"

namespace sticky::cloth {

namespace {

bool hasRest(const ClothModel& model, int i) {
  return 3 * static_cast<size_t>(i) + 2 < model.rest_x.size() && std::isfinite(model.rest_x[3 * static_cast<size_t>(i)]);
}

float restDistance2(const ClothModel& model, int a, int b) {
  const float* p = &model.rest_x[3 * static_cast<size_t>(a)];
  const float* q = &model.rest_x[3 * static_cast<size_t>(b)];
  const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return dx * dx + dy * dy + dz * dz;
}

// Is particle p within r2 (squared rest distance) of a held particle of its cloth?
bool nearHold(const ClothModel& model, const AnchorSet& anchors, int p, float r2) {
  if (!hasRest(model, p)) return false;
  for (const StickEntry& e : anchors.entries)
    if (model.cloth_of[e.particle] == model.cloth_of[p] && hasRest(model, e.particle) &&
        restDistance2(model, p, e.particle) <= r2)
      return true;
  return false;
}

}  // namespace

void ensureHoldPatchScratch(HoldPatch& patch, int n_constraints) {
  patch.constraints.reserve(static_cast<size_t>(n_constraints));
  patch.built_for = 0;
}

void updateHoldPatch(const ClothModel& model, const AnchorSet& anchors, float radius_m, HoldPatch& patch) {
  std::uint64_t sig = heldSetSignature(model, anchors);
  std::uint32_t r_bits = 0;
  static_assert(sizeof(r_bits) == sizeof(radius_m));
  std::memcpy(&r_bits, &radius_m, sizeof(r_bits));
  sig ^= (static_cast<std::uint64_t>(model.constraints()) << 32 | r_bits) * 0x9e3779b97f4a7c15ull;
  if (sig == 0) sig = 1;
  if (sig == patch.built_for) return;
  patch.built_for = sig;
  patch.constraints.clear();
  if (!(radius_m > 0) || anchors.entries.empty()) return;
  const float r2 = radius_m * radius_m;
  for (int c = 0; c < model.constraints(); ++c)
    if (model.type[c] == static_cast<std::uint8_t>(ConstraintType::Stretch) &&
        nearHold(model, anchors, model.ci[c], r2) && nearHold(model, anchors, model.cj[c], r2))
      patch.constraints.push_back(c);
}

void limitHoldPatch(const ClothModel& model, ClothState& state, const HoldPatch& patch, float limit, int passes) {
  if (!(limit > 0) || passes <= 0) return;
  const float grow = 1.0f + limit;
  for (int pass = 0; pass < passes; ++pass)
    for (std::int32_t c : patch.constraints)
      limitPair(state.x.data(), state.w.data(), model.ci[c], model.cj[c], model.rest[c] * grow, state.k_live[c] > 0.0f);
}

}  // namespace sticky::cloth
