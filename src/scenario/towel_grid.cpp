// Built with -ffp-contract=off (CMakeLists.txt): no multiply-add may be fused, so the
// 4- and 8-lane kernels do the scalar projection's operations and give its bits.
#include "scenario/towel_grid.h"

#include <immintrin.h>

#include <algorithm>
#include <cstdint>

namespace sticky::scenario {

namespace {

enum Kind { kConsecutive = 0, kPairs = 1, kBendPairs = 2 };

// Offset from an op's first slot of lane l's particle i. Consecutive: l. Pairs (row
// stretch, i = c, j = c + 1): the even slots of a window of 2W as shuffle(A, B, 2020)
// leaves them in each 128-bit half: a0 a2 b0 b2 | a4 a6 b4 b6. Bend pairs (i = c,
// j = c + 2): shuffle(A, B, 1010): a0 a1 b0 b1 | a4 a5 b4 b5.
int laneSlot(int kind, int l, int width) {
  if (kind == kConsecutive) return l;
  const int h = l / 4, m = l % 4;
  if (kind == kPairs) return m < 2 ? 4 * h + 2 * m : width + 4 * h + 2 * (m - 2);
  return m < 2 ? 4 * h + m : width + 4 * h + (m - 2);
}

// Slots per window (how far an op's loads reach from its first slot, j included).
int windowSlots(int kind, int dj_in_row, int width) { return kind == kConsecutive ? width + dj_in_row : 2 * width; }

// The projection of kernels::projectRange, lane by lane: d = x_j - x_i,
// s = relaxation k (|d| - r) / (|d| (w_i + w_j)) (0 unless the denominator exceeds
// 1e-20), x_i += s w_i d, x_j -= s w_j d.
#define STICKY_TOWEL_PROJECT(V, add, sub, mul, div, sqrt, gt, and_, set1)                   \
  do {                                                                                        \
    const V dx = sub(xj, xi), dy = sub(yj, yi), dz = sub(zj, zi);                             \
    const V len = sqrt(add(add(mul(dx, dx), mul(dy, dy)), mul(dz, dz)));                      \
    const V denom = mul(len, add(wi, wj));                                                    \
    const V s = and_(gt(denom, set1(1e-20f)), div(mul(mul(relax, kk), sub(len, rr)), denom)); \
    const V si = mul(s, wi), sj = mul(s, wj);                                                 \
    xi = add(xi, mul(si, dx)), yi = add(yi, mul(si, dy)), zi = add(zi, mul(si, dz));          \
    xj = sub(xj, mul(sj, dx)), yj = sub(yj, mul(sj, dy)), zj = sub(zj, mul(sj, dz));          \
  } while (0)

void solve4(TowelGrid& g, float* P, int iterations, float relaxation) {
  const int np = g.plane;
  float* X = P;
  float* Y = P + np;
  float* Z = P + 2 * np;
  const float* Wt = P + 3 * np;
  const __m128 relax = _mm_set1_ps(relaxation);
  for (int it = 0; it < iterations; ++it)
    for (const TowelGrid::Colour& col : g.colours)
      for (int op = col.first_op; op < col.first_op + col.ops; ++op) {
        const int i0 = g.op_i0[static_cast<size_t>(op)];
        const __m128 rr = _mm_loadu_ps(g.rest.data() + 4 * op), kk = _mm_loadu_ps(g.k.data() + 4 * op);
        __m128 xi, yi, zi, wi, xj, yj, zj, wj;
        if (col.kind == kConsecutive) {
          const int j0 = i0 + col.dj;
          xi = _mm_loadu_ps(X + i0), yi = _mm_loadu_ps(Y + i0), zi = _mm_loadu_ps(Z + i0), wi = _mm_loadu_ps(Wt + i0);
          xj = _mm_loadu_ps(X + j0), yj = _mm_loadu_ps(Y + j0), zj = _mm_loadu_ps(Z + j0), wj = _mm_loadu_ps(Wt + j0);
          STICKY_TOWEL_PROJECT(__m128, _mm_add_ps, _mm_sub_ps, _mm_mul_ps, _mm_div_ps, _mm_sqrt_ps, _mm_cmpgt_ps,
                               _mm_and_ps, _mm_set1_ps);
          _mm_storeu_ps(X + i0, xi), _mm_storeu_ps(Y + i0, yi), _mm_storeu_ps(Z + i0, zi);
          _mm_storeu_ps(X + j0, xj), _mm_storeu_ps(Y + j0, yj), _mm_storeu_ps(Z + j0, zj);
          continue;
        }
        // a window of 8 slots: A = slots 0..3, B = 4..7
        const __m128 ax = _mm_loadu_ps(X + i0), bx = _mm_loadu_ps(X + i0 + 4);
        const __m128 ay = _mm_loadu_ps(Y + i0), by = _mm_loadu_ps(Y + i0 + 4);
        const __m128 az = _mm_loadu_ps(Z + i0), bz = _mm_loadu_ps(Z + i0 + 4);
        const __m128 aw = _mm_loadu_ps(Wt + i0), bw = _mm_loadu_ps(Wt + i0 + 4);
        if (col.kind == kPairs) {
          xi = _mm_shuffle_ps(ax, bx, 0x88), xj = _mm_shuffle_ps(ax, bx, 0xDD);
          yi = _mm_shuffle_ps(ay, by, 0x88), yj = _mm_shuffle_ps(ay, by, 0xDD);
          zi = _mm_shuffle_ps(az, bz, 0x88), zj = _mm_shuffle_ps(az, bz, 0xDD);
          wi = _mm_shuffle_ps(aw, bw, 0x88), wj = _mm_shuffle_ps(aw, bw, 0xDD);
        } else {
          xi = _mm_shuffle_ps(ax, bx, 0x44), xj = _mm_shuffle_ps(ax, bx, 0xEE);
          yi = _mm_shuffle_ps(ay, by, 0x44), yj = _mm_shuffle_ps(ay, by, 0xEE);
          zi = _mm_shuffle_ps(az, bz, 0x44), zj = _mm_shuffle_ps(az, bz, 0xEE);
          wi = _mm_shuffle_ps(aw, bw, 0x44), wj = _mm_shuffle_ps(aw, bw, 0xEE);
        }
        STICKY_TOWEL_PROJECT(__m128, _mm_add_ps, _mm_sub_ps, _mm_mul_ps, _mm_div_ps, _mm_sqrt_ps, _mm_cmpgt_ps,
                             _mm_and_ps, _mm_set1_ps);
        if (col.kind == kPairs) {
          _mm_storeu_ps(X + i0, _mm_unpacklo_ps(xi, xj)), _mm_storeu_ps(X + i0 + 4, _mm_unpackhi_ps(xi, xj));
          _mm_storeu_ps(Y + i0, _mm_unpacklo_ps(yi, yj)), _mm_storeu_ps(Y + i0 + 4, _mm_unpackhi_ps(yi, yj));
          _mm_storeu_ps(Z + i0, _mm_unpacklo_ps(zi, zj)), _mm_storeu_ps(Z + i0 + 4, _mm_unpackhi_ps(zi, zj));
        } else {
          _mm_storeu_ps(X + i0, _mm_shuffle_ps(xi, xj, 0x44)), _mm_storeu_ps(X + i0 + 4, _mm_shuffle_ps(xi, xj, 0xEE));
          _mm_storeu_ps(Y + i0, _mm_shuffle_ps(yi, yj, 0x44)), _mm_storeu_ps(Y + i0 + 4, _mm_shuffle_ps(yi, yj, 0xEE));
          _mm_storeu_ps(Z + i0, _mm_shuffle_ps(zi, zj, 0x44)), _mm_storeu_ps(Z + i0 + 4, _mm_shuffle_ps(zi, zj, 0xEE));
        }
      }
}

__attribute__((target("avx"))) inline __m256 gt(__m256 a, __m256 b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }

__attribute__((target("avx"))) void solve8(TowelGrid& g, float* P, int iterations, float relaxation) {
  const int np = g.plane;
  float* X = P;
  float* Y = P + np;
  float* Z = P + 2 * np;
  const float* Wt = P + 3 * np;
  const __m256 relax = _mm256_set1_ps(relaxation);
  for (int it = 0; it < iterations; ++it)
    for (const TowelGrid::Colour& col : g.colours)
      for (int op = col.first_op; op < col.first_op + col.ops; ++op) {
        const int i0 = g.op_i0[static_cast<size_t>(op)];
        const __m256 rr = _mm256_loadu_ps(g.rest.data() + 8 * op), kk = _mm256_loadu_ps(g.k.data() + 8 * op);
        __m256 xi, yi, zi, wi, xj, yj, zj, wj;
        if (col.kind == kConsecutive) {
          const int j0 = i0 + col.dj;
          xi = _mm256_loadu_ps(X + i0), yi = _mm256_loadu_ps(Y + i0), zi = _mm256_loadu_ps(Z + i0);
          wi = _mm256_loadu_ps(Wt + i0);
          xj = _mm256_loadu_ps(X + j0), yj = _mm256_loadu_ps(Y + j0), zj = _mm256_loadu_ps(Z + j0);
          wj = _mm256_loadu_ps(Wt + j0);
          STICKY_TOWEL_PROJECT(__m256, _mm256_add_ps, _mm256_sub_ps, _mm256_mul_ps, _mm256_div_ps, _mm256_sqrt_ps,
                               gt, _mm256_and_ps, _mm256_set1_ps);
          _mm256_storeu_ps(X + i0, xi), _mm256_storeu_ps(Y + i0, yi), _mm256_storeu_ps(Z + i0, zi);
          _mm256_storeu_ps(X + j0, xj), _mm256_storeu_ps(Y + j0, yj), _mm256_storeu_ps(Z + j0, zj);
          continue;
        }
        // a window of 16 slots: A = slots 0..7, B = 8..15 (shuffles act per 128-bit half)
        const __m256 ax = _mm256_loadu_ps(X + i0), bx = _mm256_loadu_ps(X + i0 + 8);
        const __m256 ay = _mm256_loadu_ps(Y + i0), by = _mm256_loadu_ps(Y + i0 + 8);
        const __m256 az = _mm256_loadu_ps(Z + i0), bz = _mm256_loadu_ps(Z + i0 + 8);
        const __m256 aw = _mm256_loadu_ps(Wt + i0), bw = _mm256_loadu_ps(Wt + i0 + 8);
        if (col.kind == kPairs) {
          xi = _mm256_shuffle_ps(ax, bx, 0x88), xj = _mm256_shuffle_ps(ax, bx, 0xDD);
          yi = _mm256_shuffle_ps(ay, by, 0x88), yj = _mm256_shuffle_ps(ay, by, 0xDD);
          zi = _mm256_shuffle_ps(az, bz, 0x88), zj = _mm256_shuffle_ps(az, bz, 0xDD);
          wi = _mm256_shuffle_ps(aw, bw, 0x88), wj = _mm256_shuffle_ps(aw, bw, 0xDD);
        } else {
          xi = _mm256_shuffle_ps(ax, bx, 0x44), xj = _mm256_shuffle_ps(ax, bx, 0xEE);
          yi = _mm256_shuffle_ps(ay, by, 0x44), yj = _mm256_shuffle_ps(ay, by, 0xEE);
          zi = _mm256_shuffle_ps(az, bz, 0x44), zj = _mm256_shuffle_ps(az, bz, 0xEE);
          wi = _mm256_shuffle_ps(aw, bw, 0x44), wj = _mm256_shuffle_ps(aw, bw, 0xEE);
        }
        STICKY_TOWEL_PROJECT(__m256, _mm256_add_ps, _mm256_sub_ps, _mm256_mul_ps, _mm256_div_ps, _mm256_sqrt_ps, gt,
                             _mm256_and_ps, _mm256_set1_ps);
        if (col.kind == kPairs) {
          _mm256_storeu_ps(X + i0, _mm256_unpacklo_ps(xi, xj)), _mm256_storeu_ps(X + i0 + 8, _mm256_unpackhi_ps(xi, xj));
          _mm256_storeu_ps(Y + i0, _mm256_unpacklo_ps(yi, yj)), _mm256_storeu_ps(Y + i0 + 8, _mm256_unpackhi_ps(yi, yj));
          _mm256_storeu_ps(Z + i0, _mm256_unpacklo_ps(zi, zj)), _mm256_storeu_ps(Z + i0 + 8, _mm256_unpackhi_ps(zi, zj));
        } else {
          _mm256_storeu_ps(X + i0, _mm256_shuffle_ps(xi, xj, 0x44));
          _mm256_storeu_ps(X + i0 + 8, _mm256_shuffle_ps(xi, xj, 0xEE));
          _mm256_storeu_ps(Y + i0, _mm256_shuffle_ps(yi, yj, 0x44));
          _mm256_storeu_ps(Y + i0 + 8, _mm256_shuffle_ps(yi, yj, 0xEE));
          _mm256_storeu_ps(Z + i0, _mm256_shuffle_ps(zi, zj, 0x44));
          _mm256_storeu_ps(Z + i0 + 8, _mm256_shuffle_ps(zi, zj, 0xEE));
        }
      }
}

#undef STICKY_TOWEL_PROJECT

float* planesStart(TowelGrid& g) {
  auto a = reinterpret_cast<std::uintptr_t>(g.planes.data());
  return g.planes.data() + ((32 - a % 32) % 32) / sizeof(float);
}

}  // namespace

bool buildTowelGrid(const cloth::ClothModel& model, const cloth::ClothState& state, int cols, int rows,
                    TowelGrid& g, int width) {
  g = TowelGrid{};
  const int n = model.particles(), m = model.constraints();
  const std::vector<std::int32_t>& batch = model.batch_begin;
  if (cols < 2 || rows < 2 || n != cols * rows || static_cast<int>(state.k_live.size()) != m) return false;
  if (batch.size() < 2 || batch.front() != 0 || batch.back() != m) return false;  // every constraint batched
  g.cols = cols, g.rows = rows;
  g.width = width == 4 ? 4 : (__builtin_cpu_supports("avx") ? 8 : 4);
  const int W = g.width;
  // Rows padded so every window of a row stays in it: a window reaches at most
  // 2 + 2W past the last column's constraint start (bend pairs of phase 2).
  const int S = (cols + 4 + 2 * W + 7) / 8 * 8;
  g.stride = S;
  // A constraint's class by its step (dr, dc) from its upper-left end i; its phase is
  // the first column of the windows that hold it.
  struct Class {
    int dr, dc, kind;
  };
  constexpr int kClasses = 6;
  const Class classes[kClasses] = {{0, 1, kPairs}, {1, 0, kConsecutive}, {1, 1, kConsecutive},
                                   {1, -1, kConsecutive}, {0, 2, kBendPairs}, {2, 0, kConsecutive}};
  auto phaseOf = [](int kind, int dc, int c) {
    if (kind == kPairs) return c % 2;           // windows of pairs (c, c+1) from column 0 or 1
    if (kind == kBendPairs) return c % 4 / 2 * 2;  // (c, c+2) for c % 4 in {0, 1} from 0, {2, 3} from 2
    return dc < 0 ? 1 : 0;                      // shear / starts at column 1
  };
  std::vector<std::int32_t> cls_of(static_cast<size_t>(m)), i_of(static_cast<size_t>(m));
  for (int c = 0; c < m; ++c) {
    int i = model.ci[static_cast<size_t>(c)], j = model.cj[static_cast<size_t>(c)];
    if (i > j) std::swap(i, j);  // exact: the projection is symmetric in its ends
    const int dr = j / cols - i / cols, dc = j % cols - i % cols;
    int cl = -1;
    for (int k = 0; k < kClasses; ++k)
      if (classes[k].dr == dr && classes[k].dc == dc) cl = k;
    if (cl < 0) return false;
    cls_of[static_cast<size_t>(c)] = cl, i_of[static_cast<size_t>(c)] = i;
  }
  // (class, particle i) -> constraint, for the batch being laid out (-1: none there)
  std::vector<std::int32_t> at(static_cast<size_t>(kClasses * n), -1);
  g.lane_of.assign(static_cast<size_t>(m), -1);
  for (size_t b = 0; b + 1 < batch.size(); ++b) {
    for (int c = batch[b]; c < batch[b + 1]; ++c)
      at[static_cast<size_t>(cls_of[static_cast<size_t>(c)] * n + i_of[static_cast<size_t>(c)])] = c;
    for (int cl = 0; cl < kClasses; ++cl) {
      const Class& cls = classes[cl];
      const int per_window = cls.kind == kConsecutive ? W : 2 * W;  // columns a window spans
      for (int phase = 0; phase < 3; ++phase) {
        TowelGrid::Colour col;
        col.kind = cls.kind;
        col.dj = cls.dr * S + cls.dc;
        col.first_op = static_cast<int>(g.op_i0.size());
        for (int r = 0; r + cls.dr < rows; ++r)
          for (int c0 = phase; c0 < cols; c0 += per_window) {
            const int op = static_cast<int>(g.op_i0.size());
            bool any = false;
            for (int l = 0; l < W; ++l) {
              const int c = c0 + laneSlot(cls.kind, l, W);
              int ci = c < cols ? at[static_cast<size_t>(cl * n + r * cols + c)] : -1;
              if (ci >= 0 && phaseOf(cls.kind, cls.dc, c) != phase) ci = -1;
              g.rest.push_back(ci >= 0 ? model.rest[static_cast<size_t>(ci)] : 0.0f);
              g.k.push_back(ci >= 0 ? state.k_live[static_cast<size_t>(ci)] : 0.0f);
              if (ci >= 0) g.lane_of[static_cast<size_t>(ci)] = op * W + l, any = true;
            }
            if (!any) {  // a window without constraints of this batch: dropped
              g.rest.resize(g.rest.size() - static_cast<size_t>(W));
              g.k.resize(g.k.size() - static_cast<size_t>(W));
              continue;
            }
            if (c0 + windowSlots(cls.kind, std::max(cls.dc, 0), W) > S) return false;
            g.op_i0.push_back((r + 1) * S + c0);  // row 0 of the planes is padding
          }
        col.ops = static_cast<int>(g.op_i0.size()) - col.first_op;
        if (col.ops > 0) g.colours.push_back(col);
      }
    }
    for (int c = batch[b]; c < batch[b + 1]; ++c)
      at[static_cast<size_t>(cls_of[static_cast<size_t>(c)] * n + i_of[static_cast<size_t>(c)])] = -1;
  }
  for (int c = 0; c < m; ++c)
    if (g.lane_of[static_cast<size_t>(c)] < 0) return false;  // a constraint left out
  g.plane = (rows + 3) * S;
  g.planes.assign(static_cast<size_t>(4 * g.plane + 8), 0.0f);
  return true;
}

void solveTowelGrid(TowelGrid& g, cloth::ClothState& state, int iterations, float relaxation) {
  if (iterations <= 0 || g.colours.empty()) return;
  float* P = planesStart(g);
  const int S = g.stride, cols = g.cols, np = g.plane;
  float* x = state.x.data();
  const float* w = state.w.data();
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int i = r * cols + c, s = (r + 1) * S + c;
      P[s] = x[3 * i], P[np + s] = x[3 * i + 1], P[2 * np + s] = x[3 * i + 2], P[3 * np + s] = w[i];
    }
  if (g.width == 8)
    solve8(g, P, iterations, relaxation);
  else
    solve4(g, P, iterations, relaxation);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int i = r * cols + c, s = (r + 1) * S + c;
      x[3 * i] = P[s], x[3 * i + 1] = P[np + s], x[3 * i + 2] = P[2 * np + s];
    }
}

}  // namespace sticky::scenario
