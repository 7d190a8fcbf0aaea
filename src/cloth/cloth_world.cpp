#include "cloth/cloth_world.h"

#include <cmath>

#include "cloth/integrate.h"

namespace sticky::cloth {

namespace {

bool finite3(const std::array<float, 3>& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

}  // namespace

ClothId addGridCloth(ClothWorld& world, const GridDef& def, double h_s) {
  if (def.cols < 2 || def.rows < 2 || def.cols > 4096 || def.rows > 4096) return {};
  if (!finite3(def.origin) || !finite3(def.edge_u) || !finite3(def.edge_v) || !finite3(def.velocity))
    return {};
  if (!(def.mass_kg > 0) || !std::isfinite(def.mass_kg)) return {};
  if (!std::isfinite(def.wrinkle_amplitude_m) || def.wrinkle_waves < 0 || def.wrinkle_waves > def.cols) return {};
  ClothModel& m = world.model;
  ClothState& s = world.state;
  ClothInfo info;
  info.cols = def.cols;
  info.rows = def.rows;
  info.layer = world.next_layer++;
  info.first_particle = m.particles();
  info.n_particles = def.cols * def.rows;
  info.first_constraint = m.constraints();
  info.first_tri = m.triangles();
  const int cloth_index = static_cast<int>(world.cloths.size());
  const float inv_mass = static_cast<float>(info.n_particles) / def.mass_kg;
  m.rest_x.resize(3 * static_cast<size_t>(info.first_particle), NAN);  // cloths made without one

  for (int r = 0; r < def.rows; ++r)
    for (int c = 0; c < def.cols; ++c) {
      const float fu = static_cast<float>(c) / static_cast<float>(def.cols - 1);
      const float fv = static_cast<float>(r) / static_cast<float>(def.rows - 1);
      const bool fixed = def.fix_all || (def.fix_first_row && r == 0);
      m.inv_mass.push_back(fixed ? 0.0f : inv_mass);
      m.movable.push_back(fixed ? 0.0f : 1.0f);
      m.cloth_of.push_back(cloth_index);
      m.layer_of.push_back(info.layer);
      const float lift = def.wrinkle_amplitude_m *
                         (1.0f - std::cos(2.0f * static_cast<float>(M_PI) * static_cast<float>(def.wrinkle_waves) * fu)) / 2.0f;
      for (int k = 0; k < 3; ++k) {
        float p = def.origin[k] + fu * def.edge_u[k] + fv * def.edge_v[k];
        if (k == 2 && lift != 0.0f) p += lift;
        s.x.push_back(p);
        s.x_prev.push_back(p);
        m.rest_x.push_back(p);
      }
      s.w.push_back(fixed ? 0.0f : inv_mass);
      s.n_stuck.push_back(0);
    }

  auto pid = [&](int r, int c) { return info.first_particle + r * def.cols + c; };
  auto add = [&](int a, int b, ConstraintType t) {
    const float* pa = &s.x[3 * a];
    const float* pb = &s.x[3 * b];
    const float dx = pb[0] - pa[0], dy = pb[1] - pa[1], dz = pb[2] - pa[2];
    m.ci.push_back(a);
    m.cj.push_back(b);
    m.rest.push_back(std::sqrt(dx * dx + dy * dy + dz * dz));
    m.type.push_back(static_cast<std::uint8_t>(t));
    m.stiffness.push_back(def.material.stiffness[static_cast<int>(t)]);
    m.tear_ratio.push_back(def.material.tear_ratio[static_cast<int>(t)]);
    m.span_a.push_back(-1);
    m.span_b.push_back(-1);
    return m.constraints() - 1;
  };
  // Stretch: index tables so bends and triangles can name them.
  std::vector<int> horiz(static_cast<size_t>(def.rows * (def.cols - 1)));
  std::vector<int> vert(static_cast<size_t>((def.rows - 1) * def.cols));
  for (int r = 0; r < def.rows; ++r)
    for (int c = 0; c + 1 < def.cols; ++c)
      horiz[r * (def.cols - 1) + c] = add(pid(r, c), pid(r, c + 1), ConstraintType::Stretch);
  for (int r = 0; r + 1 < def.rows; ++r)
    for (int c = 0; c < def.cols; ++c)
      vert[r * def.cols + c] = add(pid(r, c), pid(r + 1, c), ConstraintType::Stretch);
  std::vector<int> diag(static_cast<size_t>((def.rows - 1) * (def.cols - 1)), -1);
  for (int r = 0; r + 1 < def.rows; ++r)
    for (int c = 0; c + 1 < def.cols; ++c) {
      if (def.shear) {
        diag[r * (def.cols - 1) + c] = add(pid(r, c), pid(r + 1, c + 1), ConstraintType::Shear);
        add(pid(r, c + 1), pid(r + 1, c), ConstraintType::Shear);
      }
    }
  if (def.bend) {
    for (int r = 0; r < def.rows; ++r)
      for (int c = 0; c + 2 < def.cols; ++c) {
        const int b = add(pid(r, c), pid(r, c + 2), ConstraintType::Bend);
        m.span_a[b] = horiz[r * (def.cols - 1) + c];
        m.span_b[b] = horiz[r * (def.cols - 1) + c + 1];
      }
    for (int r = 0; r + 2 < def.rows; ++r)
      for (int c = 0; c < def.cols; ++c) {
        const int b = add(pid(r, c), pid(r + 2, c), ConstraintType::Bend);
        m.span_a[b] = vert[r * def.cols + c];
        m.span_b[b] = vert[(r + 1) * def.cols + c];
      }
  }
  // Triangles: two per cell, split along the (r, c)-(r+1, c+1) diagonal. Each edge
  // names a constraint; without shear the diagonal edge uses the horizontal one.
  for (int r = 0; r + 1 < def.rows; ++r)
    for (int c = 0; c + 1 < def.cols; ++c) {
      const int p00 = pid(r, c), p01 = pid(r, c + 1), p10 = pid(r + 1, c), p11 = pid(r + 1, c + 1);
      const int h0 = horiz[r * (def.cols - 1) + c], h1 = horiz[(r + 1) * (def.cols - 1) + c];
      const int v0 = vert[r * def.cols + c], v1 = vert[r * def.cols + c + 1];
      const int d = diag[r * (def.cols - 1) + c] >= 0 ? diag[r * (def.cols - 1) + c] : h0;
      m.tris.insert(m.tris.end(), {p00, p01, p11});
      m.tri_edges.insert(m.tri_edges.end(), {h0, v1, d});
      m.tris.insert(m.tris.end(), {p00, p11, p10});
      m.tri_edges.insert(m.tri_edges.end(), {d, h1, v0});
    }
  info.n_constraints = m.constraints() - info.first_constraint;
  info.n_tris = m.triangles() - info.first_tri;
  info.colors = colorConstraints(m, info.first_constraint, info.first_tri);
  // Tethers: each free particle to its nearest fixed one (rest distance = straight line
  // in the flat rest shape, which is the geodesic on a grid).
  std::vector<int> fixed;
  for (int i = info.first_particle; i < info.first_particle + info.n_particles; ++i)
    if (m.inv_mass[i] <= 0) fixed.push_back(i);
  if (!fixed.empty())
    for (int i = info.first_particle; i < info.first_particle + info.n_particles; ++i) {
      if (m.inv_mass[i] <= 0) continue;
      int best = fixed[0];
      float best_d2 = INFINITY;
      for (int f : fixed) {
        const float dx = s.x[3 * i] - s.x[3 * f], dy = s.x[3 * i + 1] - s.x[3 * f + 1],
                    dz = s.x[3 * i + 2] - s.x[3 * f + 2];
        const float d2 = dx * dx + dy * dy + dz * dz;
        if (d2 < best_d2) {
          best_d2 = d2;
          best = f;
        }
      }
      m.tether_p.push_back(i);
      m.tether_anchor.push_back(best);
      m.tether_len.push_back(std::sqrt(best_d2));
    }
  for (int c = info.first_constraint; c < m.constraints(); ++c) {
    s.alive.push_back(1);
    s.k_live.push_back(m.stiffness[c]);
  }
  const float lu = std::sqrt(def.edge_u[0] * def.edge_u[0] + def.edge_u[1] * def.edge_u[1] +
                             def.edge_u[2] * def.edge_u[2]);
  const float lv = std::sqrt(def.edge_v[0] * def.edge_v[0] + def.edge_v[1] * def.edge_v[1] +
                             def.edge_v[2] * def.edge_v[2]);
  info.spacing_u_m = lu / static_cast<float>(def.cols - 1);
  info.spacing_v_m = lv / static_cast<float>(def.rows - 1);
  {  // |edge_u x edge_v|: the grid's flat rest shape
    const auto& a = def.edge_u;
    const auto& b = def.edge_v;
    const double cx = double(a[1]) * b[2] - double(a[2]) * b[1], cy = double(a[2]) * b[0] - double(a[0]) * b[2],
                 cz = double(a[0]) * b[1] - double(a[1]) * b[0];
    info.rest_area_m2 = std::sqrt(cx * cx + cy * cy + cz * cz);
  }
  world.cloths.push_back(info);
  world.tear_scratch.reserve(static_cast<size_t>(m.constraints()));
  ensureAnchorScratch(world.anchors, m.particles());
  ensureAnchorTetherScratch(world.anchor_tethers, m.particles());
  ensureHoldPatchScratch(world.hold_patch, m.constraints());
  buildProjectionPlan(m, world.projection);
  world.anchors.entries.reserve(static_cast<size_t>(m.particles()) * 2);
  // Seed the initial velocity. The world's other cloths keep their velocity: seeding
  // only touches this cloth's x_prev, and h_last_s stays the world's substep.
  const double h_keep = s.h_last_s;
  seedVelocity(m, s, info.first_particle, info.n_particles, def.velocity, {0, 0, 0}, h_s);
  if (h_keep > 0) s.h_last_s = h_keep;
  return ClothId{cloth_index};
}

void ensureStretchHierarchy(ClothWorld& world) {
  StretchHierarchy& h = world.stretch_hierarchy;
  const int n = static_cast<int>(world.cloths.size());
  if (h.cloths_built >= n || world.state.tears > 0) return;
  // In the order the cloths were added, so levels appended frame by frame equal those
  // built at once (tested). Meshes have rows = cols = 0: no levels.
  for (int k = h.cloths_built; k < n; ++k) {
    const ClothInfo& c = world.cloths[static_cast<size_t>(k)];
    appendGridToStretchHierarchy(world.model, c.first_particle, c.rows, c.cols, h);
  }
  h.cloths_built = n;
}

}  // namespace sticky::cloth
