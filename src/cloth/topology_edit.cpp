#include "cloth/topology_edit.h"

#include <algorithm>
#include <cmath>

#include "cloth/tear.h"

namespace sticky::cloth {

namespace {

// Appends a copy of particle v (position, previous position, cloth, layer, mass);
// every per-particle array of the model and the state grows by one here and only
// here. Returns the copy's index.
int appendParticleCopy(ClothWorld& w, int v) {
  ClothModel& m = w.model;
  ClothState& s = w.state;
  const int p = m.particles();
  m.inv_mass.push_back(m.inv_mass[v]);
  m.movable.push_back(m.movable[v]);
  m.cloth_of.push_back(m.cloth_of[v]);
  m.layer_of.push_back(m.layer_of[v]);
  for (int k = 0; k < 3; ++k) {
    s.x.push_back(s.x[3 * v + k]);
    s.x_prev.push_back(s.x_prev[3 * v + k]);
  }
  s.w.push_back(m.inv_mass[v]);
  s.n_stuck.push_back(0);
  w.cloths[static_cast<size_t>(m.cloth_of[v])].split_particles += 1;
  ensureAnchorScratch(w.anchors, m.particles());
  return p;
}

// Appends a copy of constraint c with end `from` replaced by `to`.
int appendConstraintCopy(ClothWorld& w, int c, int from, int to) {
  ClothModel& m = w.model;
  ClothState& s = w.state;
  m.ci.push_back(m.ci[c] == from ? to : m.ci[c]);
  m.cj.push_back(m.cj[c] == from ? to : m.cj[c]);
  m.rest.push_back(m.rest[c]);
  m.type.push_back(m.type[c]);
  m.stiffness.push_back(m.stiffness[c]);
  m.tear_ratio.push_back(m.tear_ratio[c]);
  m.span_a.push_back(-1);
  m.span_b.push_back(-1);
  s.alive.push_back(s.alive[c]);
  s.k_live.push_back(s.k_live[c]);
  w.tear_scratch.reserve(static_cast<size_t>(m.constraints()));
  return m.constraints() - 1;
}

bool triHas(const ClothModel& m, int t, int p) {
  const std::int32_t* v = &m.tris[3 * static_cast<size_t>(t)];
  return v[0] == p || v[1] == p || v[2] == p;
}

bool share(const ClothModel& m, int a, int b) {
  return m.ci[a] == m.ci[b] || m.ci[a] == m.cj[b] || m.cj[a] == m.ci[b] || m.cj[a] == m.cj[b];
}

}  // namespace

SplitResult splitParticle(ClothWorld& world, int v, const std::array<float, 3>& point,
                          const std::array<float, 3>& n) {
  SplitResult r;
  ClothModel& m = world.model;
  ClothState& s = world.state;
  if (v < 0 || v >= m.particles() || s.n_stuck[v] > 0) return r;
  auto side = [&](const float* q) {  // signed distance to the plane, times |n|
    return (q[0] - point[0]) * n[0] + (q[1] - point[1]) * n[1] + (q[2] - point[2]) * n[2];
  };
  // Triangles at v, and which of them lie on the +n side (B).
  std::vector<int> tri_a, tri_b;
  for (int t = 0; t < m.triangles(); ++t) {
    if (!triHas(m, t, v)) continue;
    float c[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) c[d] += s.x[3 * m.tris[3 * static_cast<size_t>(t) + k] + d] / 3.0f;
    (side(c) > 0 ? tri_b : tri_a).push_back(t);
  }
  if (tri_a.empty() || tri_b.empty()) return r;
  const int vc = appendParticleCopy(world, v);
  r.particle = vc;
  // Mass by triangle count: each side keeps the share of v's mass its triangles had.
  if (m.inv_mass[v] > 0) {
    const float na = static_cast<float>(tri_a.size()), nb = static_cast<float>(tri_b.size());
    const float inv = m.inv_mass[v];
    m.inv_mass[v] = inv * (na + nb) / na;
    m.inv_mass[vc] = inv * (na + nb) / nb;
    s.w[v] = m.inv_mass[v];
    s.w[vc] = m.inv_mass[vc];
  }
  auto heldBy = [&](const std::vector<int>& tris, int k) {
    for (int t : tris)
      if (triHas(m, t, k)) return true;
    return false;
  };
  const int m0 = m.constraints();  // constraints appended below are already placed
  for (int c = 0; c < m0; ++c) {
    if (m.ci[c] != v && m.cj[c] != v) continue;
    const int k = m.ci[c] == v ? m.cj[c] : m.ci[c];
    const bool in_a = heldBy(tri_a, k), in_b = heldBy(tri_b, k);
    // A constraint no triangle holds goes by its midpoint's side: two ends split by
    // the same plane then agree on it (the second shear diagonal of a cell cut
    // along its first diagonal stays on one side).
    const float mid[3] = {(s.x[3 * v] + s.x[3 * k]) / 2, (s.x[3 * v + 1] + s.x[3 * k + 1]) / 2,
                          (s.x[3 * v + 2] + s.x[3 * k + 2]) / 2};
    if (in_a && in_b) {
      const int dup = appendConstraintCopy(world, c, v, vc);
      ++r.duplicated;
      for (int t : tri_b)
        for (int e = 0; e < 3; ++e)
          if (m.tri_edges[3 * static_cast<size_t>(t) + e] == c) m.tri_edges[3 * static_cast<size_t>(t) + e] = dup;
    } else if (in_b || (!in_a && side(mid) > 0)) {
      (m.ci[c] == v ? m.ci[c] : m.cj[c]) = vc;
    }
  }
  for (int t : tri_b)
    for (int e = 0; e < 3; ++e)
      if (m.tris[3 * static_cast<size_t>(t) + e] == v) m.tris[3 * static_cast<size_t>(t) + e] = vc;
  r.moved_tris = static_cast<int>(tri_b.size());
  // Bends across the split: their two spanned stretch constraints no longer meet.
  for (int c = 0; c < m.constraints(); ++c)
    if (s.alive[c] && m.span_a[c] >= 0 && !share(m, m.span_a[c], m.span_b[c])) removeConstraint(s, c);
  s.tears += 1;  // tethers (rest-shape distances) switch off, as for any tear
  return r;
}

int addLinkConstraint(ClothWorld& world, int i, int j, float rest_m, ConstraintType type,
                      float stiffness) {
  ClothModel& m = world.model;
  ClothState& s = world.state;
  m.ci.push_back(i);
  m.cj.push_back(j);
  m.rest.push_back(std::max(0.0f, rest_m));
  m.type.push_back(static_cast<std::uint8_t>(type));
  m.stiffness.push_back(stiffness);
  m.tear_ratio.push_back(0.0f);
  m.span_a.push_back(-1);
  m.span_b.push_back(-1);
  s.alive.push_back(1);
  s.k_live.push_back(stiffness);
  world.tear_scratch.reserve(static_cast<size_t>(m.constraints()));
  return m.constraints() - 1;
}

std::vector<char> boundaryParticles(const ClothWorld& world) {
  const ClothModel& m = world.model;
  std::vector<int> uses(static_cast<size_t>(m.constraints()), 0);
  for (int t = 0; t < m.triangles(); ++t) {
    const std::int32_t* e = &m.tri_edges[3 * static_cast<size_t>(t)];
    if (!world.state.alive[e[0]] || !world.state.alive[e[1]] || !world.state.alive[e[2]]) continue;
    for (int k = 0; k < 3; ++k) uses[static_cast<size_t>(e[k])] += 1;
  }
  std::vector<char> out(static_cast<size_t>(m.particles()), 0);
  for (int c = 0; c < m.constraints(); ++c)
    if (uses[static_cast<size_t>(c)] == 1) out[static_cast<size_t>(m.ci[c])] = out[static_cast<size_t>(m.cj[c])] = 1;
  return out;
}

}  // namespace sticky::cloth
