#include "cloth/split_tear.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "cloth/tear.h"
#include "cloth/topology_edit.h"

namespace sticky::cloth {

int tearBySplitting(ClothWorld& world, int max_tears) {
  if (max_tears <= 0) return 0;
  const ClothModel& m = world.model;
  ClothState& s = world.state;
  auto ratio = [&](int c) {
    const float* a = &s.x[3 * m.ci[c]];
    const float* b = &s.x[3 * m.cj[c]];
    const float dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz) / m.rest[c] / m.tear_ratio[c];
  };
  // Constraints that are triangle edges: only they hold area.
  std::vector<char> edge(static_cast<size_t>(m.constraints()), 0);
  for (std::int32_t e : m.tri_edges) edge[static_cast<size_t>(e)] = 1;
  std::vector<std::int32_t> cand;
  for (int c = 0; c < m.constraints(); ++c)
    if (s.alive[c] && m.tear_ratio[c] > 0 && m.rest[c] > 0 && ratio(c) > 1) cand.push_back(c);
  // Most stretched first; ties by index (deterministic).
  std::sort(cand.begin(), cand.end(), [&](int a, int b) {
    const float ka = ratio(a), kb = ratio(b);
    return ka > kb || (ka == kb && a < b);
  });
  if (static_cast<int>(cand.size()) > max_tears) cand.resize(static_cast<size_t>(max_tears));
  int done = 0;
  for (int c : cand) {
    if (!s.alive[c]) continue;  // removed with a split bend
    if (!edge[static_cast<size_t>(c)]) {
      removeConstraint(s, c);
      ++done;
      continue;
    }
    bool split = false;
    for (int end = 0; end < 2 && !split; ++end) {
      const int v = end == 0 ? m.ci[c] : m.cj[c];
      const int o = end == 0 ? m.cj[c] : m.ci[c];
      const std::array<float, 3> p{s.x[3 * v], s.x[3 * v + 1], s.x[3 * v + 2]};
      const std::array<float, 3> n{s.x[3 * o] - p[0], s.x[3 * o + 1] - p[1], s.x[3 * o + 2] - p[2]};
      split = splitParticle(world, v, p, n).particle >= 0;
    }
    // Neither end splits (both stuck, or each end's triangles all on one side): the
    // edge stays this frame; removing it would drop its triangles' area.
    if (split) ++done;
  }
  return done;
}

}  // namespace sticky::cloth
