// The towel's constraint solver (towel_grid.h): every constraint of a grid cloth in
// one part of its own colour batch, no particle twice in a part, and the cloth's own
// solver's bits at 4 and 8 lanes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cloth/cloth_world.h"
#include "cloth/constraints.h"
#include "cloth/integrate.h"
#include "scenario/towel_grid.h"

namespace {

using namespace sticky;

// A crumpled grid cloth: cols x rows, its particles jittered off the flat grid so
// every constraint is stretched or compressed, one particle stuck (w = 0).
cloth::ClothWorld crumpled(int cols, int rows) {
  cloth::ClothWorld w;
  cloth::GridDef g;
  g.cols = cols, g.rows = rows;
  g.origin = {0.1f, -0.2f, 0.7f};
  g.edge_u = {0.3f, 0, 0};
  g.edge_v = {0, 0.25f, 0};
  g.mass_kg = 0.1f;
  g.material.tear_ratio = {0, 0, 0};
  REQUIRE(cloth::addGridCloth(w, g, 0.002).valid());
  unsigned s = 12345;
  for (float& v : w.state.x) {
    s = s * 1103515245u + 12345u;
    v += 0.004f * (static_cast<float>((s >> 8) & 0xFFFF) / 65535.0f - 0.5f);
  }
  w.state.w[static_cast<size_t>(cols + 1)] = 0;
  return w;
}

// The colour of each constraint (index into grid.colours), from its lane.
std::vector<int> colourOf(const scenario::TowelGrid& g, int m) {
  std::vector<int> out(static_cast<size_t>(m), -1);
  for (int c = 0; c < m; ++c) {
    const int op = g.lane_of[static_cast<size_t>(c)] / g.width;
    for (size_t k = 0; k < g.colours.size(); ++k)
      if (op >= g.colours[k].first_op && op < g.colours[k].first_op + g.colours[k].ops) out[static_cast<size_t>(c)] = static_cast<int>(k);
  }
  return out;
}

}  // namespace

TEST_CASE("towel grid: every constraint in one lane, each part within one batch, no particle twice in it", "[towel]") {
  for (auto [cols, rows] : {std::pair{24, 24}, std::pair{11, 11}, std::pair{7, 13}, std::pair{2, 2}}) {
    const cloth::ClothWorld w = crumpled(cols, rows);
    scenario::TowelGrid g;
    REQUIRE(scenario::buildTowelGrid(w.model, w.state, cols, rows, g));
    const int m = w.model.constraints();
    const std::vector<int> col = colourOf(g, m);
    std::vector<int> lanes(g.lane_of);
    std::sort(lanes.begin(), lanes.end());
    CHECK(std::adjacent_find(lanes.begin(), lanes.end()) == lanes.end());  // one constraint a lane
    for (size_t k = 0; k < g.colours.size(); ++k) {
      std::vector<int> seen(static_cast<size_t>(w.model.particles()), 0);
      for (int c = 0; c < m; ++c) {
        if (col[static_cast<size_t>(c)] != static_cast<int>(k)) continue;
        ++seen[static_cast<size_t>(w.model.ci[static_cast<size_t>(c)])];
        ++seen[static_cast<size_t>(w.model.cj[static_cast<size_t>(c)])];
      }
      INFO(cols << " x " << rows << ", colour " << k);
      CHECK(*std::max_element(seen.begin(), seen.end()) <= 1);
      int lo = m, hi = -1;  // the part's constraints lie in one batch of the cloth's
      for (int c = 0; c < m; ++c)
        if (col[static_cast<size_t>(c)] == static_cast<int>(k)) lo = std::min(lo, c), hi = std::max(hi, c);
      const auto& bb = w.model.batch_begin;
      const auto b = std::upper_bound(bb.begin(), bb.end(), lo) - bb.begin() - 1;
      CHECK(hi < bb[static_cast<size_t>(b) + 1]);
    }
    for (int c = 0; c < m; ++c) CHECK(col[static_cast<size_t>(c)] >= 0);
  }
}

TEST_CASE("towel grid: the cloth's own solver's bits, at 4 and 8 lanes", "[towel]") {
  for (auto [cols, rows] : {std::pair{24, 24}, std::pair{11, 11}, std::pair{7, 13}}) {
    cloth::ClothWorld ref = crumpled(cols, rows), wide = crumpled(cols, rows);
    scenario::TowelGrid g4, g8;
    REQUIRE(scenario::buildTowelGrid(ref.model, ref.state, cols, rows, g4, 4));
    REQUIRE(scenario::buildTowelGrid(ref.model, ref.state, cols, rows, g8, 8));
    cloth::ClothState s4 = ref.state, s8 = ref.state;
    const std::vector<float> x0 = ref.state.x;
    for (int step = 0; step < 3; ++step) {
      cloth::solveConstraints(ref.model, ref.state, 5, 1.0f, 1);  // scalar, model order
      cloth::solveConstraints(wide.model, wide.state, 5, 1.0f, 0, &wide.projection);  // its default width
      scenario::solveTowelGrid(g4, s4, 5, 1.0f);
      scenario::solveTowelGrid(g8, s8, 5, 1.0f);
      INFO(cols << " x " << rows << " after " << step + 1 << " solves; 8 lanes: " << (g8.width == 8 ? "yes" : "no (no AVX)"));
      CHECK(wide.state.x == ref.state.x);
      CHECK(s4.x == ref.state.x);
      CHECK(s8.x == ref.state.x);
    }
    CHECK(ref.state.x != x0);  // it did move them
    for (int k = 0; k < 3; ++k)  // the stuck particle did not move
      CHECK(s8.x[3 * static_cast<size_t>(cols + 1) + static_cast<size_t>(k)] == x0[3 * static_cast<size_t>(cols + 1) + static_cast<size_t>(k)]);
  }
}

TEST_CASE("towel grid: a model that is not one grid cloth is refused", "[towel]") {
  const cloth::ClothWorld w = crumpled(6, 5);
  scenario::TowelGrid g;
  CHECK_FALSE(scenario::buildTowelGrid(w.model, w.state, 5, 6, g));  // transposed: steps are not the grid's
  CHECK_FALSE(scenario::buildTowelGrid(w.model, w.state, 6, 4, g));  // wrong particle count
}
