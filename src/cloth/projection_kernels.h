// Projection kernels of the constraint solver (internal to constraints.cpp): the
// scalar loop and the batch kernels 4, 8 and 16 lanes wide. Every kernel does the
// operations of the scalar loop in its order, and this file and its .cpp are built
// with -ffp-contract=off, so no multiply-add is fused: the widths are bit-identical
// (sqrt and division are correctly rounded in every instruction set used).
#pragma once

#include <cmath>
#include <cstdint>

namespace sticky::cloth::kernels {

// Projects constraints [begin, end) one at a time, Gauss-Seidel in place (eq. 2.3-2.6
// with inverse weights w, 0 = stuck). ci/cj/rest/k_live are (m) arrays indexed by
// constraint, w (n) by particle, x (3n) interleaved xyz positions, world frame, m.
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

// Four at once (SSE2), for a range in which no particle appears twice (one colour
// batch); the rest of the range one at a time.
void projectBatch4(const std::int32_t* ci, const std::int32_t* cj, const float* rest,
                   const float* k_live, const float* w, float* x, int begin, int end,
                   float relaxation);

// ---- on planes (ProjectionPlan: x, y, z, w planes of n floats, `stride` apart) ----

// projectRange on planes: the same operations in the same order.
void projectRangePlanes(const std::int32_t* ci, const std::int32_t* cj, const float* rest,
                        const float* k_live, float* planes, int stride, int begin, int end,
                        float relaxation);

// One colour batch [begin, end) by its plan's groups of W = lanes.width (8: AVX2,
// 16: AVX-512F; call only where the CPU has it), `first_group` the batch's first
// group; generic groups, groups whose endpoints no longer match the plan, and the
// constraints after the last whole group go one at a time.
void projectPlanned8(const std::int32_t* ci, const std::int32_t* cj, const float* rest,
                     const float* k_live, float* planes, int stride, int begin, int end,
                     float relaxation, const std::int32_t* window, const std::uint8_t* perm,
                     const std::uint8_t* kinds, int first_group);
void projectPlanned16(const std::int32_t* ci, const std::int32_t* cj, const float* rest,
                      const float* k_live, float* planes, int stride, int begin, int end,
                      float relaxation, const std::int32_t* window, const std::uint8_t* perm,
                      const std::uint8_t* kinds, int first_group);

// Strain limiting on planes (stretch_limit.h): each stretch constraint (type (m)
// ConstraintType) longer than grow · rest is shortened to that (its full excess,
// whatever its stiffness); shorter, torn (k = 0) and other constraints are left
// alone; the same operations at every width.
void limitRangePlanes(const std::int32_t* ci, const std::int32_t* cj, const float* rest,
                      const float* k_live, const std::uint8_t* type, float* planes, int stride, int begin,
                      int end, float grow);
void limitPlanned8(const std::int32_t* ci, const std::int32_t* cj, const float* rest,
                   const float* k_live, const std::uint8_t* type, float* planes, int stride, int begin,
                   int end, float grow, const std::int32_t* window, const std::uint8_t* perm,
                   const std::uint8_t* kinds, int first_group);
void limitPlanned16(const std::int32_t* ci, const std::int32_t* cj, const float* rest,
                    const float* k_live, const std::uint8_t* type, float* planes, int stride, int begin,
                    int end, float grow, const std::int32_t* window, const std::uint8_t* perm,
                    const std::uint8_t* kinds, int first_group);

// Interleaved positions x (3n) and weights w (n) to planes (4n), and positions back.
// `wide` = 16 uses AVX-512F permutes (only where the CPU has it); else scalar.
void toPlanes(const float* x, const float* w, float* planes, int n, int stride, int wide);
void fromPlanes(const float* planes, float* x, int n, int stride, int wide);

// What this CPU (and its OS) can run: 16 with AVX-512F, 8 with AVX2, else 4 (SSE2 is
// part of x86-64; 1 on other architectures).
int cpuWidestWidth();

}  // namespace sticky::cloth::kernels
