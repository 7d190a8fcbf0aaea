// What the scripted and the watching operator share on the pad: how far a move may go
// before it crosses a line drawn h pad units inside the pad's edges, and the touch
// frame of their fingers.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "touch/touch_frame.h"

namespace sticky::scenario {

// The largest fraction k in [0, 1] for which a + k (b - a) stays inside the pad's
// square [h, 1 - h]^2 on every axis b leaves it by (a point already past a line may
// stay where it is but goes no further out).
inline double fractionInside(const std::array<double, 2>& a, const std::array<double, 2>& b, double h) {
  double k = 1;
  for (size_t i = 0; i < 2; ++i) {
    const double d = b[i] - a[i];
    if (b[i] > 1 - h && d > 0) k = std::min(k, (std::max(1 - h, a[i]) - a[i]) / d);
    if (b[i] < h && d < 0) k = std::min(k, (std::min(h, a[i]) - a[i]) / d);
  }
  return std::max(k, 0.0);
}

inline bool insideBy(const std::array<double, 2>& p, double m) {
  return p[0] >= m && p[0] <= 1 - m && p[1] >= m && p[1] <= 1 - m;
}

// One operator finger on the pad: its touch identity, position and velocity.
struct PadFinger {
  std::int64_t uid = 0;
  std::int32_t id = 0;
  double u = 0, v = 0, du = 0, dv = 0;
};

// The touch frame at t of these fingers (source "script"), sorted by uid, with the tilt.
inline touch::TouchFrame operatorFrame(double t, const std::vector<PadFinger>& fingers, std::optional<double> tilt) {
  touch::TouchFrame f;
  f.t_s = t;
  for (const PadFinger& p : fingers) {
    touch::Touch touch;
    touch.uid = p.uid;
    touch.id = p.id;
    touch.source = "script";
    touch.u = p.u;
    touch.v = p.v;
    touch.du = p.du;
    touch.dv = p.dv;
    f.touches.push_back(touch);
  }
  std::sort(f.touches.begin(), f.touches.end(),
            [](const touch::Touch& a, const touch::Touch& b) { return a.uid < b.uid; });
  f.tilt_rad = tilt;
  return f;
}

}  // namespace sticky::scenario
