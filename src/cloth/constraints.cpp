#include "cloth/constraints.h"

#include <cmath>

namespace sticky::cloth {

namespace {

// The hot loop. Pointers are restrict-qualified per array; i != j holds for every
// constraint, and one colour holds no particle twice, so consecutive projections are
// independent and overlap in the pipeline.
inline void projectRange(const std::int32_t* __restrict ci, const std::int32_t* __restrict cj,
                         const float* __restrict rest, const float* __restrict k_live,
                         const float* __restrict w, float* __restrict x, int begin, int end,
                         float relaxation) {
  for (int c = begin; c < end; ++c) {
    const int i = ci[c], j = cj[c];
    float* __restrict pi = x + 3 * i;
    float* __restrict pj = x + 3 * j;
    const float dx = pj[0] - pi[0], dy = pj[1] - pi[1], dz = pj[2] - pi[2];
    const float len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const float wi = w[i], wj = w[j];
    const float denom = len * (wi + wj);
    // s = k·(|d| - r) / (|d|·(w_i + w_j)); 0 when both stuck, coincident or torn.
    const float s = denom > 1e-20f ? relaxation * k_live[c] * (len - rest[c]) / denom : 0.0f;
    const float si = s * wi, sj = s * wj;
    pi[0] += si * dx;
    pi[1] += si * dy;
    pi[2] += si * dz;
    pj[0] -= sj * dx;
    pj[1] -= sj * dy;
    pj[2] -= sj * dz;
  }
}

}  // namespace

void projectConstraint(const ClothModel& model, ClothState& state, int c, float relaxation) {
  projectRange(model.ci.data(), model.cj.data(), model.rest.data(), state.k_live.data(),
               state.w.data(), state.x.data(), c, c + 1, relaxation);
}

void solveConstraints(const ClothModel& model, ClothState& state, int iterations, float relaxation) {
  const int m = model.constraints();
  for (int it = 0; it < iterations; ++it)
    projectRange(model.ci.data(), model.cj.data(), model.rest.data(), state.k_live.data(),
                 state.w.data(), state.x.data(), 0, m, relaxation);
}

void applyTethers(const ClothModel& model, ClothState& state) {
  // A torn-off piece must be free to fall: tethers are rest-shape distances and would
  // keep holding it, so they switch off for good once anything has torn.
  if (state.tears > 0) return;
  const int k = static_cast<int>(model.tether_p.size());
  float* x = state.x.data();
  for (int t = 0; t < k; ++t) {
    const int i = model.tether_p[t];
    if (state.w[i] <= 0) continue;  // stuck: the anchor of a finger or pin rules
    const float* a = x + 3 * model.tether_anchor[t];
    float* p = x + 3 * i;
    const float dx = p[0] - a[0], dy = p[1] - a[1], dz = p[2] - a[2];
    const float len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const float L = model.tether_len[t];
    if (len > L && len > 1e-20f) {
      const float s = L / len;
      p[0] = a[0] + dx * s;
      p[1] = a[1] + dy * s;
      p[2] = a[2] + dz * s;
    }
  }
}

}  // namespace sticky::cloth
