// Batch projection kernels, 4 (SSE2), 8 (AVX2) and 16 (AVX-512F) lanes. The wider
// ones are compiled for their instruction set per function (__attribute__((target)))
// and chosen at run time, so the library runs on any x86-64. Built with
// -ffp-contract=off (see CMakeLists.txt): AVX-512F implies FMA, and a fused
// multiply-add would round differently from the scalar loop.
#include "cloth/projection_kernels.h"

#include "cloth/cloth_model.h"
#include "cloth/projection_plan.h"

#include <algorithm>

#if defined(__x86_64__) || defined(__i386__)
#define STICKY_X86 1
#include <immintrin.h>
#endif

namespace sticky::cloth::kernels {

namespace {

// projectRange on planes (kLimit = false), or strain limiting (kLimit = true): the
// length past grow · rest is removed, nothing if shorter, nothing if torn (k = 0).
template <bool kLimit>
inline void rangePlanes(const std::int32_t* __restrict ci, const std::int32_t* __restrict cj,
                        const float* __restrict rest, const float* __restrict k_live,
                        float* __restrict planes, int stride, int begin, int end, float relaxation,
                        float grow, const std::uint8_t* __restrict type) {
  float* __restrict X = planes;
  float* __restrict Y = planes + stride;
  float* __restrict Z = planes + 2 * static_cast<size_t>(stride);
  const float* __restrict W = planes + 3 * static_cast<size_t>(stride);
  for (int c = begin; c < end; ++c) {
    const int i = ci[c], j = cj[c];
    const float dx = X[j] - X[i], dy = Y[j] - Y[i], dz = Z[j] - Z[i];
    const float len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const float wi = W[i], wj = W[j];
    const float denom = len * (wi + wj);
    float s;
    if (kLimit) {
      const float over = len - rest[c] * grow;
      const bool live = k_live[c] > 0.0f && type[c] == static_cast<std::uint8_t>(ConstraintType::Stretch);
      s = denom > 1e-20f && live ? (over > 0.0f ? over : 0.0f) / denom : 0.0f;
    } else {
      s = denom > 1e-20f ? relaxation * k_live[c] * (len - rest[c]) / denom : 0.0f;
    }
    const float si = s * wi, sj = s * wj;
    X[i] += si * dx;
    Y[i] += si * dy;
    Z[i] += si * dz;
    X[j] -= sj * dx;
    Y[j] -= sj * dy;
    Z[j] -= sj * dz;
  }
}

}  // namespace

void projectRangePlanes(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                        float* planes, int stride, int begin, int end, float relaxation) {
  rangePlanes<false>(ci, cj, rest, k_live, planes, stride, begin, end, relaxation, 1.0f, nullptr);
}
void limitRangePlanes(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                      const std::uint8_t* type, float* planes, int stride, int begin, int end, float grow) {
  rangePlanes<true>(ci, cj, rest, k_live, planes, stride, begin, end, 1.0f, grow, type);
}

#if defined(STICKY_X86)
int toPlanes16(const float* x, float* planes, int n, int stride);
int fromPlanes16(const float* planes, float* x, int n, int stride);
#endif

void toPlanes(const float* __restrict x, const float* __restrict w, float* __restrict planes, int n,
              int stride, int wide) {
  int i = 0;
#if defined(STICKY_X86)
  if (wide == 16) i = toPlanes16(x, planes, n, stride);
#else
  (void)wide;
#endif
  for (; i < n; ++i)
    for (int d = 0; d < 3; ++d) planes[static_cast<size_t>(d) * stride + i] = x[3 * i + d];
  std::copy(w, w + n, planes + 3 * static_cast<size_t>(stride));
}

void fromPlanes(const float* __restrict planes, float* __restrict x, int n, int stride, int wide) {
  int i = 0;
#if defined(STICKY_X86)
  if (wide == 16) i = fromPlanes16(planes, x, n, stride);
#else
  (void)wide;
#endif
  for (; i < n; ++i)
    for (int d = 0; d < 3; ++d) x[3 * i + d] = planes[static_cast<size_t>(d) * stride + i];
}

#if defined(STICKY_X86)

int cpuWidestWidth() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return 16;
  if (__builtin_cpu_supports("avx2")) return 8;
  return 4;
}

// Four projections at once, positions gathered lane by lane. The same operations in
// the same order as projectRange, so results are bit-identical (SSE2 has no fused
// multiply-add and its sqrt and division are correctly rounded).
void projectBatch4(const std::int32_t* __restrict ci, const std::int32_t* __restrict cj,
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

// Picks lane l from position g[l] of the 16 floats A|B (g in [0, 16)).
__attribute__((target("avx2"))) inline __m256 pick8(__m256 A, __m256 B, __m256i g) {
  const __m256i hi = _mm256_cmpgt_epi32(g, _mm256_set1_epi32(7));
  return _mm256_blendv_ps(_mm256_permutevar8x32_ps(A, g), _mm256_permutevar8x32_ps(B, g),
                          _mm256_castsi256_ps(hi));
}

// Lane l from position g[l] of the 24 floats A|B|C (g in [0, 24)).
__attribute__((target("avx2"))) inline __m256 pick24(__m256 A, __m256 B, __m256 C, __m256i g) {
  const __m256 ab = pick8(A, B, g);
  const __m256i hi = _mm256_cmpgt_epi32(g, _mm256_set1_epi32(15));
  return _mm256_blendv_ps(ab, _mm256_permutevar8x32_ps(C, g), _mm256_castsi256_ps(hi));
}

// The lanes of one coordinate of a group of eight, read from its windows A|B|C
// (C only for kPlanWindows3).
__attribute__((target("avx2"))) inline void lanes8(int kind, __m256 A, __m256 B, __m256 C, __m256i gi,
                                                   __m256i gj, __m256& vi, __m256& vj) {
  switch (kind) {
    case kPlanWindows3:
      vi = pick24(A, B, C, gi);
      vj = pick24(A, B, C, gj);
      return;
    case kPlanIdentity:
      vi = A;
      vj = B;
      return;
    case kPlanPairs:  // even and odd positions of A|B
      vi = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(A, B, 0x88)), 0xD8));
      vj = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(A, B, 0xDD)), 0xD8));
      return;
    case kPlanPairs2:  // even and odd pairs of positions of A|B
      vi = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(A, B, 0x44)), 0xD8));
      vj = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(A, B, 0xEE)), 0xD8));
      return;
    default:
      vi = pick8(A, B, gi);
      vj = pick8(A, B, gj);
  }
}

// The inverse of lanes8: new lane values ni|nj back into windows A (in: what A held)
// and B (C: see projectPlanned8); positions no lane holds keep their value.
__attribute__((target("avx2"))) inline void windows8(int kind, __m256 ni, __m256 nj, __m256i qa, __m256i qb,
                                                     __m256& A, __m256& B) {
  switch (kind) {
    case kPlanIdentity:
      A = ni;
      B = nj;
      return;
    case kPlanPairs: {
      const __m256 lo = _mm256_unpacklo_ps(ni, nj), hi = _mm256_unpackhi_ps(ni, nj);
      A = _mm256_permute2f128_ps(lo, hi, 0x20);
      B = _mm256_permute2f128_ps(lo, hi, 0x31);
      return;
    }
    case kPlanPairs2: {
      const __m256 lo = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(ni), _mm256_castps_pd(nj)));
      const __m256 hi = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(ni), _mm256_castps_pd(nj)));
      A = _mm256_permute2f128_ps(lo, hi, 0x20);
      B = _mm256_permute2f128_ps(lo, hi, 0x31);
      return;
    }
    case kPlanFull2:
      A = pick8(ni, nj, qa);
      B = pick8(ni, nj, qb);
      return;
    default: {
      const __m256i fifteen = _mm256_set1_epi32(15);
      A = _mm256_blendv_ps(pick8(ni, nj, qa), A, _mm256_castsi256_ps(_mm256_cmpgt_epi32(qa, fifteen)));
      B = _mm256_blendv_ps(pick8(ni, nj, qb), B, _mm256_castsi256_ps(_mm256_cmpgt_epi32(qb, fifteen)));
    }
  }
}

// Puts lanes ni|nj back into window V by its q (0xFF: keep V's value).
__attribute__((target("avx2"))) inline __m256 putBack8(__m256 ni, __m256 nj, __m256i q, __m256 V) {
  return _mm256_blendv_ps(pick8(ni, nj, q), V, _mm256_castsi256_ps(_mm256_cmpgt_epi32(q, _mm256_set1_epi32(15))));
}

// Eight at once on planes, by the plan (up to three windows): the windows loaded
// whole, lanes moved in registers (lanes8), results moved back (windows8, putBack8)
// and the windows stored whole.
template <bool kLimit>
__attribute__((target("avx2"))) void planned8(
    const std::int32_t* __restrict ci, const std::int32_t* __restrict cj, const float* __restrict rest,
    const float* __restrict k_live, float* __restrict planes, int stride, int begin, int end,
    float relaxation, float grow, const std::uint8_t* __restrict type, const std::int32_t* __restrict window,
    const std::uint8_t* __restrict perm, const std::uint8_t* __restrict kinds, int first_group) {
  float* X = planes;
  float* Y = planes + stride;
  float* Z = planes + 2 * static_cast<size_t>(stride);
  const float* W = planes + 3 * static_cast<size_t>(stride);
  const __m256 relax = _mm256_set1_ps(relaxation), tiny = _mm256_set1_ps(1e-20f),
               one = _mm256_set1_ps(1.0f);
  const __m256i seven = _mm256_set1_epi32(7);
  int c = begin, g = first_group;
  for (; c + 8 <= end; c += 8, ++g) {
    const int kind = kinds[g];
    const int a = window[3 * g], b = window[3 * g + 1], e = window[3 * g + 2];
    const std::uint8_t* pm = perm + 40 * static_cast<size_t>(g);
    bool ok = kind != kPlanGeneric;
    const bool special = kind == kPlanIdentity || kind == kPlanPairs || kind == kPlanPairs2;
    __m256i gi = _mm256_setzero_si256(), gj = gi;
    if (ok) {
      __m256i ei, ej;  // the endpoints the plan expects
      if (special) {   // from the kind's pattern; its permutations are not needed
        const __m256i lane = kind == kPlanIdentity ? _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)
                             : kind == kPlanPairs  ? _mm256_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14)
                                                   : _mm256_setr_epi32(0, 1, 4, 5, 8, 9, 12, 13);
        ei = _mm256_add_epi32(_mm256_set1_epi32(a), lane);
        ej = kind == kPlanIdentity ? _mm256_add_epi32(_mm256_set1_epi32(b), lane)
                                   : _mm256_add_epi32(ei, _mm256_set1_epi32(kind == kPlanPairs ? 1 : 2));
      } else {  // window[g / 8] + g % 8
        gi = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pm)));
        gj = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pm + 8)));
        const __m256i wv = _mm256_setr_epi32(a, b, e, e, e, e, e, e);
        ei = _mm256_add_epi32(_mm256_permutevar8x32_epi32(wv, _mm256_srli_epi32(gi, 3)), _mm256_and_si256(gi, seven));
        ej = _mm256_add_epi32(_mm256_permutevar8x32_epi32(wv, _mm256_srli_epi32(gj, 3)), _mm256_and_si256(gj, seven));
      }
      const __m256i same = _mm256_and_si256(
          _mm256_cmpeq_epi32(ei, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ci + c))),
          _mm256_cmpeq_epi32(ej, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cj + c))));
      ok = _mm256_movemask_epi8(same) == -1;
    }
    if (!ok) {
      rangePlanes<kLimit>(ci, cj, rest, k_live, planes, stride, c, c + 8, relaxation, grow, type);
      continue;
    }
    const bool three = kind == kPlanWindows3;
    __m256 xa = _mm256_loadu_ps(X + a), xb = _mm256_loadu_ps(X + b);
    __m256 ya = _mm256_loadu_ps(Y + a), yb = _mm256_loadu_ps(Y + b);
    __m256 za = _mm256_loadu_ps(Z + a), zb = _mm256_loadu_ps(Z + b);
    const __m256 wa = _mm256_loadu_ps(W + a), wb = _mm256_loadu_ps(W + b);
    __m256 xe = xa, ye = ya, ze = za, we = wa;
    if (three) {
      xe = _mm256_loadu_ps(X + e);
      ye = _mm256_loadu_ps(Y + e);
      ze = _mm256_loadu_ps(Z + e);
      we = _mm256_loadu_ps(W + e);
    }
    __m256 xi, yi, zi, wi, xj, yj, zj, wj;
    lanes8(kind, xa, xb, xe, gi, gj, xi, xj);
    lanes8(kind, ya, yb, ye, gi, gj, yi, yj);
    lanes8(kind, za, zb, ze, gi, gj, zi, zj);
    lanes8(kind, wa, wb, we, gi, gj, wi, wj);
    const __m256 dx = _mm256_sub_ps(xj, xi), dy = _mm256_sub_ps(yj, yi), dz = _mm256_sub_ps(zj, zi);
    const __m256 len = _mm256_sqrt_ps(_mm256_add_ps(
        _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz)));
    const __m256 denom = _mm256_mul_ps(len, _mm256_add_ps(wi, wj));
    __m256 num, okl = _mm256_cmp_ps(denom, tiny, _CMP_GT_OQ);
    if (kLimit) {  // max(len - grow · rest, 0), only where alive; as rangePlanes<true>
      const __m256 zero = _mm256_setzero_ps();
      num = _mm256_max_ps(_mm256_sub_ps(len, _mm256_mul_ps(_mm256_loadu_ps(rest + c), _mm256_set1_ps(grow))), zero);
      okl = _mm256_and_ps(okl, _mm256_cmp_ps(_mm256_loadu_ps(k_live + c), zero, _CMP_GT_OQ));
      const __m256i t = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(type + c)));
      okl = _mm256_and_ps(okl, _mm256_castsi256_ps(_mm256_cmpeq_epi32(t, _mm256_setzero_si256())));  // stretch
    } else {
      num = _mm256_mul_ps(_mm256_mul_ps(relax, _mm256_loadu_ps(k_live + c)),
                          _mm256_sub_ps(len, _mm256_loadu_ps(rest + c)));
    }
    // Divide by 1 where the pair is degenerate, then zero those lanes.
    const __m256 s = _mm256_and_ps(okl, _mm256_div_ps(num, _mm256_blendv_ps(one, denom, okl)));
    const __m256 si = _mm256_mul_ps(s, wi), sj = _mm256_mul_ps(s, wj);
    const __m256 nxi = _mm256_add_ps(xi, _mm256_mul_ps(si, dx)), nxj = _mm256_sub_ps(xj, _mm256_mul_ps(sj, dx));
    const __m256 nyi = _mm256_add_ps(yi, _mm256_mul_ps(si, dy)), nyj = _mm256_sub_ps(yj, _mm256_mul_ps(sj, dy));
    const __m256 nzi = _mm256_add_ps(zi, _mm256_mul_ps(si, dz)), nzj = _mm256_sub_ps(zj, _mm256_mul_ps(sj, dz));
    __m256i qa = _mm256_setzero_si256(), qb = qa;
    if (!special) {
      qa = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pm + 16)));
      qb = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pm + 24)));
    }
    if (three) {
      const __m256i qe = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(pm + 32)));
      _mm256_storeu_ps(X + e, putBack8(nxi, nxj, qe, xe));
      _mm256_storeu_ps(Y + e, putBack8(nyi, nyj, qe, ye));
      _mm256_storeu_ps(Z + e, putBack8(nzi, nzj, qe, ze));
    }
    windows8(kind, nxi, nxj, qa, qb, xa, xb);
    windows8(kind, nyi, nyj, qa, qb, ya, yb);
    windows8(kind, nzi, nzj, qa, qb, za, zb);
    _mm256_storeu_ps(X + a, xa);
    _mm256_storeu_ps(Y + a, ya);
    _mm256_storeu_ps(Z + a, za);
    if (b != a) {  // an unused window repeats the used one: store it once
      _mm256_storeu_ps(X + b, xb);
      _mm256_storeu_ps(Y + b, yb);
      _mm256_storeu_ps(Z + b, zb);
    }
  }
  rangePlanes<kLimit>(ci, cj, rest, k_live, planes, stride, c, end, relaxation, grow, type);
}

void projectPlanned8(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                     float* planes, int stride, int begin, int end, float relaxation, const std::int32_t* window,
                     const std::uint8_t* perm, const std::uint8_t* kinds, int first_group) {
  planned8<false>(ci, cj, rest, k_live, planes, stride, begin, end, relaxation, 1.0f, nullptr, window, perm,
                  kinds, first_group);
}
void limitPlanned8(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                   const std::uint8_t* type, float* planes, int stride, int begin, int end, float grow,
                   const std::int32_t* window, const std::uint8_t* perm, const std::uint8_t* kinds, int first_group) {
  planned8<true>(ci, cj, rest, k_live, planes, stride, begin, end, 1.0f, grow, type, window, perm, kinds,
                 first_group);
}

// GCC 12's AVX-512 intrinsics (sqrt, permutes...) pass _mm512_undefined_ps() as the
// unused source, which its -Wmaybe-uninitialized reports at every call once inlined:
// a false positive of the headers, silenced for these functions.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

__attribute__((target("avx512f"))) inline __m512i loadBytes16(const std::uint8_t* p) {
  return _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

// Lane l of the 64 floats of four windows laid end to end at position g[l].
__attribute__((target("avx512f"))) inline __m512 pick64(const __m512 v[4], __m512i g) {
  const __mmask16 hi = _mm512_cmpge_epi32_mask(g, _mm512_set1_epi32(32));
  return _mm512_mask_blend_ps(hi, _mm512_permutex2var_ps(v[0], g, v[1]),
                              _mm512_permutex2var_ps(v[2], g, v[3]));
}

// Sixteen at once on planes, by the plan (four windows; as projectPlanned8).
template <bool kLimit>
__attribute__((target("avx512f"))) void planned16(
    const std::int32_t* __restrict ci, const std::int32_t* __restrict cj, const float* __restrict rest,
    const float* __restrict k_live, float* __restrict planes, int stride, int begin, int end,
    float relaxation, float grow, const std::uint8_t* __restrict type, const std::int32_t* __restrict window,
    const std::uint8_t* __restrict perm, const std::uint8_t* __restrict kinds, int first_group) {
  float* plane[4] = {planes, planes + stride, planes + 2 * static_cast<size_t>(stride),
                     planes + 3 * static_cast<size_t>(stride)};  // x, y, z, w
  const __m512 relax = _mm512_set1_ps(relaxation), tiny = _mm512_set1_ps(1e-20f);
  const __m512i fifteen = _mm512_set1_epi32(15), thirtytwo = _mm512_set1_epi32(32);
  int c = begin, g = first_group;
  for (; c + 16 <= end; c += 16, ++g) {
    const int kind = kinds[g];
    const std::int32_t* win = window + 4 * static_cast<size_t>(g);
    const std::uint8_t* pm = perm + 96 * static_cast<size_t>(g);
    bool ok = kind != kPlanGeneric;
    __m512i gi = _mm512_setzero_si512(), gj = gi;
    if (ok) {
      gi = loadBytes16(pm);
      gj = loadBytes16(pm + 16);
      // The endpoints the plan expects: window[g / 16] + g % 16.
      const __m512i wv = _mm512_zextsi128_si512(_mm_loadu_si128(reinterpret_cast<const __m128i*>(win)));
      const __m512i ei = _mm512_add_epi32(_mm512_permutexvar_epi32(_mm512_srli_epi32(gi, 4), wv),
                                          _mm512_and_si512(gi, fifteen));
      const __m512i ej = _mm512_add_epi32(_mm512_permutexvar_epi32(_mm512_srli_epi32(gj, 4), wv),
                                          _mm512_and_si512(gj, fifteen));
      ok = (_mm512_cmpneq_epi32_mask(ei, _mm512_loadu_si512(ci + c)) |
            _mm512_cmpneq_epi32_mask(ej, _mm512_loadu_si512(cj + c))) == 0;
    }
    if (!ok) {
      rangePlanes<kLimit>(ci, cj, rest, k_live, planes, stride, c, c + 16, relaxation, grow, type);
      continue;
    }
    // Two windows (every kind but kPlanWindows) need only windows 0 and 1.
    const bool two = kind != kPlanWindows;
    __m512 v[4][4];  // [plane][window]
    for (int d = 0; d < 4; ++d)
      for (int k = 0; k < (two ? 2 : 4); ++k) v[d][k] = _mm512_loadu_ps(plane[d] + win[k]);
    __m512 li[4], lj[4];  // lanes of x, y, z, w
    for (int d = 0; d < 4; ++d) {
      if (kind == kPlanIdentity) {
        li[d] = v[d][0];
        lj[d] = v[d][1];
      } else if (two) {
        li[d] = _mm512_permutex2var_ps(v[d][0], gi, v[d][1]);
        lj[d] = _mm512_permutex2var_ps(v[d][0], gj, v[d][1]);
      } else {
        li[d] = pick64(v[d], gi);
        lj[d] = pick64(v[d], gj);
      }
    }
    const __m512 xi = li[0], yi = li[1], zi = li[2], wi = li[3];
    const __m512 xj = lj[0], yj = lj[1], zj = lj[2], wj = lj[3];
    const __m512 dx = _mm512_sub_ps(xj, xi), dy = _mm512_sub_ps(yj, yi), dz = _mm512_sub_ps(zj, zi);
    const __m512 len = _mm512_sqrt_ps(_mm512_add_ps(
        _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz)));
    const __m512 denom = _mm512_mul_ps(len, _mm512_add_ps(wi, wj));
    __m512 num;
    __mmask16 okl = _mm512_cmp_ps_mask(denom, tiny, _CMP_GT_OQ);
    if (kLimit) {  // max(len - grow · rest, 0), only where alive; as rangePlanes<true>
      const __m512 zero = _mm512_setzero_ps();
      num = _mm512_max_ps(_mm512_sub_ps(len, _mm512_mul_ps(_mm512_loadu_ps(rest + c), _mm512_set1_ps(grow))), zero);
      okl = okl & _mm512_cmp_ps_mask(_mm512_loadu_ps(k_live + c), zero, _CMP_GT_OQ) &
            _mm512_cmpeq_epi32_mask(loadBytes16(type + c), _mm512_setzero_si512());  // stretch
    } else {
      num = _mm512_mul_ps(_mm512_mul_ps(relax, _mm512_loadu_ps(k_live + c)),
                          _mm512_sub_ps(len, _mm512_loadu_ps(rest + c)));
    }
    // Lanes with denom <= tiny (or NaN) get s = 0 without dividing.
    const __m512 s = _mm512_maskz_div_ps(okl, num, denom);
    const __m512 si = _mm512_mul_ps(s, wi), sj = _mm512_mul_ps(s, wj);
    const __m512 ni[3] = {_mm512_add_ps(xi, _mm512_mul_ps(si, dx)), _mm512_add_ps(yi, _mm512_mul_ps(si, dy)),
                          _mm512_add_ps(zi, _mm512_mul_ps(si, dz))};
    const __m512 nj[3] = {_mm512_sub_ps(xj, _mm512_mul_ps(sj, dx)), _mm512_sub_ps(yj, _mm512_mul_ps(sj, dy)),
                          _mm512_sub_ps(zj, _mm512_mul_ps(sj, dz))};
    if (kind == kPlanIdentity) {
      for (int d = 0; d < 3; ++d) {
        _mm512_storeu_ps(plane[d] + win[0], ni[d]);
        _mm512_storeu_ps(plane[d] + win[1], nj[d]);
      }
      continue;
    }
    for (int k = 0; k < (two ? 2 : 4); ++k) {
      if (k > 0 && win[k] == win[k - 1]) break;  // unused windows repeat the last used one
      const __m512i q = loadBytes16(pm + 32 + 16 * k);
      const __mmask16 keep = kind == kPlanFull2 || kind == kPlanPairs || kind == kPlanPairs2
                                 ? static_cast<__mmask16>(0)
                                 : _mm512_cmpge_epi32_mask(q, thirtytwo);  // no lane holds it
      for (int d = 0; d < 3; ++d)
        _mm512_storeu_ps(plane[d] + win[k],
                         _mm512_mask_blend_ps(keep, _mm512_permutex2var_ps(ni[d], q, nj[d]), v[d][k]));
    }
  }
  rangePlanes<kLimit>(ci, cj, rest, k_live, planes, stride, c, end, relaxation, grow, type);
}

void projectPlanned16(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                      float* planes, int stride, int begin, int end, float relaxation, const std::int32_t* window,
                      const std::uint8_t* perm, const std::uint8_t* kinds, int first_group) {
  planned16<false>(ci, cj, rest, k_live, planes, stride, begin, end, relaxation, 1.0f, nullptr, window, perm,
                   kinds, first_group);
}
void limitPlanned16(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                    const std::uint8_t* type, float* planes, int stride, int begin, int end, float grow,
                    const std::int32_t* window, const std::uint8_t* perm, const std::uint8_t* kinds,
                    int first_group) {
  planned16<true>(ci, cj, rest, k_live, planes, stride, begin, end, 1.0f, grow, type, window, perm, kinds,
                  first_group);
}

// Index tables of the 16-particle transposes: 48 interleaved floats (3 vectors) <->
// 16 x, 16 y, 16 z; each output takes two two-source permutes.
struct TransposeTables {
  alignas(64) std::int32_t fwd1[3][16], fwd2[3][16];  // plane d from v0|v1, then t|v2
  alignas(64) std::int32_t bwd1[3][16], bwd2[3][16];  // vector k from X|Y, then t|Z
  TransposeTables() {
    for (int d = 0; d < 3; ++d)
      for (int l = 0; l < 16; ++l) {
        const int f = 3 * l + d;
        fwd1[d][l] = f < 32 ? f : 0;
        fwd2[d][l] = f < 32 ? l : 16 + (f - 32);
      }
    for (int k = 0; k < 3; ++k)
      for (int p = 0; p < 16; ++p) {
        const int f = 16 * k + p, l = f / 3, d = f % 3;
        bwd1[k][p] = d == 0 ? l : d == 1 ? 16 + l : 0;
        bwd2[k][p] = d == 2 ? 16 + l : p;
      }
  }
};
const TransposeTables kTranspose;

__attribute__((target("avx512f"))) int toPlanes16(const float* x, float* planes, int n, int stride) {
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m512 v0 = _mm512_loadu_ps(x + 3 * i), v1 = _mm512_loadu_ps(x + 3 * i + 16),
                 v2 = _mm512_loadu_ps(x + 3 * i + 32);
    for (int d = 0; d < 3; ++d) {
      const __m512 t = _mm512_permutex2var_ps(v0, _mm512_load_si512(kTranspose.fwd1[d]), v1);
      _mm512_storeu_ps(planes + static_cast<size_t>(d) * stride + i,
                       _mm512_permutex2var_ps(t, _mm512_load_si512(kTranspose.fwd2[d]), v2));
    }
  }
  return i;
}

__attribute__((target("avx512f"))) int fromPlanes16(const float* planes, float* x, int n, int stride) {
  int i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m512 X = _mm512_loadu_ps(planes + i), Y = _mm512_loadu_ps(planes + stride + i),
                 Z = _mm512_loadu_ps(planes + 2 * static_cast<size_t>(stride) + i);
    for (int k = 0; k < 3; ++k) {
      const __m512 t = _mm512_permutex2var_ps(X, _mm512_load_si512(kTranspose.bwd1[k]), Y);
      _mm512_storeu_ps(x + 3 * i + 16 * k, _mm512_permutex2var_ps(t, _mm512_load_si512(kTranspose.bwd2[k]), Z));
    }
  }
  return i;
}

#pragma GCC diagnostic pop

#else  // not x86: the scalar loops at every width

int cpuWidestWidth() { return 1; }
void projectBatch4(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                   const float* w, float* x, int begin, int end, float relaxation) {
  projectRange(ci, cj, rest, k_live, w, x, begin, end, relaxation);
}
void projectPlanned8(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                     float* planes, int stride, int begin, int end, float relaxation, const std::int32_t*,
                     const std::uint8_t*, const std::uint8_t*, int) {
  projectRangePlanes(ci, cj, rest, k_live, planes, stride, begin, end, relaxation);
}
void projectPlanned16(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                      float* planes, int stride, int begin, int end, float relaxation, const std::int32_t*,
                      const std::uint8_t*, const std::uint8_t*, int) {
  projectRangePlanes(ci, cj, rest, k_live, planes, stride, begin, end, relaxation);
}
void limitPlanned8(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                   const std::uint8_t* type, float* planes, int stride, int begin, int end, float grow,
                   const std::int32_t*, const std::uint8_t*, const std::uint8_t*, int) {
  limitRangePlanes(ci, cj, rest, k_live, type, planes, stride, begin, end, grow);
}
void limitPlanned16(const std::int32_t* ci, const std::int32_t* cj, const float* rest, const float* k_live,
                    const std::uint8_t* type, float* planes, int stride, int begin, int end, float grow,
                    const std::int32_t*, const std::uint8_t*, const std::uint8_t*, int) {
  limitRangePlanes(ci, cj, rest, k_live, type, planes, stride, begin, end, grow);
}

#endif

}  // namespace sticky::cloth::kernels
