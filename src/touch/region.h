// A region: a rectangle in a world plane that the pad maps onto (the cloth's capture
// region, the teleop control region). Centre c (world, metres), half-sizes a along
// world x and b along world y; the plane is z = c.z.
#pragma once

#include <array>

namespace sticky::touch {

struct Region {
  std::array<double, 3> center{0, 0, 0};  // world frame, metres
  double half_x = 0.5;                    // a: half-size along world x, metres
  double half_y = 0.375;                  // b: half-size along world y, metres
};

// Pad point (u, v) -> world point c + ((u - 0.5)·2a, (0.5 - v)·2b, 0).
// Up on the pad (smaller v) is away from the operator (+y).
inline std::array<double, 3> padToWorld(const Region& r, double u, double v) {
  return {r.center[0] + (u - 0.5) * 2.0 * r.half_x, r.center[1] + (0.5 - v) * 2.0 * r.half_y,
          r.center[2]};
}

// Pad velocity (du, dv) in pad units/s -> world velocity (m/s) in the region plane.
inline std::array<double, 3> padVelocityToWorld(const Region& r, double du, double dv) {
  return {du * 2.0 * r.half_x, -dv * 2.0 * r.half_y, 0.0};
}

// World point -> pad point (inverse of padToWorld; z is ignored).
inline std::array<double, 2> worldToPad(const Region& r, double x, double y) {
  return {0.5 + (x - r.center[0]) / (2.0 * r.half_x), 0.5 - (y - r.center[1]) / (2.0 * r.half_y)};
}

// Sets half_y so that half_y / half_x equals the pad's height / width ratio (the
// default clamp of §2.2.5). pad_aspect = pad width / pad height (iPad landscape 4/3).
inline void clampToPadAspect(Region& r, double pad_aspect) {
  if (pad_aspect > 0) r.half_y = r.half_x / pad_aspect;
}

}  // namespace sticky::touch
