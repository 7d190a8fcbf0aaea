#include "cloth/anchor_tethers.h"

#include <algorithm>
#include <cmath>

#include "cloth/constraints.h"

namespace sticky::cloth {

namespace {

bool hasRest(const ClothModel& model, int i) {
  return 3 * i + 2 < static_cast<int>(model.rest_x.size()) && std::isfinite(model.rest_x[3 * i]);
}

float restDistance2(const ClothModel& model, int a, int b) {
  const float* p = &model.rest_x[3 * a];
  const float* q = &model.rest_x[3 * b];
  const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

void ensureAnchorTetherScratch(AnchorTethers& t, int n_particles) {
  t.n_particles = n_particles;
  t.target.assign(static_cast<size_t>(n_particles) * kMaxTetherAnchors, -1);
  t.length.assign(static_cast<size_t>(n_particles) * kMaxTetherAnchors, 0.0f);
  t.group_slot.reserve(static_cast<size_t>(n_particles));
  t.held.reserve(static_cast<size_t>(n_particles));
  t.held_begin.reserve(static_cast<size_t>(n_particles) + 1);
  t.built_for = 0;
}

void updateAnchorTethers(const ClothModel& model, const ClothState& state, const AnchorSet& anchors,
                         AnchorTethers& t) {
  const int n = model.particles();
  const std::uint64_t sig = heldSetSignature(model, anchors);
  if (sig == t.built_for && t.n_particles == n) return;
  if (t.n_particles != n) ensureAnchorTetherScratch(t, n);  // a world grown without the hook
  t.built_for = sig;
  std::fill(t.target.begin(), t.target.end(), -1);
  // Held particles grouped by anchor slot (few anchors: linear searches).
  t.group_slot.clear();
  for (const StickEntry& e : anchors.entries) {
    bool seen = false;
    for (std::int32_t s : t.group_slot) seen = seen || s == e.slot;
    if (!seen) t.group_slot.push_back(e.slot);
  }
  t.held.clear();
  t.held_begin.clear();
  for (std::int32_t slot : t.group_slot) {
    t.held_begin.push_back(static_cast<std::int32_t>(t.held.size()));
    for (const StickEntry& e : anchors.entries)
      if (e.slot == slot && hasRest(model, e.particle)) t.held.push_back(e.particle);
  }
  t.held_begin.push_back(static_cast<std::int32_t>(t.held.size()));
  const int groups = static_cast<int>(t.group_slot.size());
  if (groups == 0) return;
  for (int p = 0; p < n; ++p) {
    if (model.inv_mass[p] <= 0 || state.n_stuck[p] > 0 || !hasRest(model, p)) continue;
    // The nearest held particle of each group in p's cloth; keep the nearest groups,
    // sorted by distance (insertion into kMaxTetherAnchors slots).
    std::int32_t best_s[kMaxTetherAnchors];
    float best_d2[kMaxTetherAnchors];
    int used = 0;
    for (int g = 0; g < groups; ++g) {
      std::int32_t s_min = -1;
      float d2_min = INFINITY;
      for (int h = t.held_begin[g]; h < t.held_begin[g + 1]; ++h) {
        const int s = t.held[h];
        if (model.cloth_of[s] != model.cloth_of[p]) continue;
        const float d2 = restDistance2(model, p, s);
        if (d2 < d2_min) {
          d2_min = d2;
          s_min = s;
        }
      }
      if (s_min < 0) continue;
      int at = used < kMaxTetherAnchors ? used++ : kMaxTetherAnchors;
      if (at == kMaxTetherAnchors && d2_min >= best_d2[kMaxTetherAnchors - 1]) continue;
      if (at == kMaxTetherAnchors) at = kMaxTetherAnchors - 1;
      while (at > 0 && best_d2[at - 1] > d2_min) {
        best_s[at] = best_s[at - 1];
        best_d2[at] = best_d2[at - 1];
        --at;
      }
      best_s[at] = s_min;
      best_d2[at] = d2_min;
    }
    for (int k = 0; k < used; ++k) {
      t.target[static_cast<size_t>(p) * kMaxTetherAnchors + k] = best_s[k];
      t.length[static_cast<size_t>(p) * kMaxTetherAnchors + k] = std::sqrt(best_d2[k]);
    }
  }
}

void applyAnchorTethers(const ClothModel& model, ClothState& state, const AnchorTethers& t) {
  if (state.tears > 0 || t.n_particles != model.particles() || t.group_slot.empty()) return;
  const int n = model.particles();
  float* x = state.x.data();
  const float* w = state.w.data();
  const std::int32_t* target = t.target.data();
  const float* length = t.length.data();
  for (int p = 0; p < n; ++p) {
    if (w[p] <= 0) continue;  // stuck or fixed: its anchor rules
    float* q = x + 3 * p;
    for (int k = 0; k < kMaxTetherAnchors; ++k) {
      const int s = target[p * kMaxTetherAnchors + k];
      if (s < 0) break;
      pullWithin(q, x + 3 * s, length[p * kMaxTetherAnchors + k]);
    }
  }
}

}  // namespace sticky::cloth
