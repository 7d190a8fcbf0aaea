#include "cloth/stretch_hierarchy.h"

#include <algorithm>
#include <cmath>

#include "cloth/stretch_limit.h"

namespace sticky::cloth {

namespace {

// Every other index of a grid line's list, and always its last: the next level's.
std::vector<int> coarsen(const std::vector<int>& line) {
  if (line.size() <= 2) return line;
  std::vector<int> out;
  for (size_t i = 0; i < line.size(); i += 2) out.push_back(line[i]);
  if (out.back() != line.back()) out.push_back(line.back());
  return out;
}

// The bracket of index v in a sorted list: lo <= v <= hi, both in the list, and the
// fraction t = (v - lo) / (hi - lo) (lo = hi, t = 0 when v is in the list).
void bracket(const std::vector<int>& line, int v, int& lo, int& hi, float& t) {
  const auto it = std::lower_bound(line.begin(), line.end(), v);
  if (*it == v) {
    lo = hi = v;
    t = 0.0f;
    return;
  }
  hi = *it;
  lo = *(it - 1);
  t = static_cast<float>(v - lo) / static_cast<float>(hi - lo);
}

float restDistance(const ClothModel& m, int a, int b) {
  const float* p = &m.rest_x[3 * static_cast<size_t>(a)];
  const float* q = &m.rest_x[3 * static_cast<size_t>(b)];
  const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// One family's sweep: levels top..1, passes each, interpolation after each; at levels
// <= smooth, the particles the level does not keep are put on the line between the two
// kept around them instead.
void sweepFamily(const std::vector<StretchLevel>& family, int top, int passes, float grow, int smooth, float* x,
                 const float* w, float* x0, size_t n3) {
  std::copy(x, x + n3, x0);
  for (int k = std::min(top, static_cast<int>(family.size())); k >= 1; --k) {
    const StretchLevel& L = family[static_cast<size_t>(k - 1)];
    const int nc = static_cast<int>(L.ci.size());
    for (int pass = 0; pass < passes; ++pass)
      for (int c = 0; c < nc; ++c) limitPair(x, w, L.ci[c], L.cj[c], L.rest[c] * grow);
    // x_p += (1 - t) (x_a - x0_a) + t (x_b - x0_b): p has not moved in this family yet
    const int nf = static_cast<int>(L.fine.size());
    for (int f = 0; f < nf; ++f) {
      const size_t p = 3 * static_cast<size_t>(L.fine[f]);
      if (!(w[L.fine[f]] > 0)) continue;
      const size_t a = 3 * static_cast<size_t>(L.from[2 * f]), b = 3 * static_cast<size_t>(L.from[2 * f + 1]);
      const float wa = L.weight[2 * f], wb = L.weight[2 * f + 1];
      if (k <= smooth)
        for (int e = 0; e < 3; ++e) x[p + e] = wa * x[a + e] + wb * x[b + e];
      else
        for (int e = 0; e < 3; ++e) x[p + e] += wa * (x[a + e] - x0[a + e]) + wb * (x[b + e] - x0[b + e]);
    }
  }
}

}  // namespace

void appendGridToStretchHierarchy(const ClothModel& m, int first, int rows, int cols, StretchHierarchy& h) {
  if (rows < 2 || cols < 2 || first < 0) return;
  const int end = first + rows * cols;
  if (3 * static_cast<size_t>(end) > m.rest_x.size()) return;
  for (size_t v = 3 * static_cast<size_t>(first); v < 3 * static_cast<size_t>(end); ++v)
    if (!std::isfinite(m.rest_x[v])) return;
  for (int dir = 0; dir < 2; ++dir) {
    // Along columns (dir 0): a line is a column, `along` its row; along rows, swapped.
    const int len = dir == 0 ? rows : cols, lines = dir == 0 ? cols : rows;
    auto at = [&](int along, int line) {
      return dir == 0 ? first + along * cols + line : first + line * cols + along;
    };
    std::vector<int> kept(static_cast<size_t>(len));
    for (int i = 0; i < len; ++i) kept[static_cast<size_t>(i)] = i;
    for (size_t k = 0; kept.size() > 2; ++k) {
      const std::vector<int> next = coarsen(kept);
      if (h.family[dir].size() <= k) h.family[dir].emplace_back();
      StretchLevel& level = h.family[dir][k];
      // Segment by segment across all lines: consecutive projections are on different
      // lines (independent, so the CPU overlaps them; along the columns, neighbours in
      // memory), each line still in order from its first particle.
      for (size_t i = 0; i + 1 < next.size(); ++i)
        for (int line = 0; line < lines; ++line) {
          float path = 0.0f;
          for (int v = next[i]; v < next[i + 1]; ++v) path += restDistance(m, at(v, line), at(v + 1, line));
          level.ci.push_back(at(next[i], line));
          level.cj.push_back(at(next[i + 1], line));
          level.rest.push_back(path);
        }
      for (int v : kept)
        for (int line = 0; line < lines; ++line) {
          int v0, v1;
          float t;
          bracket(next, v, v0, v1, t);
          if (v0 == v1) continue;  // kept on this level
          level.fine.push_back(at(v, line));
          level.from.push_back(at(v0, line));
          level.from.push_back(at(v1, line));
          level.weight.push_back(1.0f - t);
          level.weight.push_back(t);
        }
      kept = next;
    }
  }
  h.end_particle = std::max(h.end_particle, end);
  h.x_start.resize(3 * static_cast<size_t>(h.end_particle));
}

void limitStretchCoarse(const ClothModel& model, ClothState& state, StretchHierarchy& h, float limit, int levels,
                        int passes, float coarse_scale, int smooth_levels) {
  if (levels <= 0 || !(limit > 0) || state.tears > 0 || h.end_particle > model.particles() ||
      h.x_start.size() != 3 * static_cast<size_t>(h.end_particle))
    return;
  for (const std::vector<StretchLevel>& family : h.family)
    sweepFamily(family, levels, passes, 1.0f + coarse_scale * limit, smooth_levels, state.x.data(), state.w.data(), h.x_start.data(),
                h.x_start.size());
}

}  // namespace sticky::cloth
