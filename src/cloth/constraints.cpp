#include "cloth/constraints.h"

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

#if defined(__SSE2__)
// Four projections at once, for a range in which no particle repeats. The same
// operations in the same order as projectRange, so results are bit-identical (SSE2
// has no fused multiply-add and its sqrt and division are correctly rounded).
inline void projectBatch4(const std::int32_t* __restrict ci, const std::int32_t* __restrict cj,
                          const float* __restrict rest, const float* __restrict k_live,
                          const float* __restrict w, float* __restrict x, int begin, int end,
                          float relaxation) {
  const __m128 relax = _mm_set1_ps(relaxation), tiny = _mm_set1_ps(1e-20f), one = _mm_set1_ps(1.0f);
  int c = begin;
  for (; c + 4 <= end; c += 4) {
    float* pi[4] = {x + 3 * ci[c], x + 3 * ci[c + 1], x + 3 * ci[c + 2], x + 3 * ci[c + 3]};
    float* pj[4] = {x + 3 * cj[c], x + 3 * cj[c + 1], x + 3 * cj[c + 2], x + 3 * cj[c + 3]};
    const __m128 xi = _mm_setr_ps(pi[0][0], pi[1][0], pi[2][0], pi[3][0]);
    const __m128 yi = _mm_setr_ps(pi[0][1], pi[1][1], pi[2][1], pi[3][1]);
    const __m128 zi = _mm_setr_ps(pi[0][2], pi[1][2], pi[2][2], pi[3][2]);
    const __m128 xj = _mm_setr_ps(pj[0][0], pj[1][0], pj[2][0], pj[3][0]);
    const __m128 yj = _mm_setr_ps(pj[0][1], pj[1][1], pj[2][1], pj[3][1]);
    const __m128 zj = _mm_setr_ps(pj[0][2], pj[1][2], pj[2][2], pj[3][2]);
    const __m128 wi = _mm_setr_ps(w[ci[c]], w[ci[c + 1]], w[ci[c + 2]], w[ci[c + 3]]);
    const __m128 wj = _mm_setr_ps(w[cj[c]], w[cj[c + 1]], w[cj[c + 2]], w[cj[c + 3]]);
    const __m128 dx = _mm_sub_ps(xj, xi), dy = _mm_sub_ps(yj, yi), dz = _mm_sub_ps(zj, zi);
    const __m128 len = _mm_sqrt_ps(
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
    const __m128 denom = _mm_mul_ps(len, _mm_add_ps(wi, wj));
    const __m128 num = _mm_mul_ps(_mm_mul_ps(relax, _mm_loadu_ps(k_live + c)),
                                  _mm_sub_ps(len, _mm_loadu_ps(rest + c)));
    const __m128 ok = _mm_cmpgt_ps(denom, tiny);
    // Divide by 1 where the pair is degenerate, then zero those lanes.
    const __m128 safe = _mm_or_ps(_mm_and_ps(ok, denom), _mm_andnot_ps(ok, one));
    const __m128 s = _mm_and_ps(ok, _mm_div_ps(num, safe));
    const __m128 si = _mm_mul_ps(s, wi), sj = _mm_mul_ps(s, wj);
    alignas(16) float out[6][4];
    _mm_store_ps(out[0], _mm_add_ps(xi, _mm_mul_ps(si, dx)));
    _mm_store_ps(out[1], _mm_add_ps(yi, _mm_mul_ps(si, dy)));
    _mm_store_ps(out[2], _mm_add_ps(zi, _mm_mul_ps(si, dz)));
    _mm_store_ps(out[3], _mm_sub_ps(xj, _mm_mul_ps(sj, dx)));
    _mm_store_ps(out[4], _mm_sub_ps(yj, _mm_mul_ps(sj, dy)));
    _mm_store_ps(out[5], _mm_sub_ps(zj, _mm_mul_ps(sj, dz)));
    for (int l = 0; l < 4; ++l) {
      pi[l][0] = out[0][l];
      pi[l][1] = out[1][l];
      pi[l][2] = out[2][l];
      pj[l][0] = out[3][l];
      pj[l][1] = out[4][l];
      pj[l][2] = out[5][l];
    }
  }
  projectRange(ci, cj, rest, k_live, w, x, c, end, relaxation);
}
#endif

}  // namespace

void projectConstraint(const ClothModel& model, ClothState& state, int c, float relaxation) {
  projectRange(model.ci.data(), model.cj.data(), model.rest.data(), state.k_live.data(),
               state.w.data(), state.x.data(), c, c + 1, relaxation);
}

void solveConstraints(const ClothModel& model, ClothState& state, int iterations, float relaxation) {
  const int m = model.constraints();
  const std::int32_t* ci = model.ci.data();
  const std::int32_t* cj = model.cj.data();
  const float* rest = model.rest.data();
  const float* k = state.k_live.data();
  const float* w = state.w.data();
  float* x = state.x.data();
  const auto& batch = model.batch_begin;
  const bool batched = batch.size() >= 2 && batch.front() == 0 && batch.back() <= m;
  for (int it = 0; it < iterations; ++it) {
    if (!batched) {
      projectRange(ci, cj, rest, k, w, x, 0, m, relaxation);
      continue;
    }
#if defined(__SSE2__)
    for (size_t b = 0; b + 1 < batch.size(); ++b)
      projectBatch4(ci, cj, rest, k, w, x, batch[b], batch[b + 1], relaxation);
#else
    projectRange(ci, cj, rest, k, w, x, 0, batch.back(), relaxation);
#endif
    projectRange(ci, cj, rest, k, w, x, batch.back(), m, relaxation);  // unbatched rest
  }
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
