// Particle-particle repulsion (thesis ch. 4): pairs closer than the thickness are
// pushed apart to it by their weights; the hash grid finds exactly the pairs a brute
// force search finds; stacked cloths rest one thickness apart instead of at one height.
#include <catch2/catch.hpp>

#include <random>

#include "cloth_test_context.h"
#include "cloth/repulsion.h"

using namespace clothtest;

namespace {

constexpr float kThick = 0.005f;

}  // namespace

TEST_CASE("repulsion: two free particles closer than the thickness end at it, their midpoint kept", "[cloth][repulsion]") {
  ClothWorld w = customWorld({{0.1f, 0.2f, 0.3f}, {0.102f, 0.2f, 0.3f}}, {});
  RepulsionGrid g;
  const RepulsionReport r = repelParticles(w.model, w.state, kThick, 0.0f, g);
  CHECK(r.pairs == 1);
  CHECK(dist(pos(w, 0), pos(w, 1)) == Approx(kThick).margin(kFloatOneOpM));
  CHECK((pos(w, 0)[0] + pos(w, 1)[0]) / 2 == Approx(0.101).margin(kFloatOneOpM));
  CHECK(pos(w, 0)[1] == 0.2f);  // along the line between them only
}

TEST_CASE("repulsion: a fixed particle does not move; the free one takes the whole push", "[cloth][repulsion]") {
  ClothWorld w = customWorld({{0, 0, 0.01f}, {0, 0, 0.012f}}, {});
  w.state.w[0] = 0;  // fixed (or stuck to a finger)
  RepulsionGrid g;
  repelParticles(w.model, w.state, kThick, 0.3f, g);
  CHECK(pos(w, 0)[2] == 0.01f);
  CHECK(pos(w, 1)[2] == Approx(0.01 + kThick).margin(kFloatOneOpM));
  w.state.w[1] = 0;  // both held: nothing to do
  w.state.x[5] = 0.011f;
  CHECK(repelParticles(w.model, w.state, kThick, 0.3f, g).pairs == 0);
}

TEST_CASE("repulsion: neighbours closer than the thickness at rest are left alone; another cloth's are not",
          "[cloth][repulsion]") {
  ClothWorld w = customWorld({{0, 0, 0}, {0.003f, 0, 0}}, {});
  w.model.rest_x = w.state.x;  // both of cloth 0, 3 mm apart at rest
  RepulsionGrid g;
  CHECK(repelParticles(w.model, w.state, kThick, 0.0f, g).pairs == 0);
  CHECK(pos(w, 1)[0] == 0.003f);
  w.model.cloth_of[1] = 1;  // the same two as particles of two cloths
  CHECK(repelParticles(w.model, w.state, kThick, 0.0f, g).pairs == 1);
  CHECK(dist(pos(w, 0), pos(w, 1)) == Approx(kThick).margin(kFloatOneOpM));
}

TEST_CASE("repulsion: coincident particles part along +z, the higher index up", "[cloth][repulsion]") {
  ClothWorld w = customWorld({{0.3f, -0.2f, 0.1f}, {0.3f, -0.2f, 0.1f}}, {});
  RepulsionGrid g;
  repelParticles(w.model, w.state, kThick, 0.0f, g);
  CHECK(pos(w, 1)[2] - pos(w, 0)[2] == Approx(kThick).margin(kFloatOneOpM));
  CHECK(pos(w, 0)[0] == 0.3f);
}

TEST_CASE("repulsion: the hash grid finds exactly the close pairs a brute-force search finds", "[cloth][repulsion]") {
  // 300 isolated pairs (each pair 1-4.9 mm apart, pairs at least 5 cm from each
  // other) scattered over +-1 m, across cell borders and negative coordinates.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), gap(0.001f, 0.0049f);
  std::vector<std::array<float, 3>> p;
  while (p.size() < 600) {
    const std::array<float, 3> a{u(rng), u(rng), u(rng)};
    bool clear = true;
    for (const auto& q : p) clear = clear && dist(a, q) > 0.05;
    if (!clear) continue;
    std::array<float, 3> dir{u(rng), u(rng), u(rng)};
    const double len = std::sqrt(double(dir[0]) * dir[0] + double(dir[1]) * dir[1] + double(dir[2]) * dir[2]);
    const float g = gap(rng);
    p.push_back(a);
    p.push_back({a[0] + float(dir[0] / len) * g, a[1] + float(dir[1] / len) * g, a[2] + float(dir[2] / len) * g});
  }
  ClothWorld w = customWorld(p, {});
  int brute = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) brute += dist(p[i], p[j]) < kThick;
  REQUIRE(brute == 300);
  RepulsionGrid g;
  CHECK(repelParticles(w.model, w.state, kThick, 0.0f, g).pairs == brute);
  double closest = 1;
  for (size_t k = 0; k < p.size(); k += 2)
    closest = std::min(closest, dist(pos(w, int(k)), pos(w, int(k) + 1)));
  CHECK(closest == Approx(kThick).margin(1e-6));
  // Deterministic: the same input gives the same bits.
  ClothWorld again = customWorld(p, {});
  repelParticles(again.model, again.state, kThick, 0.0f, g);
  CHECK(stateHash(again.state) == stateHash(w.state));
}

TEST_CASE("repulsion: two stacked cloths rest one thickness apart; without it at one height", "[cloth][repulsion]") {
  // Two equal 0.3 m cloths on the floor, the second 1 mm over the first.
  const auto stackGap = [](float thickness) {
    ClothWorld w;
    GridDef lower = flatCloth(0, 0, 0.3, 0.3, 0.0125), upper = lower;
    upper.origin[2] += 0.001f;
    addGridCloth(w, lower);
    addGridCloth(w, upper);
    StepSettings st;
    st.repulsion_m = thickness;
    for (int f = 0; f < 120; ++f) stepWorld(w, st, st.frame_dt_s);
    REQUIRE(allFinite(w.state));
    return layerGap(w.model, w.state, 0.005, {1});
  };
  const double with = stackGap(0.008f), without = stackGap(0.0f);
  INFO("layer gap with repulsion " << with << " m, without " << without << " m");
  CHECK(with == Approx(0.008).epsilon(0.15));
  CHECK(without < 0.001);
}

TEST_CASE("repulsion: a cloth dropped on a laundry line of particles hangs on it; without, it falls through",
          "[cloth][repulsion][task]") {
  // The scene of scenarios/cloth/drape_rope.yaml: a 1 m line of fixed particles 5 mm
  // apart at 25 cm, a 0.4 m cloth of 48 x 48 falling onto it from 2 cm above.
  const auto drape = [](float thickness) {
    ClothWorld w;
    GridDef line;
    line.cols = 201, line.rows = 3;
    line.origin = {-0.5f, -0.006f, 0.25f};
    line.edge_u = {1.0f, 0, 0};
    line.edge_v = {0, 0.012f, 0};
    line.fix_all = true;
    addGridCloth(w, line);
    GridDef cloth = flatCloth(0, 0, 0.4, 0.4, 0.4 / 47);
    cloth.origin[2] = 0.27f;
    cloth.mass_kg = 0.05f;
    const ClothId c = addGridCloth(w, cloth, 1.0 / 240);
    StepSettings st;
    st.substeps = 4;
    st.repulsion_m = thickness;
    for (int f = 0; f < 180; ++f) stepWorld(w, st, st.frame_dt_s);
    REQUIRE(allFinite(w.state));
    double top = -1, corner = 1;
    for (int i : particlesWhere(w, c, [](float, float, float) { return true; })) top = std::max(top, double(pos(w, i)[2]));
    for (int r : {0, 47})
      for (int k : {0, 47}) corner = std::min(corner, double(pos(w, gridParticle(w, c, r, k))[2]));
    return std::array<double, 2>{top, corner};
  };
  const auto with = drape(0.008f), without = drape(0.0f);
  INFO("highest particle / lowest corner: with repulsion " << with[0] << " / " << with[1] << " m, without "
                                                            << without[0] << " / " << without[1] << " m");
  CHECK(with[0] > 0.25);    // its middle rests on the line (the line at 0.25 m, the cloth 8 mm above)
  CHECK(with[0] < 0.27);
  CHECK(with[1] > 0.02);    // its corners hang clear of the floor
  CHECK(without[0] < 0.01); // through the line onto the floor
}
