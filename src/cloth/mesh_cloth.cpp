#include "cloth/mesh_cloth.h"

#include <cmath>
#include <map>
#include <utility>

namespace sticky::cloth {

ClothId addMeshCloth(ClothWorld& world, const MeshDef& def) {
  const int nv = static_cast<int>(def.vertices.size());
  if (def.triangles.empty() || nv < 3 || !(def.mass_kg > 0) || !std::isfinite(def.mass_kg) || !std::isfinite(def.z_m))
    return {};
  for (const auto& v : def.vertices)
    if (!std::isfinite(v[0]) || !std::isfinite(v[1])) return {};
  // Triangle areas (must be > 0) and each vertex's share (a third of its triangles').
  std::vector<double> share(static_cast<size_t>(nv), 0.0);
  double total = 0;
  for (const auto& t : def.triangles) {
    for (int k : t)
      if (k < 0 || k >= nv) return {};
    const auto& a = def.vertices[static_cast<size_t>(t[0])];
    const auto& b = def.vertices[static_cast<size_t>(t[1])];
    const auto& c = def.vertices[static_cast<size_t>(t[2])];
    const double area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    if (!(area > 0)) return {};
    for (int k : t) share[static_cast<size_t>(k)] += area / 3;
    total += area;
  }
  for (double s : share)
    if (!(s > 0)) return {};  // a vertex in no triangle
  ClothModel& m = world.model;
  ClothState& s = world.state;
  ClothInfo info;
  info.layer = world.next_layer++;
  info.first_particle = m.particles();
  info.n_particles = nv;
  info.first_constraint = m.constraints();
  info.first_tri = m.triangles();
  info.rest_area_m2 = total;
  const int cloth = static_cast<int>(world.cloths.size());
  for (int i = 0; i < nv; ++i) {
    const float inv = static_cast<float>(total / (share[static_cast<size_t>(i)] * def.mass_kg));
    m.inv_mass.push_back(inv);
    m.movable.push_back(1.0f);
    m.cloth_of.push_back(cloth);
    m.layer_of.push_back(info.layer);
    const float p[3] = {static_cast<float>(def.vertices[static_cast<size_t>(i)][0]),
                        static_cast<float>(def.vertices[static_cast<size_t>(i)][1]), def.z_m};
    for (float q : p) s.x.push_back(q), s.x_prev.push_back(q);
    s.w.push_back(inv);
    s.n_stuck.push_back(0);
  }
  const int p0 = info.first_particle;
  auto add = [&](int a, int b, ConstraintType type) {
    const float* pa = &s.x[3 * static_cast<size_t>(a)];
    const float* pb = &s.x[3 * static_cast<size_t>(b)];
    m.ci.push_back(a);
    m.cj.push_back(b);
    m.rest.push_back(std::sqrt((pb[0] - pa[0]) * (pb[0] - pa[0]) + (pb[1] - pa[1]) * (pb[1] - pa[1]) +
                               (pb[2] - pa[2]) * (pb[2] - pa[2])));
    m.type.push_back(static_cast<std::uint8_t>(type));
    m.stiffness.push_back(def.material.stiffness[static_cast<size_t>(type)]);
    m.tear_ratio.push_back(def.material.tear_ratio[static_cast<size_t>(type)]);
    m.span_a.push_back(-1);
    m.span_b.push_back(-1);
    return m.constraints() - 1;
  };
  // Stretch: one per edge. edge (lo, hi) -> constraint, and the vertex opposite it
  // in each of its (at most two) triangles.
  std::map<std::pair<int, int>, int> edge;
  std::map<std::pair<int, int>, std::vector<int>> opposite;
  for (const auto& t : def.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)], o = t[static_cast<size_t>((k + 2) % 3)];
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      if (!edge.count(key)) edge[key] = add(p0 + key.first, p0 + key.second, ConstraintType::Stretch);
      opposite[key].push_back(o);
    }
  // Bend across each shared edge (a, b): between the opposite vertices c and d; it
  // spans the stretch edges c-a and a-d (a path through the shared edge's end), so it
  // goes when they tear or no longer meet.
  for (const auto& [key, opp] : opposite) {
    if (opp.size() != 2) continue;
    const int a = key.first, c = opp[0], d = opp[1];
    const auto e1 = edge.find({std::min(c, a), std::max(c, a)});
    const auto e2 = edge.find({std::min(a, d), std::max(a, d)});
    if (e1 == edge.end() || e2 == edge.end()) continue;
    const int bend = add(p0 + c, p0 + d, ConstraintType::Bend);
    m.span_a[static_cast<size_t>(bend)] = e1->second;
    m.span_b[static_cast<size_t>(bend)] = e2->second;
  }
  for (const auto& t : def.triangles) {
    for (int k = 0; k < 3; ++k) m.tris.push_back(p0 + t[static_cast<size_t>(k)]);
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)];
      m.tri_edges.push_back(edge[{std::min(a, b), std::max(a, b)}]);
    }
  }
  info.n_constraints = m.constraints() - info.first_constraint;
  info.n_tris = m.triangles() - info.first_tri;
  info.colors = colorConstraints(m, info.first_constraint, info.first_tri);
  for (int c = info.first_constraint; c < m.constraints(); ++c) {
    s.alive.push_back(1);
    s.k_live.push_back(m.stiffness[static_cast<size_t>(c)]);
  }
  double mean_edge = 0;
  for (const auto& [key, c] : edge) mean_edge += m.rest[static_cast<size_t>(c)];
  info.spacing_u_m = info.spacing_v_m = static_cast<float>(mean_edge / static_cast<double>(edge.size()));
  world.cloths.push_back(info);
  world.tear_scratch.reserve(static_cast<size_t>(m.constraints()));
  ensureAnchorScratch(world.anchors, m.particles());
  world.anchors.entries.reserve(static_cast<size_t>(m.particles()) * 2);
  return ClothId{cloth};
}

}  // namespace sticky::cloth
