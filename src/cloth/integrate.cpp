#include "cloth/integrate.h"

#include <algorithm>

namespace sticky::cloth {

void integrateVerlet(const ClothModel& model, ClothState& state, const std::array<float, 3>& gravity,
                     float air_drag, double h_s) {
  const int n = model.particles();
  const float h = static_cast<float>(h_s);
  // Velocity rescale on a change of substep length (exact for the implicit velocity).
  const float scale =
      state.h_last_s > 0 ? static_cast<float>(h_s / state.h_last_s) : 1.0f;
  const float keep = std::clamp(1.0f - air_drag * h, 0.0f, 1.0f) * scale;
  // With x - x_prev = v·h_old - a·h_old²/2 (the exact trajectory), the displacement
  // for the new length is (x - x_prev)·h/h_old + a·h·(h_old - h)/2.
  const float h_old = state.h_last_s > 0 ? static_cast<float>(state.h_last_s) : h;
  const float corr = 0.5f * h * (h_old - h);
  const float ax = gravity[0] * (h * h + corr), ay = gravity[1] * (h * h + corr),
              az = gravity[2] * (h * h + corr);
  float* __restrict x = state.x.data();
  float* __restrict xp = state.x_prev.data();
  const float* __restrict mov = model.movable.data();
  for (int i = 0; i < n; ++i) {
    const float m = mov[i];
    const float x0 = x[3 * i], y0 = x[3 * i + 1], z0 = x[3 * i + 2];
    x[3 * i] = x0 + m * ((x0 - xp[3 * i]) * keep + ax);
    x[3 * i + 1] = y0 + m * ((y0 - xp[3 * i + 1]) * keep + ay);
    x[3 * i + 2] = z0 + m * ((z0 - xp[3 * i + 2]) * keep + az);
    xp[3 * i] = x0;
    xp[3 * i + 1] = y0;
    xp[3 * i + 2] = z0;
  }
  state.h_last_s = h_s;
}

void seedVelocity(const ClothModel& model, ClothState& state, int first, int count,
                  const std::array<float, 3>& v, const std::array<float, 3>& a, double h_s) {
  const float h = static_cast<float>(h_s);
  const int end = std::min(model.particles(), first + count);
  for (int i = std::max(0, first); i < end; ++i)
    for (int k = 0; k < 3; ++k)
      state.x_prev[3 * i + k] = state.x[3 * i + k] - v[k] * h + 0.5f * a[k] * h * h;
  state.h_last_s = h_s;
}

}  // namespace sticky::cloth
