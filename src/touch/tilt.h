// Device tilt: pitch from an accelerometer vector, the low-pass filter of thesis
// eq. 3.6 and the deadzone of eq. 3.7.
#pragma once

#include <cmath>

namespace sticky::touch {

struct TiltSettings {
  int axis = 1;         // accelerometer component (0 x, 1 y, 2 z) along the pad's up direction
  double sign = 1.0;    // +1 or -1: which way of tipping is "up"
  double alpha = 0.1;   // eq. 3.6 smoothing factor, (0, 1]; 1 = no filtering
};

// Pitch (radians) of gravity vector a (any unit: g or m/s^2; only the direction
// matters) about the pad's horizontal axis: atan2(a_axis, |other two components|).
// Returns NaN only if all three components are zero.
inline double pitchFromAccel(const TiltSettings& s, double ax, double ay, double az) {
  const double a[3] = {ax, ay, az};
  const int i = s.axis < 0 || s.axis > 2 ? 1 : s.axis;
  const double p = a[(i + 1) % 3], q = a[(i + 2) % 3];
  if (a[i] == 0 && p == 0 && q == 0) return std::nan("");
  return std::atan2(s.sign * a[i], std::hypot(p, q));
}

// Eq. 3.6: g = raw·α + g_last·(1 − α); the first sample initialises the filter.
class TiltFilter {
 public:
  explicit TiltFilter(double alpha = 0.1) : alpha_(alpha) {}
  double update(double raw) {
    value_ = has_ ? raw * alpha_ + value_ * (1.0 - alpha_) : raw;
    has_ = true;
    return value_;
  }
  bool hasValue() const { return has_; }
  double value() const { return value_; }
  void reset() { has_ = false; value_ = 0; }

 private:
  double alpha_;
  double value_ = 0;
  bool has_ = false;
};

// Eq. 3.7: +1 if g > θ, −1 if g < −θ, else 0.
inline int tiltDirection(double g, double theta) { return g > theta ? 1 : (g < -theta ? -1 : 0); }

}  // namespace sticky::touch
