// Collision by projection with surface offset and friction (§2.4.3).
#include <catch2/catch.hpp>

#include "cloth/colliders.h"
#include "cloth_test_context.h"

using namespace clothtest;

TEST_CASE("projection onto sphere, capsule and box surfaces plus the offset", "[cloth][collide]") {
  const float off = 0.01f;
  std::array<float, 3> n{};
  SECTION("sphere: radially outwards") {
    std::array<float, 3> p{0.1f, 0, 1.0f};
    REQUIRE(projectOut(sphereCollider({0, 0, 1}, 0.3f), off, p, n));
    CHECK(p[0] == Approx(0.31f));
    CHECK(p[2] == Approx(1.0f));
    CHECK(n[0] == Approx(1.0f));
    std::array<float, 3> q{0.5f, 0, 1};
    CHECK_FALSE(projectOut(sphereCollider({0, 0, 1}, 0.3f), off, q, n));
  }
  SECTION("capsule: to the nearest point of the segment, outwards") {
    std::array<float, 3> p{0.2f, 0.05f, 0};
    REQUIRE(projectOut(capsuleCollider({0, 0, 0}, {1, 0, 0}, 0.1f), off, p, n));
    CHECK(p[0] == Approx(0.2f));
    CHECK(p[1] == Approx(0.11f));
    std::array<float, 3> q{-0.05f, 0, 0};  // beyond the end cap
    REQUIRE(projectOut(capsuleCollider({0, 0, 0}, {1, 0, 0}, 0.1f), off, q, n));
    CHECK(q[0] == Approx(-0.11f));
  }
  SECTION("box: through the face of least penetration") {
    std::array<float, 3> p{0.1f, 0.0f, 0.45f};
    REQUIRE(projectOut(boxCollider({0, 0, 0.25f}, {0.5f, 0.5f, 0.25f}), off, p, n));
    CHECK(p[2] == Approx(0.51f));
    CHECK(p[0] == Approx(0.1f));
    CHECK(n[2] == Approx(1.0f));
    std::array<float, 3> q{0.48f, 0.0f, 0.2f};
    REQUIRE(projectOut(boxCollider({0, 0, 0.25f}, {0.5f, 0.5f, 0.25f}), off, q, n));
    CHECK(q[0] == Approx(0.51f));
  }
}

TEST_CASE("friction scales the tangential part of x_new - x_old", "[cloth][collide]") {
  StepSettings s;
  s.friction = 0.4f;
  s.surface_offset_m = 0.002f;
  SECTION("floor") {
    ClothWorld w = customWorld({{0, 0, 0}}, {});
    w.state.x_prev = {0, 0, 0.01f};
    w.state.x = {0.1f, 0.05f, -0.01f};
    collideParticles(w.model, w.state, w.colliders, s);
    CHECK(pos(w, 0)[2] == Approx(0.002f));
    CHECK(pos(w, 0)[0] == Approx(0.1f * (1 - 0.4f)));
    CHECK(pos(w, 0)[1] == Approx(0.05f * (1 - 0.4f)));
  }
  SECTION("sphere top: the tangential motion shrinks by (1 - mu), the normal is kept (the collider's mu)") {
    ClothWorld w = customWorld({{0, 0, 0}}, {});
    w.colliders.push_back(sphereCollider({0, 0, 0}, 0.5f));
    w.colliders[0].friction = 0.4f;
    w.state.x_prev = {0, 0, 0.52f};
    w.state.x = {0.02f, 0, 0.49f};
    s.floor = false;
    std::array<float, 3> projected{0.02f, 0, 0.49f}, nrm{};
    projectOut(w.colliders[0], s.surface_offset_m, projected, nrm);
    collideParticles(w.model, w.state, w.colliders, s);
    const std::array<float, 3> v{projected[0] - 0, projected[1] - 0, projected[2] - 0.52f};
    const float vn = v[0] * nrm[0] + v[1] * nrm[1] + v[2] * nrm[2];
    for (int k = 0; k < 3; ++k)
      CHECK(pos(w, 0)[k] == Approx(projected[k] - 0.4f * (v[k] - vn * nrm[k])).margin(1e-6));
  }
  SECTION("stuck particles are not collided (dragged inside, pushed out after release)") {
    ClothWorld w = customWorld({{0, 0, 0.1f}}, {});
    w.colliders.push_back(sphereCollider({0, 0, 0.1f}, 0.2f));
    const AnchorId f = createAnchor(w.anchors, AnchorKind::Finger, {0, 0, 0.1f}, 0.01f);
    stickParticles(w.model, w.state, w.anchors, f, StickSelect::AllLayers);
    stepWorld(w, s, s.frame_dt_s);
    CHECK(dist(pos(w, 0), {0, 0, 0.1f}) < 1e-6);
    releaseAnchor(w.model, w.state, w.anchors, f);
    stepWorld(w, s, s.frame_dt_s);
    CHECK(dist(pos(w, 0), {0, 0, 0.1f}) >= 0.2);
  }
}
