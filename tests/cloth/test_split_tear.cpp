// Tearing that conserves area (thesis ch. 4): splitting tears keep every triangle, so
// the torn pieces' total area is the cloth's; the thesis's removal tears lose the
// triangles beside the tear.
#include <catch2/catch.hpp>

#include "cloth/topology_edit.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

// Area is measured on the relaxed cloth: float32 Verlet with 5 iterations leaves a
// residual stretch well under 0.5% per direction once the fingers are gone.
constexpr double kAreaTolerance = 0.01;  // the 1%

// The tear of fig. 1.1 (scenarios/cloth/tear.yaml): five fingers hold the left half,
// five pull the right half 0.24 m away, then all lift and the cloth settles.
ClothApp tornCloth(TearMode mode, double& area0) {
  ClothAppSettings st;
  st.tear_mode = mode;
  ClothApp app(st);
  GridDef d = flatCloth(0, 0, 0.4, 0.4, 0.4 / 23);
  d.material.tear_ratio = {1.4f, 1.6f, 3.0f};
  app.addCloth(d);
  area0 = triangleArea(app.world().model, app.world().state);
  Script s(app);
  for (double y : {-0.16, -0.08, 0.0, 0.08, 0.16}) {
    s.finger({{0.05, -0.06, y}, {0.9, -0.06, y}});
    s.finger({{0.05, 0.06, y}, {0.85, 0.30, y}, {0.9, 0.30, y}});
  }
  app.play(s.frames(), s.end() + 1.0);
  return app;
}

}  // namespace

TEST_CASE("splitting tear: the cloth parts in two and keeps its area to 1%", "[cloth][task][tear]") {
  double a0 = 0;
  ClothApp app = tornCloth(TearMode::SplitParticles, a0);
  const ClothWorld& w = app.world();
  const auto pieces = pieceSizes(w.model, w.state);
  const double a1 = triangleArea(w.model, w.state);
  INFO("pieces " << pieces.size() << ", area " << a0 << " -> " << a1 << ", particles " << w.model.particles());
  REQUIRE(pieces.size() >= 2);
  CHECK(pieces.size() == 2);
  CHECK(static_cast<double>(pieces[1]) / (pieces[0] + pieces[1]) >= 0.35);
  CHECK(std::fabs(a1 / a0 - 1) <= kAreaTolerance);
  // Every triangle is still shown: none has a removed edge.
  CHECK(app.visibleTriangles().size() == w.model.tris.size());
  CHECK(w.model.particles() > w.cloths[0].n_particles);  // particles were split
  CHECK(w.cloths[0].split_particles == w.model.particles() - w.cloths[0].n_particles);
  CHECK(allFinite(w.state));
}

TEST_CASE("the thesis's removal tear loses the area beside the tear", "[cloth][task][tear]") {
  double a0 = 0;
  ClothApp app = tornCloth(TearMode::RemoveConstraints, a0);
  const double a1 = triangleArea(app.world().model, app.world().state);
  INFO("area " << a0 << " -> " << a1);
  // At least one column of the 23 cells is gone (one cell-row of area per row).
  CHECK(a1 / a0 <= 1 - 0.5 / 23);
}

TEST_CASE("splitting a particle: both sides keep whole triangles and their area", "[cloth][tear]") {
  ClothWorld w;
  const ClothId id = addGridCloth(w, flatCloth(0, 0, 0.1, 0.1, 0.025));
  const double a0 = triangleArea(w.model, w.state);
  const int v = gridParticle(w, id, 2, 2);  // the centre of a 5 x 5 grid
  const int tris0 = w.model.triangles();
  // Split along the plane x = x_v: the copy takes the triangles on +x.
  const std::array<float, 3> p{w.state.x[3 * v], w.state.x[3 * v + 1], w.state.x[3 * v + 2]};
  const SplitResult r = splitParticle(w, v, p, {1, 0, 0});
  REQUIRE(r.particle == w.model.particles() - 1);
  CHECK(r.moved_tris > 0);
  CHECK(r.moved_tris < 6);     // six triangles meet at an interior grid particle
  CHECK(r.duplicated == 2);    // the two edges along the plane (up and down)
  CHECK(w.model.triangles() == tris0);
  CHECK(triangleArea(w.model, w.state) == Approx(a0).epsilon(1e-6));
  // Mass is conserved: 1/inv_mass of the two copies sums to the particle's mass.
  const float m_each = 0.2f * 0.1f * 0.1f / 25.0f;
  CHECK(1 / w.model.inv_mass[v] + 1 / w.model.inv_mass[r.particle] == Approx(m_each).epsilon(1e-5));
  // A stuck particle is never split.
  ClothWorld w2;
  const ClothId id2 = addGridCloth(w2, flatCloth(0, 0, 0.1, 0.1, 0.025));
  const int v2 = gridParticle(w2, id2, 2, 2);
  const AnchorId pin = createAnchor(w2.anchors, AnchorKind::Pin, pos(w2, v2), 0.001f);
  REQUIRE(stickParticles(w2.model, w2.state, w2.anchors, pin, StickSelect::AllLayers) == 1);
  CHECK(splitParticle(w2, v2, pos(w2, v2), {1, 0, 0}).particle == -1);
}
