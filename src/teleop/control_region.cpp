#include "teleop/control_region.h"

#include <algorithm>
#include <cmath>

#include "touch/tilt.h"

namespace sticky::teleop {

ControlRegion makeControlRegion(const RegionSettings& s) {
  ControlRegion cr;
  cr.region.center = s.center;
  cr.region.half_x = s.half_x_m;
  cr.region.half_y = s.half_y_m;
  if (s.clamp_to_pad) touch::clampToPadAspect(cr.region, s.pad_aspect);
  cr.region.center[2] = std::min(s.z_max_m, std::max(s.z_min_m, cr.region.center[2]));
  return cr;
}

bool inEdgeMargin(const RegionSettings& s, double u, double v) {
  const double m = s.edge_margin;
  return u < m || u > 1.0 - m || v < m || v > 1.0 - m;
}

void updateControlRegion(ControlRegion& cr, const RegionSettings& s,
                         const touch::TouchFrame& frame, double t_s, double dt_s) {
  // Drop tracks of lifted touches; add new ones.
  cr.tracks.erase(std::remove_if(cr.tracks.begin(), cr.tracks.end(),
                                 [&](const EdgeTrack& e) { return !frame.find(e.uid); }),
                  cr.tracks.end());
  for (const touch::Touch& t : frame.touches) {
    auto it = std::find_if(cr.tracks.begin(), cr.tracks.end(),
                           [&](const EdgeTrack& e) { return e.uid == t.uid; });
    if (it == cr.tracks.end()) {
      cr.tracks.push_back(EdgeTrack{});
      it = cr.tracks.end() - 1;
      it->uid = t.uid;
    }
    EdgeTrack& e = *it;
    // Last non-zero velocity: the sender's (du, dv), else the motion since the last frame.
    if (t.du != 0 || t.dv != 0) {
      e.last_du = t.du;
      e.last_dv = t.dv;
    } else if (e.seen && frame.t_s > e.t_s && (t.u != e.u || t.v != e.v)) {
      e.last_du = (t.u - e.u) / (frame.t_s - e.t_s);
      e.last_dv = (t.v - e.v) / (frame.t_s - e.t_s);
    }
    e.u = t.u;
    e.v = t.v;
    e.t_s = frame.t_s;
    e.seen = true;
    if (inEdgeMargin(s, t.u, t.v)) {
      if (e.enter_t_s < 0) e.enter_t_s = t_s;
    } else {
      e.enter_t_s = -1;
    }
  }
  // Edge scroll: the mean direction of every touch dwelling in the margin.
  double dx = 0, dy = 0;
  for (const EdgeTrack& e : cr.tracks) {
    if (e.enter_t_s < 0 || t_s - e.enter_t_s <= s.edge_dwell_s) continue;
    const auto w = touch::padVelocityToWorld(cr.region, e.last_du, e.last_dv);
    const double n = std::hypot(w[0], w[1]);
    if (n > 0) {
      dx += w[0] / n;
      dy += w[1] / n;
    }
  }
  const double n = std::hypot(dx, dy);
  cr.edge_scrolling = n > 1e-12;
  cr.velocity = {0, 0, 0};
  if (cr.edge_scrolling) {
    cr.velocity[0] = s.edge_speed_m_s * dx / n;
    cr.velocity[1] = s.edge_speed_m_s * dy / n;
  }
  // Tilt scroll (eq. 3.7), height clamped between the table and the safe maximum.
  cr.tilt_direction = frame.tilt_rad && std::isfinite(*frame.tilt_rad)
                          ? touch::tiltDirection(s.tilt_sign * *frame.tilt_rad, s.tilt_theta_rad)
                          : 0;
  cr.velocity[2] = s.tilt_speed_m_s * cr.tilt_direction;
  for (int i = 0; i < 3; ++i) cr.region.center[static_cast<size_t>(i)] += cr.velocity[static_cast<size_t>(i)] * dt_s;
  double& z = cr.region.center[2];
  z = std::min(s.z_max_m, std::max(s.z_min_m, z));
}

std::array<double, 3> touchTarget(const ControlRegion& cr, const RegionSettings& s,
                                  const touch::Touch& t) {
  auto p = touch::padToWorld(cr.region, t.u, t.v);
  p[2] += s.target_z_offset_m;
  return p;
}

}  // namespace sticky::teleop
