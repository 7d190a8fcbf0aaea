// Hard cases for the whole-tree IK (issue 7): conflicting targets, targets jumping
// across the workspace, all five fingers at the edge of the arm's reach. Each asserts
// the invariants of ik.h every step (finite, steps within vmax * dt, limits held, no
// forbidden contact in the commanded pose, the tip error never raised by a step that
// did not stall) and recovery once the targets are easy again. test_ik.cpp has the
// singular arm, far and non-finite targets and starts outside the limits.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "mujoco_fixture.h"

using namespace sticky::teleop;
using sticky::teleop::test::Context;
using sticky::teleop::test::makeContext;
using sticky::teleop::test::WarningGuard;

namespace {

using Targets = std::array<Eigen::Vector3d, kFingers>;

// Convergence goals of issue 4 (as test_ik.cpp): 0.5 mm, palm roll within 2 deg.
constexpr double kConverged_m = 5e-4;
const double kRollTol_rad = 2.0 * M_PI / 180.0;
// A step may not raise the RMS tip error by more than rounding (ik.h: steps that would
// are halved or not taken). Stalled steps are exempt: the re-solve holds the fingers
// of the new contact and drops their targets, and the arm then carries them along.
constexpr double kMonotoneSlack_m = 1e-12;
// "Settled": no variable moves more than this per step (10 urad: 1 um at a 0.1 m lever).
constexpr double kSettled_rad = 1e-5;

bool allFinite(const IkData& d) {
  for (double x : d.q)
    if (!std::isfinite(x)) return false;
  for (const auto& t : d.tip)
    if (!t.allFinite()) return false;
  return std::isfinite(d.error_m) && std::isfinite(d.rms_error_m) && std::isfinite(d.roll_rad);
}

// Largest |dq_i| / (vmax_i dt) over the variables: <= 1 is within the velocity bounds.
double maxStepRatio(const IkModel& k, const std::array<double, kVars>& a,
                    const std::array<double, kVars>& b, double dt) {
  double r = 0;
  for (size_t i = 0; i < kVars; ++i) r = std::max(r, std::abs(b[i] - a[i]) / (k.vmax[i] * dt));
  return r;
}

double maxAbsStep(const std::array<double, kVars>& a, const std::array<double, kVars>& b) {
  double r = 0;
  for (size_t i = 0; i < kVars; ++i) r = std::max(r, std::abs(b[i] - a[i]));
  return r;
}

// RMS over the active fingers of |target - tip| at the last ikForward/ikStep.
double rmsError(const IkData& d) {
  double s = 0;
  int n = 0;
  for (size_t f = 0; f < kFingers; ++f)
    if (d.active[f]) s += (d.target[f] - d.tip[f]).squaredNorm(), ++n;
  return n ? std::sqrt(s / n) : 0.0;
}

// Per-run record of one phase (targets fixed): what the checks below need.
struct Phase {
  double e0 = 0;           // RMS error before the first step
  double max_ratio = 0;    // largest step / (vmax dt)
  double max_roll = 0;     // largest |palm roll|, rad
  int converged_at = -1;   // first step with error < kConverged_m and roll < kRollTol_rad
  int stalls = 0;
  int constrained = 0;     // steps shaped by a level-0 contact constraint
  std::vector<double> dq;   // max |dq_i| per step
  std::vector<double> rms;  // RMS error after each step
};

// Runs `steps` ikSteps on fixed targets, CHECKing every step: finite, within the
// velocity bounds and the joint limits, no forbidden contact in the commanded pose,
// and the RMS error not raised by a step that did not stall.
Phase runPhase(Context& c, int steps, const IkSettings& s = IkSettings{}) {
  IkData& d = *c.ikd;
  ikForward(*c.ik, d, d.q.data());
  Phase ph;
  ph.e0 = rmsError(d);
  double prev = ph.e0;
  for (int step = 0; step < steps; ++step) {
    const auto before = d.q;
    ikStep(*c.ik, d, s);
    INFO("step " << step);
    REQUIRE(allFinite(d));
    const double ratio = maxStepRatio(*c.ik, before, d.q, s.dt_s);
    CHECK(ratio <= 1.0 + 1e-9);
    int outside = 0;  // variables outside their limits
    for (size_t i = 0; i < kVars; ++i)
      outside += d.q[i] < c.ik->lo[i] - 1e-12 || d.q[i] > c.ik->hi[i] + 1e-12 ? 1 : 0;
    CHECK(outside == 0);
    CHECK(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) == 0);
    if (!d.stalled && !d.constrained) CHECK(d.rms_error_m <= prev + kMonotoneSlack_m);
    ph.constrained += d.constrained ? 1 : 0;
    prev = d.rms_error_m;
    ph.max_ratio = std::max(ph.max_ratio, ratio);
    ph.max_roll = std::max(ph.max_roll, std::abs(d.roll_rad));
    ph.stalls += d.stalled ? 1 : 0;
    ph.dq.push_back(maxAbsStep(before, d.q));
    ph.rms.push_back(d.rms_error_m);
    if (ph.converged_at < 0 && d.error_m < kConverged_m && std::abs(d.roll_rad) < kRollTol_rad)
      ph.converged_at = step;
  }
  return ph;
}

double maxOf(const std::vector<double>& v, size_t from, size_t to) {
  double r = 0;
  for (size_t i = from; i < std::min(to, v.size()); ++i) r = std::max(r, v[i]);
  return r;
}
double minOf(const std::vector<double>& v, size_t from, size_t to) {
  double r = 1e300;
  for (size_t i = from; i < std::min(to, v.size()); ++i) r = std::min(r, v[i]);
  return r;
}

Targets startTips(Context& c) {
  ikForward(*c.ik, *c.ikd, startPose().data());
  return c.ikd->tip;
}

void setTargets(IkData& d, const Targets& t) {
  for (size_t f = 0; f < kFingers; ++f) d.target[f] = t[f];
}

}  // namespace

TEST_CASE("conflicting targets: fingers sent to one point stay bounded, settle, and recover", "[ik][hard]") {
  // With the table. The fingers of each set are given the same point, the centroid of
  // their start-pose tips. Tips may meet (any two fingertips may touch, ik.h), so the
  // pairs of a pinch can get there; fingers with another finger between them (index
  // and ring) cannot without their middle phalanges passing through it: the solver
  // must stall there, not push through or oscillate.
  WarningGuard guard;
  struct Set { const char* name; std::vector<int> fingers; };
  const std::vector<Set> sets = {{"thumb+index", {kThumb, kIndex}},
                                 {"index+middle", {kIndex, kMiddle}},
                                 {"index+ring", {kIndex, kRing}},
                                 {"thumb+little", {kThumb, kLittle}},
                                 {"all five", {kThumb, kIndex, kMiddle, kRing, kLittle}}};
  Context c = makeContext();  // one scene for all sets (building one takes ~1 s)
  IkData& d = *c.ikd;
  const Targets tips0 = startTips(c);
  for (const Set& set : sets) {
    INFO(set.name);
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    for (int f : set.fingers) point += tips0[static_cast<size_t>(f)] / static_cast<double>(set.fingers.size());
    d.q = startPose();
    d.active.fill(false);
    for (int f : set.fingers) {
      d.active[static_cast<size_t>(f)] = true;
      d.target[static_cast<size_t>(f)] = point;
    }
    const Phase conflict = runPhase(c, 150);
    REQUIRE(conflict.e0 > 0.005);  // the targets really are apart from the tips
    CHECK(d.rms_error_m <= conflict.e0);
    // Settled: no motion in the last 30 steps, and the motion decays (no growing
    // oscillation): the largest step of the last 50 is below that of the first 50.
    CHECK(maxOf(conflict.dq, 120, 150) < kSettled_rad);
    CHECK(maxOf(conflict.dq, 100, 150) <= maxOf(conflict.dq, 0, 50));
    // Recovery: back to their own start-pose tips, converged within 60 steps.
    setTargets(d, tips0);
    const Phase back = runPhase(c, 60);
    CHECK(back.converged_at >= 0);
    CHECK(d.error_m < kConverged_m);
    CHECK_FALSE(d.stalled);
  }
}

TEST_CASE("targets jumping across the workspace: bounded steps, error falls after each jump, converges", "[ik][hard]") {
  // With the table. All five fingers keep the start pose's pattern; the hand is sent
  // between poses 0.5 to 0.6 m apart: left-front, right-back, high, and back again.
  WarningGuard guard;
  Context c = makeContext();
  IkData& d = *c.ikd;
  const Targets tips0 = startTips(c);
  auto shifted = [&](double dx, double dy, double dz) {
    Targets t = tips0;
    for (auto& p : t) p += Eigen::Vector3d(dx, dy, dz);
    return t;
  };
  const Targets A = shifted(0.12, -0.25, 0.06), B = shifted(-0.12, 0.25, 0.06), C = shifted(0.0, 0.0, 0.35);
  d.q = startPose();
  d.active.fill(true);
  constexpr int kHold = 40;  // steps per pose (0.8 s)
  SECTION("held poses") {
    const std::vector<const Targets*> seq = {&A, &B, &A, &C, &B, &C, &A};
    for (size_t j = 0; j < seq.size(); ++j) {
      INFO("jump " << j);
      setTargets(d, *seq[j]);
      const Phase ph = runPhase(c, kHold);
      if (j > 0) CHECK(ph.e0 > 0.3);  // a real jump
      CHECK(ph.max_ratio > 0.99);       // ...that drives some joint at its velocity limit
      CHECK(ph.stalls == 0);
      CHECK(ph.converged_at >= 0);
      CHECK(ph.converged_at < 20);
      CHECK(d.error_m < kConverged_m);
    }
  }
  SECTION("a target flipping every step, then held") {
    // The worst a jittery sender can do: A and B alternate each control step for 1 s.
    // Bounded (velocity, limits, finite) throughout; then B is held and reached.
    for (int k = 0; k < 50; ++k) {
      setTargets(d, k % 2 ? B : A);
      runPhase(c, 1);
    }
    setTargets(d, B);
    const Phase ph = runPhase(c, kHold);
    CHECK(ph.converged_at >= 0);
    CHECK(d.error_m < kConverged_m);
  }
}

namespace {

// The hand's reach along unit direction u from the start pose: all five targets are
// moved 1 m along u (far beyond reach) and the solver stretches the arm for 250 steps;
// the reach is how far the tips' centroid got along u.
double stretchReach(Context& c, const Targets& tips0, const Eigen::Vector3d& u) {
  IkData& d = *c.ikd;
  d.q = startPose();
  d.active.fill(true);
  for (size_t f = 0; f < kFingers; ++f) d.target[f] = tips0[f] + u;
  for (int step = 0; step < 250; ++step) ikStep(*c.ik, d, IkSettings{});
  Eigen::Vector3d moved = Eigen::Vector3d::Zero();
  for (size_t f = 0; f < kFingers; ++f) moved += (d.tip[f] - tips0[f]) / kFingers;
  return moved.dot(u);
}

// At the edge: from the start pose, all five targets at reach + delta along u for 200
// steps (runPhase's invariants every step), then back to the start-pose tips.
struct EdgeResult {
  Phase edge, back;
};
EdgeResult edgeAndBack(Context& c, const Targets& tips0, const Eigen::Vector3d& u, double dist) {
  IkData& d = *c.ikd;
  d.q = startPose();
  d.active.fill(true);
  for (size_t f = 0; f < kFingers; ++f) d.target[f] = tips0[f] + dist * u;
  EdgeResult r;
  r.edge = runPhase(c, 200);
  setTargets(d, tips0);
  r.back = runPhase(c, 80);
  return r;
}

// Palm roll "sane" at the edge: the roll task lives in the nullspace of the tips, which
// shrinks to nothing at full stretch, so the palm may tip, up to the level-0 roll limit
// (IkSettings::roll_limit_rad, 0.3 rad = 17 deg); a roll task pushing the wrong way or a
// blown-up step exceeds it. (Without the limit the hand rolls ~1 rad at the full
// outward stretch, 0.91 m, to gain 2-5 cm.)
constexpr double kEdgeRollMax_rad = 0.3;

}  // namespace

TEST_CASE("all five fingers at the edge of reach: bounded, within limits, palm sane, recovers", "[ik][hard]") {
  SceneSpec spec;
  spec.table = false;  // reach is about the arm; the self-collision check stays on
  Context c = makeContext(spec);
  IkData& d = *c.ikd;
  const Targets tips0 = startTips(c);
  struct Dir { const char* name; Eigen::Vector3d u; };
  const std::vector<Dir> dirs = {{"forward", Eigen::Vector3d(1, 0, 0)},
                                 {"outward", Eigen::Vector3d(0, -1, 0)},
                                 {"forward-outward", Eigen::Vector3d(1, -1, 0).normalized()}};
  for (const Dir& dir : dirs) {
    const double reach = stretchReach(c, tips0, dir.u);
    INFO(dir.name << ": reach " << reach << " m from the start-pose tips");
    REQUIRE(reach > 0.3);
    for (const double delta : {0.0, 0.02}) {  // at the reach found, and 2 cm beyond it
      INFO("delta " << delta);
      const EdgeResult r = edgeAndBack(c, tips0, dir.u, reach + delta);
      CHECK(d.rms_error_m <= r.back.e0);
      CHECK(r.edge.max_roll < kEdgeRollMax_rad);
      // Held at the edge: over the last 50 steps the error stays in a 1 mm band and
      // the motion does not grow (settling straight forward: the case below).
      CHECK(maxOf(r.edge.rms, 150, 200) - minOf(r.edge.rms, 150, 200) < 1e-3);
      CHECK(maxOf(r.edge.dq, 150, 200) <= maxOf(r.edge.dq, 0, 50));
      // Recovered: converged (tips and palm level) within 60 steps of the targets
      // coming back inside.
      CHECK(r.back.converged_at >= 0);
      CHECK(r.back.converged_at < 60);
      CHECK(d.error_m < kConverged_m);
      CHECK(std::abs(d.roll_rad) < kRollTol_rad);
    }
  }
}

// At the edge of reach straight forward the commanded pose settles. Before the avoidance
// task (issue 11) it never did: every step folded the thumb's middle phalanx into the
// palm (rh_thmiddle to rh_palm, forbidden), the stall fallback held the thumb and moved
// the rest, and the two alternated in a ~9-step limit cycle in which the wrist swung
// 0.04 rad a step. Now the pair is held at its minimum distance (level 0) and no step
// is refused.
TEST_CASE("edge of reach forward: the commanded pose settles instead of chattering", "[ik][hard]") {
  SceneSpec spec;
  spec.table = false;
  Context c = makeContext(spec);
  const Targets tips0 = startTips(c);
  const Eigen::Vector3d u(1, 0, 0);
  const double reach = stretchReach(c, tips0, u);
  const EdgeResult r = edgeAndBack(c, tips0, u, reach);
  INFO("largest step of the last 20 at the edge: " << maxOf(r.edge.dq, 180, 200) << " rad, stalls " << r.edge.stalls);
  CHECK(maxOf(r.edge.dq, 180, 200) < kSettled_rad);
}

// After the hand has been stretched forward-down to the edge of reach, bringing the
// targets back to the start-pose tips brings every finger back, for edge distances in
// 5 mm steps around the reach. Before issue 11 some left the thumb short for good: the
// arm and wrist came back in another posture, and from there every thumb step touched
// rh_thmiddle to rh_palm and was refused. Now the pair is kept apart (levels 0 and 3)
// and the thumb closes in past it.
TEST_CASE("edge of reach forward-down, then back: every finger recovers", "[ik][hard]") {
  SceneSpec spec;
  spec.table = false;
  Context c = makeContext(spec);
  IkData& d = *c.ikd;
  const Targets tips0 = startTips(c);
  const Eigen::Vector3d u = Eigen::Vector3d(1, 0, -0.5).normalized();
  const double reach = stretchReach(c, tips0, u);
  for (int k = -6; k <= 8; ++k) {
    const double delta = 0.005 * k;
    const EdgeResult r = edgeAndBack(c, tips0, u, reach + delta);
    INFO("reach " << reach << " + " << delta << ": thumb error " << (d.tip[kThumb] - tips0[kThumb]).norm()
                  << " m, stalled " << d.stalled);
    CHECK(r.edge.max_roll < kEdgeRollMax_rad);
    CHECK(r.back.converged_at >= 0);
    CHECK(d.error_m < kConverged_m);
  }
}

