// The control region (thesis §3.3.2): the rectangle on the workspace that the pad maps
// onto (touch::Region, padToWorld of DESIGN.md), moved laterally by edge scrolling
// (§3.5.3) and vertically by device tilt (§3.5.4, eq. 3.7).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "touch/region.h"
#include "touch/touch_frame.h"

namespace sticky::teleop {

struct RegionSettings {
  // Initial region: centred over the fingertips of the start pose, at table-top height.
  // Size: the touch screen's active area at 1:1 (thesis §3.3.2: the region's
  // dimensions "match those of the actual touch screen"): the iPad's 19.7 x 14.8 cm.
  std::array<double, 3> center{0.87, -0.33, 0.66};  // world, m
  double half_x_m = 0.0985;      // a, along world x
  double half_y_m = 0.074;       // b, along world y (overridden when clamp_to_pad)
  bool clamp_to_pad = true;      // b / a = pad height / width (DESIGN.md default)
  double pad_aspect = 4.0 / 3.0; // pad width / height (iPad landscape)
  double target_z_offset_m = 0.0;  // fingertip targets this far above the region plane

  // Edge scrolling (§3.5.3).
  double edge_margin = 0.03;     // pad units from any edge
  double edge_dwell_s = 0.5;     // a touch must stay in the margin longer than this
  double edge_speed_m_s = 0.10;  // fixed scroll speed along the finger's last velocity

  // Tilt scrolling (§3.5.4): frames carry the filtered pitch g (eq. 3.6).
  double tilt_theta_rad = 0.15;  // deadzone: |g| <= theta does not move
  double tilt_speed_m_s = 0.05;  // v_s
  double tilt_sign = 1.0;        // +1: g > theta moves the region up (+z)
  double z_min_m = 0.66;         // table top: the region never goes below it
  double z_max_m = 0.90;         // safe maximum height
};

// Per-touch edge-scroll bookkeeping.
struct EdgeTrack {
  std::int64_t uid = 0;
  double enter_t_s = -1;        // when it entered the margin, -1 = not in the margin
  double last_du = 0, last_dv = 0;  // last non-zero pad velocity (pad units / s)
  double u = 0, v = 0, t_s = 0;     // last seen position and frame time
  bool seen = false;
};

struct ControlRegion {
  touch::Region region;
  std::vector<EdgeTrack> tracks;      // one per live touch
  std::array<double, 3> velocity{0, 0, 0};  // current scroll velocity, world m/s
  bool edge_scrolling = false;
  int tilt_direction = 0;             // -1, 0, +1 (eq. 3.7)
};

ControlRegion makeControlRegion(const RegionSettings& s);

// Stage 2 of the control step: updates edge tracks from the latest frame and moves the
// region by its scroll velocity over dt_s. t_s is the control time (dwell is measured
// against it, so a finger resting in the margin scrolls even when no new frame comes).
void updateControlRegion(ControlRegion& cr, const RegionSettings& s,
                         const touch::TouchFrame& frame, double t_s, double dt_s);

// Stage 3: a touch's fingertip target in the world.
std::array<double, 3> touchTarget(const ControlRegion& cr, const RegionSettings& s,
                                  const touch::Touch& t);

bool inEdgeMargin(const RegionSettings& s, double u, double v);

}  // namespace sticky::teleop
