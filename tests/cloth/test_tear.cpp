// Tearing (§2.3.5): exactly the over-threshold constraints go, the cap holds, and
// tearing stops when the fingers stop.
#include <catch2/catch.hpp>

#include <set>

#include "cloth/tear.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

double ratioOf(const ClothWorld& w, int c) {
  return dist(pos(w, w.model.ci[c]), pos(w, w.model.cj[c])) / w.model.rest[c];
}

}  // namespace

TEST_CASE("tearing removes exactly the over-threshold constraints", "[cloth][tear]") {
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.3, 0.3);
  d.material.tear_ratio = {1.3f, 1.4f, 1.2f};
  const ClothId id = addGridCloth(w, d);
  // Pull column 6 and beyond 1 cm to +x (a step of 40% of a spacing) and a few
  // particles up: an irregular set of over-stretched constraints.
  for (int r = 0; r < d.rows; ++r)
    for (int c = 6; c < d.cols; ++c) w.state.x[3 * gridParticle(w, id, r, c)] += 0.01f;
  w.state.x[3 * gridParticle(w, id, 3, 3) + 2] += 0.02f;
  std::set<int> expect;
  for (int c = 0; c < w.model.constraints(); ++c)
    if (ratioOf(w, c) > w.model.tear_ratio[c]) expect.insert(c);
  REQUIRE(!expect.empty());
  // Bends spanning a torn stretch constraint go too.
  std::set<int> with_spans = expect;
  for (int c = 0; c < w.model.constraints(); ++c)
    if (w.model.span_a[c] >= 0 && (expect.count(w.model.span_a[c]) || expect.count(w.model.span_b[c])))
      with_spans.insert(c);
  const int removed = tearOverstretched(w.model, w.state, 100000, w.tear_scratch);
  std::set<int> gone;
  for (int c = 0; c < w.model.constraints(); ++c)
    if (!w.state.alive[c]) gone.insert(c);
  CHECK(gone == with_spans);
  CHECK(removed == static_cast<int>(with_spans.size()));
  for (int c : gone) CHECK(w.state.k_live[c] == 0.0f);
}

TEST_CASE("the tear cap keeps the most stretched", "[cloth][tear]") {
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.3, 0.3);
  d.bend = false;
  d.material.tear_ratio = {1.1f, 0, 0};  // only stretch constraints tear
  const ClothId id = addGridCloth(w, d);
  // Rows 6 and up shifted along y by 1 cm + c/2 mm: the verticals between rows 5 and 6
  // are over-stretched, more so the higher the column.
  for (int r = 6; r < d.rows; ++r)
    for (int c = 0; c < d.cols; ++c) w.state.x[3 * gridParticle(w, id, r, c) + 1] += 0.0005f * c + 0.01f;
  std::vector<std::pair<double, int>> over;
  for (int c = 0; c < w.model.constraints(); ++c)
    if (w.model.tear_ratio[c] > 0 && ratioOf(w, c) > w.model.tear_ratio[c]) over.push_back({ratioOf(w, c), c});
  REQUIRE(over.size() > 5);
  const int cap = 5;
  CHECK(tearOverstretched(w.model, w.state, cap, w.tear_scratch) == cap);
  std::sort(over.rbegin(), over.rend());
  for (int k = 0; k < static_cast<int>(over.size()); ++k) CHECK(bool(w.state.alive[over[k].second]) == (k >= cap));
}

TEST_CASE("tearing stops when the fingers stop", "[cloth][tear]") {
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.4, 0.2);
  d.material.tear_ratio = {1.5f, 1.5f, 1.5f};
  addGridCloth(w, d);
  StepSettings s;
  s.max_tears_per_frame = 4;
  const AnchorId left = createAnchor(w.anchors, AnchorKind::Finger, {-0.15f, 0, 0}, 0.06f);
  const AnchorId right = createAnchor(w.anchors, AnchorKind::Finger, {0.15f, 0, 0}, 0.06f);
  stickParticles(w.model, w.state, w.anchors, left, StickSelect::AllLayers);
  stickParticles(w.model, w.state, w.anchors, right, StickSelect::AllLayers);
  // Pull apart fast for 6 frames, then hold still.
  for (int k = 1; k <= 6; ++k) {
    moveAnchor(w.anchors, left, {-0.15f - 0.02f * k, 0, 0});
    moveAnchor(w.anchors, right, {0.15f + 0.02f * k, 0, 0});
    const StepReport r = stepWorld(w, s, s.frame_dt_s);
    CHECK(r.torn <= s.max_tears_per_frame + 2 * s.max_tears_per_frame);  // cap + spanned bends
  }
  const auto torn_moving = w.state.tears;
  CHECK(torn_moving > 0);
  for (int k = 0; k < 30; ++k) CHECK(stepWorld(w, s, s.frame_dt_s).torn == 0);
  CHECK(w.state.tears == torn_moving);
}
