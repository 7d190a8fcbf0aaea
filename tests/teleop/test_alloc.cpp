// ikStep allocates nothing: every buffer is sized by makeIkData. Counted by interposing
// malloc/calloc/realloc in this test program, so Eigen's and MuJoCo's allocations count
// too (they do not go through operator new).
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstddef>

#include "mujoco_fixture.h"

#ifndef __SANITIZE_ADDRESS__
#define STICKY_COUNT_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
}
namespace {
std::atomic<long> g_mallocs{0};
}
extern "C" void* malloc(std::size_t n) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t s) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, std::size_t n) {
  g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
#endif

using namespace sticky::teleop;
using sticky::teleop::test::Context;
using sticky::teleop::test::makeContext;

TEST_CASE("ikStep allocates nothing (solve, avoidance, clamping, collision check, stalls, retries)", "[ik][alloc]") {
#ifndef STICKY_COUNT_MALLOC
  WARN("allocation counting is off under AddressSanitizer");
  return;
#else
  Context c = makeContext();  // with the table
  IkData& d = *c.ikd;
  ikForward(*c.ik, d, d.q.data());
  const auto start = d.tip;
  const IkSettings s;
  IkSettings no_prefilter = s;
  no_prefilter.proximity_prefilter = false;
  IkSettings legacy = s;  // no avoidance, so steps into the table stall; the fallbacks
  legacy.avoidance = false;
  legacy.stall_fallback = true;
  // The counter sees allocations (of Eigen, MuJoCo and std alike): building data counts.
  const long c0 = g_mallocs.load();
  { IkData scratch = makeIkData(*c.ik); }
  CHECK(g_mallocs.load() - c0 > 0);
  long before = 0, after = 0;
  bool stalled = false, constrained = false;
  int clamped = 0, near = 0;
  before = g_mallocs.load();
  for (int step = 0; step < 150; ++step) {
    const double t = step * 0.02;
    for (size_t f = 0; f < kFingers; ++f) {
      d.active[f] = f < 4 || step > 50;                    // the little finger joins late
      d.target[f] = start[f] + Eigen::Vector3d(0.03 * std::sin(2 * t), 0.02 * std::cos(3 * t),
                                               step > 100 ? -0.06 : 0.0);  // then into the table
    }
    ikSyncWorld(*c.ik, d, c.d.get());
    const IkSettings& use = step % 3 == 0 ? s : (step % 3 == 1 ? no_prefilter : legacy);
    ikStep(*c.ik, d, use);
    stalled = stalled || d.stalled;
    constrained = constrained || d.constrained;
    near = std::max(near, d.near_pairs);
    clamped += d.clamped;
  }
  // The retry with level 0's holds released and its checked trials: the wedged thumb
  // of test_ik_avoid, thumb and index targets 5 cm above.
  d.q = {0.598753, 1.919900, -0.330122, -0.199228, -0.396618, 1.131019, 0.620226, -0.523599, -0.698132,
         0.745981, 0.886809, -0.209440, 0.290555, 1.562644, 0.349066, -0.261799, 1.570800, 0.0,
         0.45, 0.2, 0.0, 0.45, 0.2, 0.0, 0.0, 0.45, 0.2};
  d.active.fill(false);
  d.active[0] = d.active[1] = true;
  d.target[0] = Eigen::Vector3d(0.980617, -0.271332, 0.727);
  d.target[1] = Eigen::Vector3d(0.985415, -0.289717, 0.727);
  int release_tries = 0;
  for (int step = 0; step < 10; ++step) {
    ikStep(*c.ik, d, s);
    release_tries += d.release_tries;
  }
  after = g_mallocs.load();
  CHECK(stalled);      // the collision fallbacks ran too
  CHECK(constrained);  // level 0 held a pair
  CHECK(near > 0);     // the avoidance rows were built
  CHECK(release_tries > 0);
  CHECK(after - before == 0);
#endif
}
