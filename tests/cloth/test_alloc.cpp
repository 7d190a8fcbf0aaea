// The step allocates nothing: every array is sized when a cloth is added. Counted by
// replacing the global allocation functions in this test program.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "cloth_test_context.h"

namespace {
std::atomic<long> g_allocations{0};
}

// AddressSanitizer replaces the allocation functions itself; counting is for plain
// builds only (the case is then skipped with a warning).
#ifndef __SANITIZE_ADDRESS__
#define STICKY_COUNT_ALLOCATIONS 1

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

using namespace clothtest;

TEST_CASE("stepping allocates nothing (fingers, pins, colliders, tearing, substeps)", "[cloth][step]") {
#ifndef STICKY_COUNT_ALLOCATIONS
  WARN("allocation counting is off under AddressSanitizer");
  return;
#endif
  ClothWorld w;
  GridDef d = flatCloth(0, 0, 0.4, 0.4);
  d.material.tear_ratio = {1.3f, 1.3f, 1.3f};
  addGridCloth(w, d);
  GridDef d2 = flatCloth(0.1, 0, 0.3, 0.3);
  d2.origin[2] = 0.2f;
  addGridCloth(w, d2);
  w.colliders.push_back(sphereCollider({0.1f, 0, 0.1f}, 0.08f));
  w.colliders.push_back(boxCollider({-0.1f, 0, 0.05f}, {0.05f, 0.05f, 0.05f}));
  const AnchorId a = createAnchor(w.anchors, AnchorKind::Finger, {-0.15f, 0, 0}, 0.05f);
  const AnchorId b = createAnchor(w.anchors, AnchorKind::Finger, {0.15f, 0, 0}, 0.05f);
  const AnchorId pin = createAnchor(w.anchors, AnchorKind::Pin, {0, 0.15f, 0}, 0.02f);
  for (AnchorId id : {a, b, pin}) stickParticles(w.model, w.state, w.anchors, id, StickSelect::AllLayers);
  StepSettings s;
  s.substeps = 3;
  // The wide kernel, anchor tethers and strain limiting too (issue 17).
  s.anchor_tethers = true;
  s.stretch_limit = 0.04f;
  s.stretch_limit_levels = 16;  // hierarchical (until the first tear switches it off)
  s.stretch_limit_sweeps = 2;
  s.stretch_limit_coarse_scale = 0.25f;   // coarse levels stricter than the fine limit
  s.stretch_limit_hold_radius_m = 0.06f;  // hold patches (built in the first frame)
  s.stretch_limit_smooth_levels = 2;      // and the coarse levels' straightening
  ensureStretchHierarchy(w);  // its coarse levels, which the first frame would build
  const long before = g_allocations.load();
  int torn = 0;
  for (int k = 1; k <= 60; ++k) {
    moveAnchor(w.anchors, a, {-0.15f - 0.004f * k, 0, 0});
    moveAnchor(w.anchors, b, {0.15f + 0.004f * k, 0, 0.001f * k});
    torn += stepWorld(w, s, k == 30 ? 10 * s.frame_dt_s : s.frame_dt_s).torn;
  }
  const long during = g_allocations.load() - before;
  CHECK(torn > 0);  // the tear stage did work
  CHECK(!w.hold_patch.constraints.empty());  // and the hold patches
  CHECK(during == 0);
}

TEST_CASE("the hierarchical strain limit's coarse levels are built in the first frame it is on, then never again",
          "[cloth][step][hierarchy]") {
#ifndef STICKY_COUNT_ALLOCATIONS
  WARN("allocation counting is off under AddressSanitizer");
  return;
#endif
  ClothWorld w;
  addGridCloth(w, flatCloth(0, 0, 0.4, 0.4));
  const AnchorId a = createAnchor(w.anchors, AnchorKind::Finger, {-0.2f, -0.2f, 0}, 0.03f);
  stickParticles(w.model, w.state, w.anchors, a, StickSelect::AllLayers);
  StepSettings s;
  s.stretch_limit = 0.04f;  // the plain limit: no levels
  long before = g_allocations.load();
  for (int k = 0; k < 5; ++k) stepWorld(w, s, s.frame_dt_s);
  CHECK(g_allocations.load() - before == 0);
  s.stretch_limit_levels = 16;
  before = g_allocations.load();
  stepWorld(w, s, s.frame_dt_s);
  CHECK(g_allocations.load() - before > 0);  // the levels, once
  before = g_allocations.load();
  for (int k = 0; k < 20; ++k) {
    moveAnchor(w.anchors, a, {-0.2f - 0.002f * k, -0.2f, 0.002f * k});
    stepWorld(w, s, s.frame_dt_s);
  }
  CHECK(g_allocations.load() - before == 0);
}
