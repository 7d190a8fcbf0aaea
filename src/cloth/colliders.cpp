#include "cloth/colliders.h"

#include <algorithm>
#include <cmath>

namespace sticky::cloth {

Collider sphereCollider(const std::array<float, 3>& center, float radius_m) {
  Collider c;
  c.kind = ColliderKind::Sphere;
  c.a = center;
  c.radius = radius_m;
  return c;
}

Collider boxCollider(const std::array<float, 3>& center, const std::array<float, 3>& half_m) {
  Collider c;
  c.kind = ColliderKind::Box;
  c.a = center;
  c.half = half_m;
  return c;
}

Collider rotatedBoxCollider(const std::array<float, 3>& center, const std::array<float, 3>& half_m,
                            const std::array<double, 3>& axis, double angle_rad) {
  Collider c = boxCollider(center, half_m);
  const double l = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!(l > 0) || !std::isfinite(l) || !std::isfinite(angle_rad) || angle_rad == 0) return c;
  const double x = axis[0] / l, y = axis[1] / l, z = axis[2] / l;
  const double cs = std::cos(angle_rad), sn = std::sin(angle_rad), t = 1 - cs;
  const double r[9] = {t * x * x + cs,     t * x * y - sn * z, t * x * z + sn * y,
                       t * x * y + sn * z, t * y * y + cs,     t * y * z - sn * x,
                       t * x * z - sn * y, t * y * z + sn * x, t * z * z + cs};
  for (int k = 0; k < 9; ++k) c.rot[static_cast<size_t>(k)] = static_cast<float>(r[k]);
  return c;
}

Collider capsuleCollider(const std::array<float, 3>& a, const std::array<float, 3>& b,
                         float radius_m) {
  Collider c;
  c.kind = ColliderKind::Capsule;
  c.a = a;
  c.b = b;
  c.radius = radius_m;
  return c;
}

Collider pusherCollider(const std::array<float, 3>& bottom_center, float radius_m,
                        const std::array<float, 3>& velocity_m_s, float friction) {
  Collider c;
  c.kind = ColliderKind::Pusher;
  c.a = bottom_center;
  c.radius = radius_m;
  c.velocity = velocity_m_s;
  c.friction = friction;
  return c;
}

namespace {

// Push p out of the ball (centre q, radius r), radially. A point exactly at the centre
// goes up +z. Where the radial exit lies below floor_z (a ball sunk into the floor),
// the point leaves straight up instead, through the upper surface.
bool projectBall(const std::array<float, 3>& q, float r, std::array<float, 3>& p,
                 std::array<float, 3>& n, float floor_z) {
  const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  const float d2 = dx * dx + dy * dy + dz * dz;
  if (!(d2 < r * r)) return false;
  const float d = std::sqrt(d2);
  if (d > 1e-12f) {
    n = {dx / d, dy / d, dz / d};
  } else {
    n = {0, 0, 1};
  }
  if (q[2] + n[2] * r < floor_z) {
    const float up = std::sqrt(std::max(0.0f, r * r - dx * dx - dy * dy));
    n = {dx / r, dy / r, up / r};
    p = {p[0], p[1], q[2] + up};
    return true;
  }
  p = {q[0] + n[0] * r, q[1] + n[1] * r, q[2] + n[2] * r};
  return true;
}

}  // namespace

bool projectOut(const Collider& c, float offset, std::array<float, 3>& p, std::array<float, 3>& n,
                const float* prev, float floor_z) {
  switch (c.kind) {
    case ColliderKind::Sphere:
      return projectBall(c.a, c.radius + offset, p, n, floor_z);
    case ColliderKind::Capsule: {
      const float ux = c.b[0] - c.a[0], uy = c.b[1] - c.a[1], uz = c.b[2] - c.a[2];
      const float uu = ux * ux + uy * uy + uz * uz;
      float t = 0;
      if (uu > 1e-20f)
        t = std::clamp(((p[0] - c.a[0]) * ux + (p[1] - c.a[1]) * uy + (p[2] - c.a[2]) * uz) / uu,
                       0.0f, 1.0f);
      const std::array<float, 3> q{c.a[0] + t * ux, c.a[1] + t * uy, c.a[2] + t * uz};
      return projectBall(q, c.radius + offset, p, n, floor_z);
    }
    case ColliderKind::Pusher: {
      const float dx = p[0] - c.a[0], dy = p[1] - c.a[1];
      // In contact down to half an offset below the pressed height, so a particle the
      // finger has pressed flat stays in contact (and feels its friction).
      if (!(dx * dx + dy * dy < c.radius * c.radius) || !(p[2] > c.a[2] - 1.5f * offset)) return false;
      p[2] = c.a[2] - offset;
      n = {0, 0, -1};
      return true;
    }
    case ColliderKind::Box: {
      static constexpr std::array<float, 9> kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};
      if (c.rot != kIdentity) {
        // In the box's frame: local = R^T (world - centre); solved as an axis-aligned
        // box at the origin with every face open, then turned back.
        const auto& R = c.rot;
        auto toLocal = [&](const float* w, float* l) {
          const float d[3] = {w[0] - c.a[0], w[1] - c.a[1], w[2] - c.a[2]};
          for (int k = 0; k < 3; ++k) l[k] = R[k] * d[0] + R[3 + k] * d[1] + R[6 + k] * d[2];
        };
        Collider local = c;
        local.a = {0, 0, 0};
        local.rot = kIdentity;
        std::array<float, 3> pl{}, nl{};
        float prev_l[3];
        toLocal(p.data(), pl.data());
        if (prev) toLocal(prev, prev_l);
        if (!projectOut(local, offset, pl, nl, prev ? prev_l : nullptr, -INFINITY)) return false;
        for (int k = 0; k < 3; ++k) {
          p[static_cast<size_t>(k)] = c.a[k] + R[3 * k] * pl[0] + R[3 * k + 1] * pl[1] + R[3 * k + 2] * pl[2];
          n[static_cast<size_t>(k)] = R[3 * k] * nl[0] + R[3 * k + 1] * nl[1] + R[3 * k + 2] * nl[2];
        }
        return true;
      }
      // Inside the inflated box? Remember each axis's offset from the centre.
      float d[3], h[3];
      for (int k = 0; k < 3; ++k) {
        h[k] = c.half[k] + offset;
        d[k] = p[k] - c.a[k];
        if (!(std::fabs(d[k]) < h[k])) return false;
      }
      // The bottom face is no way out when it stands on (or below) the floor.
      const bool bottom_blocked = c.a[2] - h[2] <= floor_z;
      auto face = [&](int k, float& sign) {
        sign = d[k] >= 0 ? 1.0f : -1.0f;
        if (k == 2 && sign < 0 && bottom_blocked) sign = 1.0f;
        return h[k] - sign * d[k];  // distance to push along sign·e_k
      };
      int best = -1;
      float best_depth = 0, best_sign = 1;
      if (prev) {
        // Entered from outside (or from the surface): leave by the axis on which prev
        // was farthest out, as long as that face is open.
        float out_most = -1e-6f;
        for (int k = 0; k < 3; ++k) {
          const float outside = std::fabs(prev[k] - c.a[k]) - h[k];
          const bool blocked = k == 2 && prev[k] < c.a[k] && bottom_blocked;
          if (outside >= out_most && !blocked) {
            out_most = outside;
            best = k;
            best_sign = prev[k] - c.a[k] >= 0 ? 1.0f : -1.0f;
          }
        }
      }
      if (best < 0) {
        for (int k = 0; k < 3; ++k) {
          float sign = 1;
          const float depth = face(k, sign);
          if (best < 0 || depth < best_depth) {
            best = k;
            best_depth = depth;
            best_sign = sign;
          }
        }
      }
      n = {0, 0, 0};
      n[best] = best_sign;
      p[best] = c.a[best] + best_sign * h[best];
      return true;
    }
  }
  return false;
}

void collideParticles(const ClothModel& model, ClothState& state,
                      const std::vector<Collider>& colliders, const StepSettings& settings) {
  const int n = model.particles();
  const float offset = std::max(0.0f, settings.surface_offset_m);
  const float mu = std::clamp(settings.friction, 0.0f, 1.0f);
  const float floor_z = settings.floor_z_m + offset;
  const float floor_block = settings.floor ? settings.floor_z_m : -INFINITY;
  float* x = state.x.data();
  const float* xp = state.x_prev.data();
  const float h = static_cast<float>(state.h_last_s);  // this substep (set by integrate)
  for (int i = 0; i < n; ++i) {
    if (state.n_stuck[i] > 0 || model.inv_mass[i] <= 0) continue;
    float* p = x + 3 * i;
    const float* q = xp + 3 * i;
    for (const Collider& c : colliders) {
      std::array<float, 3> pp{p[0], p[1], p[2]}, nn{0, 0, 1};
      if (!projectOut(c, offset, pp, nn, q, floor_block)) continue;
      // Motion over the substep relative to the collider (scene shapes stand still).
      const float vx = pp[0] - q[0] - c.velocity[0] * h, vy = pp[1] - q[1] - c.velocity[1] * h,
                  vz = pp[2] - q[2] - c.velocity[2] * h;
      const float vn = vx * nn[0] + vy * nn[1] + vz * nn[2];
      float mc = std::clamp(c.friction, 0.0f, 1.0f);
      if (c.static_friction > 0) {
        const float depth = (pp[0] - p[0]) * nn[0] + (pp[1] - p[1]) * nn[1] + (pp[2] - p[2]) * nn[2];
        const float tx = vx - vn * nn[0], ty = vy - vn * nn[1], tz = vz - vn * nn[2];
        if (tx * tx + ty * ty + tz * tz <= c.static_friction * c.static_friction * depth * std::fabs(depth)) mc = 1.0f;
      }
      p[0] = pp[0] - mc * (vx - vn * nn[0]);
      p[1] = pp[1] - mc * (vy - vn * nn[1]);
      p[2] = pp[2] - mc * (vz - vn * nn[2]);
    }
    if (settings.floor && p[2] < floor_z) {
      p[2] = floor_z;
      // Friction: remove mu of the tangential (x, y) part of x_new - x_old.
      p[0] -= mu * (p[0] - q[0]);
      p[1] -= mu * (p[1] - q[1]);
      // Lifting a particle that constraints pulled under the floor beneath a shape's
      // edge puts it inside the shape, and the friction pulls x, y back towards x_prev
      // (into a shape that just pushed it out sideways). Push it out once more, along
      // the shape's normal only (no second friction).
      for (const Collider& c : colliders) {
        std::array<float, 3> pp{p[0], p[1], p[2]}, nn{0, 0, 1};
        if (!projectOut(c, offset, pp, nn, q, floor_block)) continue;
        p[0] = pp[0];
        p[1] = pp[1];
        p[2] = std::max(pp[2], floor_z);
      }
    }
  }
}

}  // namespace sticky::cloth
