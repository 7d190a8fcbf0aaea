#include "cloth/repulsion.h"

#include <algorithm>
#include <cmath>

namespace sticky::cloth {

namespace {

// Bucket of integer cell (x, y, z): Teschner et al.'s three large primes, XORed.
std::uint32_t bucketOf(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t mask) {
  const std::uint32_t h = (static_cast<std::uint32_t>(x) * 73856093u) ^ (static_cast<std::uint32_t>(y) * 19349663u) ^
                          (static_cast<std::uint32_t>(z) * 83492791u);
  return h & mask;
}

// Bins every particle: cell coordinates, bucket, and `order` sorted by bucket
// (counting sort, stable, so ascending particle index within a bucket).
void binParticles(const ClothState& s, float cell_m, RepulsionGrid& g, std::uint32_t& mask) {
  const size_t n = s.w.size();
  std::uint32_t buckets = 1;
  while (buckets < 2 * n) buckets <<= 1;
  mask = buckets - 1;
  g.cell.resize(3 * n);
  g.key.resize(n);
  g.order.resize(n);
  g.start.assign(static_cast<size_t>(buckets) + 1, 0);
  const float inv = 1.0f / cell_m;
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      // Positions are bounded (scenario budgets: 100 m) and thickness >= 1e-4 m, so
      // the cell index fits an int32 with room to spare.
      const float c = std::floor(s.x[3 * i + static_cast<size_t>(k)] * inv);
      g.cell[3 * i + static_cast<size_t>(k)] = static_cast<std::int32_t>(std::clamp(c, -1e9f, 1e9f));
    }
    g.key[i] = bucketOf(g.cell[3 * i], g.cell[3 * i + 1], g.cell[3 * i + 2], mask);
    ++g.start[g.key[i] + 1];
  }
  for (std::uint32_t b = 0; b < buckets; ++b) g.start[b + 1] += g.start[b];
  // Fill by a running cursor per bucket (start[b] is advanced, then restored).
  for (size_t i = 0; i < n; ++i) g.order[static_cast<size_t>(g.start[g.key[i]]++)] = static_cast<std::int32_t>(i);
  for (std::uint32_t b = buckets; b > 0; --b) g.start[b] = g.start[b - 1];
  g.start[0] = 0;
}

}  // namespace

void findRepulsionPairs(const ClothModel& model, const ClothState& state, float thickness_m, RepulsionGrid& grid) {
  grid.pair_i.clear();
  grid.pair_j.clear();
  const size_t n = state.w.size();
  if (n < 2 || !(thickness_m >= 1e-4f) || !std::isfinite(thickness_m)) return;
  const float search = kRepulsionSearch * thickness_m;
  std::uint32_t mask = 0;
  binParticles(state, search, grid, mask);
  const float* x = state.x.data();
  const float* rx = model.rest_x.size() == 3 * n ? model.rest_x.data() : nullptr;
  // Each pair once: from particle i, its own cell (partners of higher index) and the
  // 13 neighbour cells lexicographically after it (all partners).
  for (size_t i = 0; i < n; ++i) {
    const std::int32_t* ci = &grid.cell[3 * i];
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int order_key = (dz * 3 + dy) * 3 + dx;  // < 0: a cell before i's, seen from the other side
          if (order_key < 0) continue;
          const std::int32_t cx = ci[0] + dx, cy = ci[1] + dy, cz = ci[2] + dz;
          const std::uint32_t b = bucketOf(cx, cy, cz, mask);
          for (std::int32_t k = grid.start[b]; k < grid.start[b + 1]; ++k) {
            const auto j = static_cast<size_t>(grid.order[static_cast<size_t>(k)]);
            if (order_key == 0 && j <= i) continue;  // own cell: each pair from its lower index
            const std::int32_t* cj = &grid.cell[3 * j];
            if (cj[0] != cx || cj[1] != cy || cj[2] != cz) continue;  // another cell in this bucket
            if (state.w[i] + state.w[j] <= 0) continue;
            const float d0 = x[3 * j] - x[3 * i], d1 = x[3 * j + 1] - x[3 * i + 1], d2 = x[3 * j + 2] - x[3 * i + 2];
            if (d0 * d0 + d1 * d1 + d2 * d2 >= search * search) continue;
            if (rx && model.cloth_of[i] == model.cloth_of[j] && std::isfinite(rx[3 * i]) && std::isfinite(rx[3 * j])) {
              // Neighbours closer than the thickness at rest: their constraints keep
              // them apart, and pushing them to the thickness would fight those.
              const float ex = rx[3 * j] - rx[3 * i], ey = rx[3 * j + 1] - rx[3 * i + 1], ez = rx[3 * j + 2] - rx[3 * i + 2];
              if (ex * ex + ey * ey + ez * ez < thickness_m * thickness_m) continue;
            }
            grid.pair_i.push_back(static_cast<std::int32_t>(std::min(i, j)));
            grid.pair_j.push_back(static_cast<std::int32_t>(std::max(i, j)));
          }
        }
  }
}

int projectRepulsionPairs(ClothState& state, float thickness_m, float friction, const RepulsionGrid& grid) {
  friction = std::clamp(friction, 0.0f, 1.0f);
  float* x = state.x.data();
  const float* xp = state.x_prev.data();
  int pushed = 0;
  for (size_t p = 0; p < grid.pair_i.size(); ++p) {
    const auto i = static_cast<size_t>(grid.pair_i[p]), j = static_cast<size_t>(grid.pair_j[p]);
    const float wi = state.w[i], wj = state.w[j];
    if (wi + wj <= 0) continue;  // stuck since the pairs were found
    float d[3] = {x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1], x[3 * j + 2] - x[3 * i + 2]};
    const float r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (r2 >= thickness_m * thickness_m) continue;
    float r = std::sqrt(r2);
    if (r < 1e-9f) d[0] = 0, d[1] = 0, d[2] = 1, r = 0;  // coincident: j goes up
    else d[0] /= r, d[1] /= r, d[2] /= r;
    const float share_i = wi / (wi + wj), share_j = wj / (wi + wj);
    const float push = thickness_m - r;
    for (int a = 0; a < 3; ++a) {
      x[3 * i + static_cast<size_t>(a)] -= d[a] * push * share_i;
      x[3 * j + static_cast<size_t>(a)] += d[a] * push * share_j;
    }
    if (friction > 0) {
      // Relative motion this substep, its part across the normal removed by `friction`.
      float v[3];
      for (int a = 0; a < 3; ++a) {
        const size_t ia = 3 * i + static_cast<size_t>(a), ja = 3 * j + static_cast<size_t>(a);
        v[a] = (x[ja] - xp[ja]) - (x[ia] - xp[ia]);
      }
      const float vn = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
      for (int a = 0; a < 3; ++a) {
        const float t = (v[a] - vn * d[a]) * friction;
        x[3 * i + static_cast<size_t>(a)] += t * share_i;
        x[3 * j + static_cast<size_t>(a)] -= t * share_j;
      }
    }
    ++pushed;
  }
  return pushed;
}

RepulsionReport repelParticles(const ClothModel& model, ClothState& state, float thickness_m, float friction,
                               RepulsionGrid& grid) {
  RepulsionReport report;
  findRepulsionPairs(model, state, thickness_m, grid);
  report.pairs = projectRepulsionPairs(state, thickness_m, friction, grid);
  return report;
}

}  // namespace sticky::cloth
