// A region: a rectangle in a world plane that the pad maps onto (the cloth's capture
// region, the teleop control region). Centre c (world, metres), half-sizes a along
// the plane's u axis and b along its v axis. By default (the thesis's) the plane is
// z = c.z with u = world x and v = world y.
//
// Beyond the thesis (ch. 4: "a user may want to control cloth along a user-defined
// arbitrary plane ... allowing manipulation of the control plane by interactively
// moving the camera"): the axes may be any orthonormal pair, e.g. the camera's right
// and up vectors (viewPlaneAxes), so the region lies in a tilted plane. While the
// axes are exactly world x and y, every mapping below is the thesis's formula, bit
// for bit (isLevel picks that path).
#pragma once

#include <array>
#include <cmath>

namespace sticky::touch {

using Axis3 = std::array<double, 3>;

struct Region {
  std::array<double, 3> center{0, 0, 0};  // world frame, metres
  double half_x = 0.5;                    // a: half-size along axis_u, metres
  double half_y = 0.375;                  // b: half-size along axis_v, metres
  Axis3 axis_u{1, 0, 0};                  // unit, world: where pad +u (right) points
  Axis3 axis_v{0, 1, 0};                  // unit, world: where pad up (-v, away) points
};

// True when the region lies in the thesis's plane: axes exactly world x and y.
inline bool isLevel(const Region& r) {
  return r.axis_u[0] == 1 && r.axis_u[1] == 0 && r.axis_u[2] == 0 && r.axis_v[0] == 0 && r.axis_v[1] == 1 &&
         r.axis_v[2] == 0;
}

inline Axis3 cross(const Axis3& a, const Axis3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot(const Axis3& a, const Axis3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The plane's unit normal, axis_u x axis_v (+z for the thesis's plane; towards the
// camera for a view plane). Lifting moves along it.
inline Axis3 regionNormal(const Region& r) { return cross(r.axis_u, r.axis_v); }

// Sets the region's axes to u and v made orthonormal (v loses its part along u).
// False, and the axes unchanged, if either is not finite or they are (nearly) parallel.
inline bool setPlaneAxes(Region& r, const Axis3& u, const Axis3& v) {
  const double lu = std::sqrt(dot(u, u));
  if (!(lu > 1e-12) || !std::isfinite(lu)) return false;
  const Axis3 uu{u[0] / lu, u[1] / lu, u[2] / lu};
  const double k = dot(v, uu);
  Axis3 vv{v[0] - k * uu[0], v[1] - k * uu[1], v[2] - k * uu[2]};
  const double lv = std::sqrt(dot(vv, vv));
  if (!(lv > 1e-9 * std::sqrt(dot(v, v))) || !std::isfinite(lv)) return false;
  for (double& x : vv) x /= lv;
  r.axis_u = uu;
  r.axis_v = vv;
  return true;
}

// sin and cos of an angle in degrees, exact at multiples of 90 (so a camera looking
// straight down gives exactly the thesis's axes).
inline void sinCosDeg(double deg, double& s, double& c) {
  double r = std::fmod(deg, 360.0);
  if (r < 0) r += 360.0;
  if (r == 0) s = 0, c = 1;
  else if (r == 90) s = 1, c = 0;
  else if (r == 180) s = 0, c = -1;
  else if (r == 270) s = -1, c = 0;
  else s = std::sin(r * M_PI / 180.0), c = std::cos(r * M_PI / 180.0);
}

// The view plane of a camera given by MuJoCo's free-camera angles (degrees; forward =
// (cos el cos az, cos el sin az, sin el)): u = the camera's right (sin az, -cos az, 0),
// v = its up (-sin el cos az, -sin el sin az, cos el); the normal u x v = -forward
// points at the camera. Looking straight down (el = -90) at az = 90 gives exactly
// u = +x, v = +y: the thesis's plane.
inline void viewPlaneAxes(double azimuth_deg, double elevation_deg, Axis3& u, Axis3& v) {
  double sa, ca, se, ce;
  sinCosDeg(azimuth_deg, sa, ca);
  sinCosDeg(elevation_deg, se, ce);
  u = {sa, -ca, 0};
  v = {-se * ca, -se * sa, ce};
}

// Pad point (u, v) -> world point c + (u - 0.5)·2a·axis_u + (0.5 - v)·2b·axis_v; for
// the thesis's plane c + ((u - 0.5)·2a, (0.5 - v)·2b, 0).
// Up on the pad (smaller v) is away from the operator (+y) on the thesis's plane.
inline std::array<double, 3> padToWorld(const Region& r, double u, double v) {
  if (isLevel(r))
    return {r.center[0] + (u - 0.5) * 2.0 * r.half_x, r.center[1] + (0.5 - v) * 2.0 * r.half_y,
            r.center[2]};
  const double s = (u - 0.5) * 2.0 * r.half_x, t = (0.5 - v) * 2.0 * r.half_y;
  return {r.center[0] + s * r.axis_u[0] + t * r.axis_v[0], r.center[1] + s * r.axis_u[1] + t * r.axis_v[1],
          r.center[2] + s * r.axis_u[2] + t * r.axis_v[2]};
}

// Pad velocity (du, dv) in pad units/s -> world velocity (m/s) in the region plane.
inline std::array<double, 3> padVelocityToWorld(const Region& r, double du, double dv) {
  if (isLevel(r)) return {du * 2.0 * r.half_x, -dv * 2.0 * r.half_y, 0.0};
  const double s = du * 2.0 * r.half_x, t = -dv * 2.0 * r.half_y;
  return {s * r.axis_u[0] + t * r.axis_v[0], s * r.axis_u[1] + t * r.axis_v[1], s * r.axis_u[2] + t * r.axis_v[2]};
}

// World point -> pad point (inverse of padToWorld; z is ignored). On a tilted plane
// the world point (x, y) stands for the plane's point straight above or below it
// (the plane's point with that x and y); on a vertical plane (|normal z| < 1e-6) for
// the plane's point nearest (x, y, c.z).
inline std::array<double, 2> worldToPad(const Region& r, double x, double y) {
  if (isLevel(r))
    return {0.5 + (x - r.center[0]) / (2.0 * r.half_x), 0.5 - (y - r.center[1]) / (2.0 * r.half_y)};
  const double dx = x - r.center[0], dy = y - r.center[1];
  const Axis3& a = r.axis_u;
  const Axis3& b = r.axis_v;
  const double det = a[0] * b[1] - a[1] * b[0];  // the normal's z
  double s, t;
  if (std::fabs(det) >= 1e-6) {
    s = (dx * b[1] - dy * b[0]) / det;
    t = (a[0] * dy - a[1] * dx) / det;
  } else {
    s = dx * a[0] + dy * a[1];
    t = dx * b[0] + dy * b[1];
  }
  return {0.5 + s / (2.0 * r.half_x), 0.5 - t / (2.0 * r.half_y)};
}

// Sets half_y so that half_y / half_x equals the pad's height / width ratio (the
// default clamp of §2.2.5). pad_aspect = pad width / pad height (iPad landscape 4/3).
inline void clampToPadAspect(Region& r, double pad_aspect) {
  if (pad_aspect > 0) r.half_y = r.half_x / pad_aspect;
}

}  // namespace sticky::touch
