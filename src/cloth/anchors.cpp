#include "cloth/anchors.h"

#include <algorithm>
#include <cmath>

namespace sticky::cloth {

namespace {

bool finite3(const std::array<float, 3>& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

void updateWeight(const ClothModel& model, ClothState& state, int i) {
  state.w[i] = state.n_stuck[i] > 0 ? 0.0f : model.inv_mass[i];
}

// Particle i joins the anchor in `slot`, at its offset from base (the anchor's
// position the state refers to).
void holdParticle(const ClothModel& model, ClothState& state, AnchorSet& set, int slot, int i,
                  const std::array<float, 3>& base) {
  StickEntry e;
  e.particle = i;
  e.slot = slot;
  for (int k = 0; k < 3; ++k) e.offset[k] = state.x[3 * i + k] - base[k];
  set.entries.push_back(e);
  if (state.n_stuck[i] < 0xFFFF) state.n_stuck[i] += 1;
  updateWeight(model, state, i);
}

// Component along unit axis e of particle i's offset from p.
float inPlane(const std::array<float, 3>& e, const ClothState& state, int i, const std::array<float, 3>& p) {
  return (state.x[3 * i] - p[0]) * e[0] + (state.x[3 * i + 1] - p[1]) * e[1] + (state.x[3 * i + 2] - p[2]) * e[2];
}

}  // namespace

void ensureAnchorScratch(AnchorSet& set, int n_particles) {
  set.acc.assign(static_cast<size_t>(n_particles) * 3, 0.0f);
  set.acc_prev.assign(static_cast<size_t>(n_particles) * 3, 0.0f);
}

AnchorId createAnchor(AnchorSet& set, AnchorKind kind, const std::array<float, 3>& p_world,
                      float radius_m) {
  int slot = -1;
  for (size_t s = 0; s < set.slots.size(); ++s)
    if (!set.slots[s].alive) {
      slot = static_cast<int>(s);
      break;
    }
  if (slot < 0) {
    slot = static_cast<int>(set.slots.size());
    set.slots.emplace_back();
  }
  Anchor& a = set.slots[slot];
  a.kind = kind;
  a.alive = true;
  a.generation += 1;
  a.p = finite3(p_world) ? p_world : std::array<float, 3>{0, 0, 0};
  a.p_start = a.p;
  a.radius = std::isfinite(radius_m) && radius_m > 0 ? radius_m : 0.0f;
  a.stuck = 0;
  return AnchorId{slot, a.generation};
}

bool anchorAlive(const AnchorSet& set, AnchorId id) {
  return id.slot >= 0 && id.slot < static_cast<int>(set.slots.size()) &&
         set.slots[id.slot].alive && set.slots[id.slot].generation == id.generation;
}

const Anchor* findAnchor(const AnchorSet& set, AnchorId id) {
  return anchorAlive(set, id) ? &set.slots[id.slot] : nullptr;
}

int stickParticles(const ClothModel& model, ClothState& state, AnchorSet& set, AnchorId id,
                   StickSelect select, const CaptureFrame& frame) {
  if (!anchorAlive(set, id)) return 0;
  Anchor& a = set.slots[id.slot];
  const float r2 = a.radius * a.radius;
  const int n = model.particles();
  auto within = [&](int i) {
    if (frame.level) {
      const float dx = state.x[3 * i] - a.p[0], dy = state.x[3 * i + 1] - a.p[1];
      return dx * dx + dy * dy <= r2;
    }
    const float s = inPlane(frame.u, state, i, a.p), t = inPlane(frame.v, state, i, a.p);
    return s * s + t * t <= r2;
  };
  int top = -1;
  if (select == StickSelect::TopOnly)
    for (int i = 0; i < n; ++i)
      if (within(i)) top = std::max(top, model.layer_of[i]);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    if (!within(i) || (select == StickSelect::TopOnly && model.layer_of[i] != top)) continue;
    holdParticle(model, state, set, id.slot, i, a.p);
    ++count;
  }
  a.stuck += count;
  return count;
}

ContactShape ellipseShape(float a, float b, float angle) {
  ContactShape s;
  const float c = std::cos(angle), sn = std::sin(angle);
  const float ia = a > 0 ? 1.0f / a : 0.0f, ib = b > 0 ? 1.0f / b : 0.0f;
  s.m = {ia * c, ia * sn, -ib * sn, ib * c};  // rows: the a-axis, the b-axis
  return s;
}

int restickParticles(const ClothModel& model, ClothState& state, AnchorSet& set, AnchorId id,
                     StickSelect select, const ContactShape& shape, bool release_outside,
                     const CaptureFrame& frame) {
  if (!anchorAlive(set, id)) return 0;
  Anchor& a = set.slots[id.slot];
  const int n = model.particles();
  // The state is at the start of the frame being prepared: the anchor is at p_start.
  auto inside = [&](int i) {
    if (frame.level) return shape.inside(state.x[3 * i] - a.p_start[0], state.x[3 * i + 1] - a.p_start[1]);
    return shape.inside(inPlane(frame.u, state, i, a.p_start), inPlane(frame.v, state, i, a.p_start));
  };
  std::vector<char> held(static_cast<size_t>(n), 0);  // outside the step: may allocate
  size_t keep = 0;
  for (size_t e = 0; e < set.entries.size(); ++e) {
    const StickEntry s = set.entries[e];
    if (s.slot == id.slot && release_outside && !inside(s.particle)) {
      if (state.n_stuck[s.particle] > 0) state.n_stuck[s.particle] -= 1;
      updateWeight(model, state, s.particle);
      a.stuck -= 1;
      continue;
    }
    if (s.slot == id.slot) held[static_cast<size_t>(s.particle)] = 1;
    set.entries[keep++] = s;
  }
  set.entries.resize(keep);
  int top = -1;
  if (select == StickSelect::TopOnly)
    for (int i = 0; i < n; ++i)
      if (inside(i)) top = std::max(top, model.layer_of[i]);
  for (int i = 0; i < n; ++i) {
    if (held[static_cast<size_t>(i)] || !inside(i) || (select == StickSelect::TopOnly && model.layer_of[i] != top))
      continue;
    holdParticle(model, state, set, id.slot, i, a.p_start);
    a.stuck += 1;
  }
  return a.stuck;
}

void moveAnchor(AnchorSet& set, AnchorId id, const std::array<float, 3>& p_world) {
  if (!anchorAlive(set, id) || !finite3(p_world)) return;
  set.slots[id.slot].p = p_world;
}

void releaseAnchor(const ClothModel& model, ClothState& state, AnchorSet& set, AnchorId id) {
  if (!anchorAlive(set, id)) return;
  size_t keep = 0;
  for (size_t e = 0; e < set.entries.size(); ++e) {
    const StickEntry& s = set.entries[e];
    if (s.slot == id.slot) {
      if (state.n_stuck[s.particle] > 0) state.n_stuck[s.particle] -= 1;
      updateWeight(model, state, s.particle);
    } else {
      set.entries[keep++] = s;
    }
  }
  set.entries.resize(keep);
  Anchor& a = set.slots[id.slot];
  a.alive = false;
  a.stuck = 0;
}

void applyAnchors(const ClothModel& model, ClothState& state, AnchorSet& set, float a0, float a1) {
  (void)model;
  if (set.entries.empty()) return;
  // Sum targets (one particle may be held by several anchors), then divide.
  for (const StickEntry& s : set.entries) {
    const Anchor& a = set.slots[s.slot];
    for (int k = 0; k < 3; ++k) {
      const float d = a.p[k] - a.p_start[k];
      // At the frame's end the target is exactly p + offset (no rounding from the lerp).
      const float t1 = a1 >= 1.0f ? a.p[k] : a.p_start[k] + a1 * d;
      const float t0 = a0 <= 0.0f ? a.p_start[k] : a.p_start[k] + a0 * d;
      set.acc[3 * s.particle + k] += t1 + s.offset[k];
      set.acc_prev[3 * s.particle + k] += t0 + s.offset[k];
    }
  }
  // Every entry of a particle writes the same mean (the sums are cleared only after).
  for (const StickEntry& s : set.entries) {
    const int i = s.particle;
    const float inv = 1.0f / static_cast<float>(std::max<int>(1, state.n_stuck[i]));
    for (int k = 0; k < 3; ++k) {
      state.x[3 * i + k] = set.acc[3 * i + k] * inv;
      state.x_prev[3 * i + k] = set.acc_prev[3 * i + k] * inv;
    }
  }
  // Clear only what was written.
  for (const StickEntry& s : set.entries)
    for (int k = 0; k < 3; ++k) {
      set.acc[3 * s.particle + k] = 0;
      set.acc_prev[3 * s.particle + k] = 0;
    }
}

bool finishAnchorFrame(AnchorSet& set) {
  bool moved = false;
  for (Anchor& a : set.slots) {
    if (!a.alive) continue;
    if (a.kind == AnchorKind::Finger && a.p != a.p_start) moved = true;
    a.p_start = a.p;
  }
  return moved;
}

float maxFingerMotion(const AnchorSet& set) {
  float m = 0;
  for (const Anchor& a : set.slots) {
    if (!a.alive || a.kind != AnchorKind::Finger) continue;
    const float dx = a.p[0] - a.p_start[0], dy = a.p[1] - a.p_start[1], dz = a.p[2] - a.p_start[2];
    m = std::max(m, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return m;
}

namespace {
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h;
}
}  // namespace

std::uint64_t heldSetSignature(const ClothModel& model, const AnchorSet& set) {
  std::uint64_t h = mix(0x51ed270b27c4f3a1ull, static_cast<std::uint64_t>(model.particles()));
  h = mix(h, model.rest_x.size());
  for (const StickEntry& e : set.entries) {
    h = mix(h, static_cast<std::uint64_t>(e.particle));
    h = mix(h, (static_cast<std::uint64_t>(e.slot) << 32) | set.slots[e.slot].generation);
  }
  return h == 0 ? 1 : h;
}

}  // namespace sticky::cloth
