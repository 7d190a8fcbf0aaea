// Built with -ffp-contract=off (CMakeLists.txt): no multiply-add may be fused, so the
// 4- and 8-lane kernels do the scalar projection's operations and give its bits.
#include "scenario/towel_grid.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sticky::scenario {

namespace {

enum Kind { kConsecutive = 0, kPairs = 1, kBendPairs = 2, kStrided = 3, kScalar = 4 };

// Offset from an op's first slot of lane l's particle i. Consecutive: l (j at i + dj).
// Pairs (along a row, i = c, j = c + 1): the even slots of a window of 2W as
// shuffle(A, B, 0x88) leaves them in each 128-bit half: a0 a2 b0 b2 | a4 a6 b4 b6;
// strided (every other column of a row, j at i + dj in another row) the same. Bend
// pairs (i = c, j = c + 2): shuffle(A, B, 0x44): a0 a1 b0 b1 | a4 a5 b4 b5. Scalar: 0.
int laneSlot(int kind, int l, int width) {
  if (kind == kConsecutive) return l;
  if (kind == kScalar) return 0;
  const int h = l / 4, m = l % 4;
  if (kind == kPairs || kind == kStrided) return m < 2 ? 4 * h + 2 * m : width + 4 * h + 2 * (m - 2);
  return m < 2 ? 4 * h + m : width + 4 * h + (m - 2);
}

// Columns of a row an op's window covers from its first slot (its i; j's window, in
// another row, the same shifted by the class's column step).
int windowSlots(int kind, int width) {
  if (kind == kConsecutive) return width;
  if (kind == kScalar) return 1;
  return 2 * width;
}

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

// One constraint on the planes (a part's strays): projectRange's expression.
inline void projectScalar(float* X, float* Y, float* Z, const float* Wt, int i, int j, float rest, float k,
                          float relaxation) {
  const float dx = X[j] - X[i], dy = Y[j] - Y[i], dz = Z[j] - Z[i];
  const float len = std::sqrt(dx * dx + dy * dy + dz * dz);
  const float wi = Wt[i], wj = Wt[j];
  const float denom = len * (wi + wj);
  const float s = denom > 1e-20f ? relaxation * k * (len - rest) / denom : 0.0f;
  const float si = s * wi, sj = s * wj;
  X[i] += si * dx, Y[i] += si * dy, Z[i] += si * dz;
  X[j] -= sj * dx, Y[j] -= sj * dy, Z[j] -= sj * dz;
}

// The solve at one width: V the vector type, W its lanes, the intrinsics by name.
#define STICKY_TOWEL_SOLVE(NAME, ATTR, V, W, load, store, shuf, unlo, unhi, add, sub, mul, div, sqrt, gt, and_,   \
                           set1)                                                                                   \
  ATTR void NAME(TowelGrid& g, float* P, int iterations, float relaxation) {                                      \
    const int np = g.plane;                                                                                        \
    float* X = P;                                                                                                  \
    float* Y = P + np;                                                                                             \
    float* Z = P + 2 * np;                                                                                         \
    const float* Wt = P + 3 * np;                                                                                  \
    const V relax = set1(relaxation);                                                                              \
    for (int it = 0; it < iterations; ++it)                                                                        \
      for (const TowelGrid::Colour& col : g.colours) {                                                             \
        const int end = col.first_op + col.ops;                                                                    \
        if (col.kind == kScalar) {                                                                                 \
          for (int op = col.first_op; op < end; ++op) {                                                            \
            const int i = g.op_i0[static_cast<size_t>(op)];                                                        \
            projectScalar(X, Y, Z, Wt, i, i + col.dj, g.rest[static_cast<size_t>(W * op)],                       \
                          g.k[static_cast<size_t>(W * op)], relaxation);                                           \
          }                                                                                                        \
          continue;                                                                                                \
        }                                                                                                          \
        for (int op = col.first_op; op < end; ++op) {                                                              \
          const int i0 = g.op_i0[static_cast<size_t>(op)], j0 = i0 + col.dj;                                       \
          const V rr = load(g.rest.data() + W * op), kk = load(g.k.data() + W * op);                               \
          V xi, yi, zi, wi, xj, yj, zj, wj;                                                                        \
          if (col.kind == kConsecutive) {                                                                          \
            xi = load(X + i0), yi = load(Y + i0), zi = load(Z + i0), wi = load(Wt + i0);                           \
            xj = load(X + j0), yj = load(Y + j0), zj = load(Z + j0), wj = load(Wt + j0);                           \
            STICKY_TOWEL_PROJECT(V, add, sub, mul, div, sqrt, gt, and_, set1);                                     \
            store(X + i0, xi), store(Y + i0, yi), store(Z + i0, zi);                                               \
            store(X + j0, xj), store(Y + j0, yj), store(Z + j0, zj);                                               \
            continue;                                                                                              \
          }                                                                                                        \
          /* a window of 2W slots at i0: A = slots 0..W-1, B = W..2W-1 (shuffles act per 128-bit half) */          \
          const V ax = load(X + i0), bx = load(X + i0 + W), ay = load(Y + i0), by = load(Y + i0 + W);              \
          const V az = load(Z + i0), bz = load(Z + i0 + W), aw = load(Wt + i0), bw = load(Wt + i0 + W);            \
          if (col.kind == kStrided) { /* i: the even slots at i0, j: the even slots at j0 */                       \
            const V cx = load(X + j0), dx_ = load(X + j0 + W), cy = load(Y + j0), dy_ = load(Y + j0 + W);          \
            const V cz = load(Z + j0), dz_ = load(Z + j0 + W), cw = load(Wt + j0), dw = load(Wt + j0 + W);         \
            xi = shuf(ax, bx, 0x88), yi = shuf(ay, by, 0x88), zi = shuf(az, bz, 0x88), wi = shuf(aw, bw, 0x88);    \
            xj = shuf(cx, dx_, 0x88), yj = shuf(cy, dy_, 0x88), zj = shuf(cz, dz_, 0x88);                          \
            wj = shuf(cw, dw, 0x88);                                                                               \
            STICKY_TOWEL_PROJECT(V, add, sub, mul, div, sqrt, gt, and_, set1);                                     \
            const V oxi = shuf(ax, bx, 0xDD), oyi = shuf(ay, by, 0xDD), ozi = shuf(az, bz, 0xDD);                  \
            const V oxj = shuf(cx, dx_, 0xDD), oyj = shuf(cy, dy_, 0xDD), ozj = shuf(cz, dz_, 0xDD);               \
            store(X + i0, unlo(xi, oxi)), store(X + i0 + W, unhi(xi, oxi));                                        \
            store(Y + i0, unlo(yi, oyi)), store(Y + i0 + W, unhi(yi, oyi));                                        \
            store(Z + i0, unlo(zi, ozi)), store(Z + i0 + W, unhi(zi, ozi));                                        \
            store(X + j0, unlo(xj, oxj)), store(X + j0 + W, unhi(xj, oxj));                                        \
            store(Y + j0, unlo(yj, oyj)), store(Y + j0 + W, unhi(yj, oyj));                                        \
            store(Z + j0, unlo(zj, ozj)), store(Z + j0 + W, unhi(zj, ozj));                                        \
            continue;                                                                                              \
          }                                                                                                        \
          if (col.kind == kPairs) {                                                                                \
            xi = shuf(ax, bx, 0x88), xj = shuf(ax, bx, 0xDD), yi = shuf(ay, by, 0x88), yj = shuf(ay, by, 0xDD);    \
            zi = shuf(az, bz, 0x88), zj = shuf(az, bz, 0xDD), wi = shuf(aw, bw, 0x88), wj = shuf(aw, bw, 0xDD);    \
          } else {                                                                                                 \
            xi = shuf(ax, bx, 0x44), xj = shuf(ax, bx, 0xEE), yi = shuf(ay, by, 0x44), yj = shuf(ay, by, 0xEE);    \
            zi = shuf(az, bz, 0x44), zj = shuf(az, bz, 0xEE), wi = shuf(aw, bw, 0x44), wj = shuf(aw, bw, 0xEE);    \
          }                                                                                                        \
          STICKY_TOWEL_PROJECT(V, add, sub, mul, div, sqrt, gt, and_, set1);                                       \
          if (col.kind == kPairs) {                                                                                \
            store(X + i0, unlo(xi, xj)), store(X + i0 + W, unhi(xi, xj));                                          \
            store(Y + i0, unlo(yi, yj)), store(Y + i0 + W, unhi(yi, yj));                                          \
            store(Z + i0, unlo(zi, zj)), store(Z + i0 + W, unhi(zi, zj));                                          \
          } else {                                                                                                 \
            store(X + i0, shuf(xi, xj, 0x44)), store(X + i0 + W, shuf(xi, xj, 0xEE));                              \
            store(Y + i0, shuf(yi, yj, 0x44)), store(Y + i0 + W, shuf(yi, yj, 0xEE));                              \
            store(Z + i0, shuf(zi, zj, 0x44)), store(Z + i0 + W, shuf(zi, zj, 0xEE));                              \
          }                                                                                                        \
        }                                                                                                          \
      }                                                                                                            \
  }

STICKY_TOWEL_SOLVE(solve4, , __m128, 4, _mm_loadu_ps, _mm_storeu_ps, _mm_shuffle_ps, _mm_unpacklo_ps,
                   _mm_unpackhi_ps, _mm_add_ps, _mm_sub_ps, _mm_mul_ps, _mm_div_ps, _mm_sqrt_ps, _mm_cmpgt_ps,
                   _mm_and_ps, _mm_set1_ps)

__attribute__((target("avx"))) inline __m256 gt8(__m256 a, __m256 b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }

STICKY_TOWEL_SOLVE(solve8, __attribute__((target("avx"))), __m256, 8, _mm256_loadu_ps, _mm256_storeu_ps,
                   _mm256_shuffle_ps, _mm256_unpacklo_ps, _mm256_unpackhi_ps, _mm256_add_ps, _mm256_sub_ps,
                   _mm256_mul_ps, _mm256_div_ps, _mm256_sqrt_ps, gt8, _mm256_and_ps, _mm256_set1_ps)

#undef STICKY_TOWEL_SOLVE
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
  // One family of windows of a class's constraints in a batch: windows from columns
  // c_first, c_first + step, ... of every row; their lanes' columns (laneSlot) cover
  // each column of the family's phases once. An op: its first slot and W constraints.
  struct Planned {
    int kind = 0, slot = 0, filled = 0;
    std::int32_t con[8];
  };
  std::vector<Planned> ops_a, ops_b;
  auto collect = [&](int cl, int kind, std::initializer_list<int> firsts, int step, std::vector<Planned>& out) {
    const Class& cls = classes[cl];
    out.clear();
    // Rows even then odd: an op's stores into row r + 1 are then not loaded again by
    // the very next op (a load overlapping a store still in flight waits for it).
    for (int c_first : firsts)
      for (int rr = 0; rr < rows - cls.dr; ++rr)
        for (int r = rr < (rows - cls.dr + 1) / 2 ? 2 * rr : 2 * (rr - (rows - cls.dr + 1) / 2) + 1, c0 = c_first;
             c0 < cols; c0 += step) {
          Planned op;
          op.kind = kind, op.slot = (r + 1) * S + c0;  // row 0 of the planes is padding
          for (int l = 0; l < W; ++l) {
            const int c = c0 + laneSlot(kind, l, W);
            op.con[l] = c < cols ? at[static_cast<size_t>(cl * n + r * cols + c)] : -1;
            op.filled += op.con[l] >= 0 ? 1 : 0;
          }
          if (op.filled == 0) continue;  // nothing of this batch here
          if (c0 + windowSlots(kind, W) + std::max(cls.dc, 0) > S) return false;
          out.push_back(op);
        }
    return true;
  };
  g.lane_of.assign(static_cast<size_t>(m), -1);
  // Appends a part: the ops of `ops` with two or more constraints as one colour of
  // `kind`, or (strays) those with one as a colour of single projections.
  auto commit = [&](const std::vector<Planned>& ops, int kind, int dj, bool strays) {
    TowelGrid::Colour col;
    col.kind = kind, col.dj = dj, col.first_op = static_cast<int>(g.op_i0.size());
    for (const Planned& op : ops) {
      if ((op.filled == 1) != strays) continue;
      const int id = static_cast<int>(g.op_i0.size());
      int l1 = 0;  // a stray's lane
      while (strays && op.con[l1] < 0) ++l1;
      g.op_i0.push_back(strays ? op.slot + laneSlot(op.kind, l1, W) : op.slot);
      for (int l = 0; l < W; ++l) {
        const int ci = strays ? (l == 0 ? op.con[l1] : -1) : op.con[l];
        g.rest.push_back(ci >= 0 ? model.rest[static_cast<size_t>(ci)] : 0.0f);
        g.k.push_back(ci >= 0 ? state.k_live[static_cast<size_t>(ci)] : 0.0f);
        if (ci >= 0) g.lane_of[static_cast<size_t>(ci)] = id * W + l;
      }
    }
    col.ops = static_cast<int>(g.op_i0.size()) - col.first_op;
    if (col.ops > 0) g.colours.push_back(col);
  };
  for (size_t b = 0; b + 1 < batch.size(); ++b) {
    for (int c = batch[b]; c < batch[b + 1]; ++c)
      at[static_cast<size_t>(cls_of[static_cast<size_t>(c)] * n + i_of[static_cast<size_t>(c)])] = c;
    for (int cl = 0; cl < kClasses; ++cl) {
      const Class& cls = classes[cl];
      const int dj = cls.dr * S + cls.dc;
      int kind = cls.kind;
      bool ok = true;
      if (kind == kPairs) {
        ok = collect(cl, kPairs, {0, 1}, 2 * W, ops_a);
      } else if (kind == kBendPairs) {
        ok = collect(cl, kBendPairs, {0, 2}, 2 * W, ops_a);
      } else {
        // Across rows: every column (dense) or every other column (strided, as the
        // greedy colouring tends to leave diagonals), whichever takes fewer ops.
        const int p0 = cls.dc < 0 ? 1 : 0;  // the / shear's i is at column 1 or more
        ok = collect(cl, kConsecutive, {p0}, W, ops_a) && collect(cl, kStrided, {p0, p0 + 1}, 2 * W, ops_b);
        if (ok && ops_b.size() < ops_a.size()) std::swap(ops_a, ops_b), kind = kStrided;
      }
      if (!ok) return false;
      commit(ops_a, kind, dj, false);
      commit(ops_a, kScalar, dj, true);  // ops of one constraint: one at a time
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
