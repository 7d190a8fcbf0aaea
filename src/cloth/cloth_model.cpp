#include "cloth/cloth_model.h"

#include <algorithm>
#include <numeric>

namespace sticky::cloth {

int colorConstraints(ClothModel& m, int first, int first_tri) {
  const int end = m.constraints();
  const int count = end - first;
  if (count <= 0) return 0;
  // Particles of this range, to size the per-particle colour masks locally.
  int p_lo = m.particles(), p_hi = 0;
  for (int c = first; c < end; ++c) {
    p_lo = std::min({p_lo, m.ci[c], m.cj[c]});
    p_hi = std::max({p_hi, m.ci[c], m.cj[c]});
  }
  std::vector<std::uint64_t> used(static_cast<size_t>(p_hi - p_lo + 1), 0);
  std::vector<int> color(static_cast<size_t>(count));
  int n_colors = 0;
  for (int c = first; c < end; ++c) {
    const std::uint64_t busy = used[m.ci[c] - p_lo] | used[m.cj[c] - p_lo];
    int k = 0;
    while (k < 63 && (busy >> k) & 1u) ++k;  // colour 63 is the catch-all (never for grids)
    color[c - first] = k;
    if (k < 63) {
      used[m.ci[c] - p_lo] |= (std::uint64_t{1} << k);
      used[m.cj[c] - p_lo] |= (std::uint64_t{1} << k);
    }
    n_colors = std::max(n_colors, k + 1);
  }
  std::vector<int> order(static_cast<size_t>(count));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return color[a] < color[b]; });
  // new position of old constraint
  std::vector<int> where(static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) where[order[k]] = k;

  auto permute = [&](auto& v) {
    auto copy = v;
    for (int k = 0; k < count; ++k) v[first + k] = copy[first + order[k]];
  };
  permute(m.ci);
  permute(m.cj);
  permute(m.rest);
  permute(m.type);
  permute(m.stiffness);
  permute(m.tear_ratio);
  permute(m.span_a);
  permute(m.span_b);
  auto remap = [&](std::int32_t& idx) {
    if (idx >= first && idx < end) idx = first + where[idx - first];
  };
  for (int c = first; c < end; ++c) {
    remap(m.span_a[c]);
    remap(m.span_b[c]);
  }
  for (size_t e = static_cast<size_t>(first_tri) * 3; e < m.tri_edges.size(); ++e) remap(m.tri_edges[e]);
  // Batches: one per colour actually used (colour 63, the catch-all, may repeat
  // particles: it is left unbatched, after the others).
  if (m.batch_begin.empty()) m.batch_begin.push_back(first);
  if (m.batch_begin.back() != first) return n_colors;  // a gap: leave the range unbatched
  for (int k = 0; k < count;) {
    const int col = color[order[k]];
    if (col == 63) break;
    int e = k;
    while (e < count && color[order[e]] == col) ++e;
    m.batch_begin.push_back(first + e);
    k = e;
  }
  return n_colors;
}

}  // namespace sticky::cloth
