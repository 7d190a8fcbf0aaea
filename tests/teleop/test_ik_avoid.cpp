// The IK's known world and its avoidance task (issue 11): fingertips meet the table
// instead of stalling, a thumb-palm self-contact at the edge of reach settles, stalls
// are rare on random targets near the table, and avoidance never costs a reachable
// target its accuracy (priority).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>

#include "mujoco_fixture.h"

using namespace sticky::teleop;
namespace mj = sticky::mj;
using sticky::teleop::test::Context;
using sticky::teleop::test::makeContext;

namespace {

using Vars = std::array<double, kVars>;

// The solver as it was before issue 11: no avoidance, no posture, no roll limit, no
// per-level bound, and the stall fallbacks (the module README's measured comparison).
IkSettings preWave() {
  IkSettings s;
  s.avoidance = false;
  s.posture_gain = 0;
  s.roll_limit_rad = M_PI;
  s.stall_fallback = true;
  s.bound_each_level = false;
  return s;
}

Vars randomVars(std::mt19937& rng, const IkModel& k, double spread_arm, double spread_hand) {
  Vars q = startPose();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < kVars; ++i) {
    const double s = i < kArmVars + kWristVars ? spread_arm : spread_hand;
    q[i] = std::min(k.hi[i] - 0.02, std::max(k.lo[i] + 0.02, q[i] + s * u(rng)));
  }
  return q;
}

// A pinch recorded from a scenario: the IK's pose, and the thumb and index targets
// (the only active fingers).
void startPinch(IkData& d, const Vars& q, const Eigen::Vector3d& thumb, const Eigen::Vector3d& index) {
  d.q = q;
  d.active.fill(false);
  d.active[0] = d.active[1] = true;
  d.target[0] = thumb;
  d.target[1] = index;
}

double maxAbsDiff(const Vars& a, const Vars& b, size_t from, size_t to) {
  double r = 0;
  for (size_t i = from; i < to; ++i) r = std::max(r, std::abs(a[i] - b[i]));
  return r;
}

// Deepest penetration (positive metres) of any robot geom into geom `g` at vars, by
// MuJoCo's own collision on the full scene (the IK's model is the robot's geoms).
double deepestInto(const Context& c, const IkModel& k, const Vars& vars, int g) {
  mj::DataPtr d(mj_makeData(c.m.get()));
  setRobotPose(c.m.get(), d.get(), k.view, vars.data());
  double deepest = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    if (con.geom1 == g || con.geom2 == g) deepest = std::max(deepest, -con.dist);
  }
  return deepest;
}

// The fingertip-vs-table distance: the surface pair of finger f's distal with the top.
double tipTableDistance(const Context& c, IkData& d, int f, int table_top) {
  IkSettings wide;
  wide.avoid_activation_m = 0.2;
  ikForward(*c.ik, d, d.q.data());
  const int n = ikNearPairs(*c.ik, d, wide);
  double best = 1e300;
  for (int i = 0; i < n; ++i) {
    const ProxPair& pr = c.ik->prox_pairs[static_cast<size_t>(d.near[static_cast<size_t>(i)].pair)];
    const int ga = c.ik->prox[static_cast<size_t>(pr.a)].geom, gb = c.ik->prox[static_cast<size_t>(pr.b)].geom;
    if (pr.surface && gb == table_top && c.ik->view.geom_finger[static_cast<size_t>(ga)] == f)
      best = std::min(best, d.near[static_cast<size_t>(i)].dist);
  }
  return best;
}

}  // namespace

TEST_CASE("a fingertip target 1 cm below the table: the tip settles on the top, no long stall, nothing in the table",
          "[ik][avoid]") {
  Context c = makeContext();  // with the table
  IkData& d = *c.ikd;
  const int table_top = mj_name2id(c.m.get(), mjOBJ_GEOM, "table_top");
  const int table = mj_name2id(c.m.get(), mjOBJ_SITE, "table_center");
  const double top_z = c.d->site_xpos[3 * table + 2];
  for (int f = 0; f < kFingers; ++f) {
    INFO(fingerName(f));
    d.q = startPose();
    ikForward(*c.ik, d, d.q.data());
    d.active.fill(false);
    d.active[static_cast<size_t>(f)] = true;
    d.target[static_cast<size_t>(f)] = d.tip[static_cast<size_t>(f)];
    d.target[static_cast<size_t>(f)].z() = top_z - 0.01;
    int run = 0, longest = 0;
    for (int step = 0; step < 100; ++step) {  // 2 s
      ikStep(*c.ik, d, IkSettings{});
      run = d.stalled ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    CHECK(longest * 0.02 <= 0.1 + 1e-9);
    // On the surface: the distal within 1 mm of the top (the level-0 tolerance is 0.5 mm,
    // plus what the linearisation leaves), the tip site no deeper than its target.
    const double gap = tipTableDistance(c, d, f, table_top);
    CHECK(std::abs(gap) < 1e-3);
    CHECK(d.tip[static_cast<size_t>(f)].z() > top_z - 0.01);
    // No link of the IK's model (the robot's geoms) goes into the table by over 1 mm.
    CHECK(deepestInto(c, *c.ik, d.q, table_top) < 1e-3);
  }
}

TEST_CASE("a thumb-palm self-contact at the edge of reach resolves within 20 steps and stays still",
          "[ik][avoid]") {
  // Straight forward at the edge of reach the thumb's middle phalanx meets the palm
  // (the pair that made the pre-wave solver chatter). From the first step the pair is
  // at its minimum distance on, within 20 control steps no step stalls and the wrist
  // and palm roll change less than 0.005 rad a step.
  SceneSpec spec;
  spec.table = false;
  Context c = makeContext(spec);
  IkData& d = *c.ikd;
  const int palm = mj_name2id(c.m.get(), mjOBJ_GEOM, "rh_palm");
  const int thmiddle = mj_name2id(c.m.get(), mjOBJ_GEOM, "rh_thmiddle");
  REQUIRE(palm >= 0);
  REQUIRE(thmiddle >= 0);
  ikForward(*c.ik, d, startPose().data());
  const auto tips0 = d.tip;
  const IkSettings s;
  // The reach: all five targets 1 m ahead for 250 steps; how far the tips' centroid got.
  const Eigen::Vector3d u(1, 0, 0);
  d.q = startPose();
  d.active.fill(true);
  for (size_t f = 0; f < kFingers; ++f) d.target[f] = tips0[f] + u;
  for (int step = 0; step < 250; ++step) ikStep(*c.ik, d, s);
  double reach = 0;
  for (size_t f = 0; f < kFingers; ++f) reach += (d.tip[f] - tips0[f]).dot(u) / kFingers;
  d.q = startPose();
  for (size_t f = 0; f < kFingers; ++f) d.target[f] = tips0[f] + reach * u;
  int contact_at = -1;
  std::vector<Vars> qs;
  std::vector<double> rolls;
  std::vector<bool> stalls;
  for (int step = 0; step < 200; ++step) {
    ikStep(*c.ik, d, s);
    qs.push_back(d.q);
    rolls.push_back(d.roll_rad);
    stalls.push_back(d.stalled);
    for (int i = 0; i < d.near_pairs && contact_at < 0; ++i) {
      const NearPair& np = d.near[static_cast<size_t>(i)];
      const ProxPair& pr = c.ik->prox_pairs[static_cast<size_t>(np.pair)];
      const int ga = c.ik->prox[static_cast<size_t>(pr.a)].geom, gb = c.ik->prox[static_cast<size_t>(pr.b)].geom;
      if (((ga == palm && gb == thmiddle) || (ga == thmiddle && gb == palm)) && np.dist < s.avoid_min_m + 1e-4)
        contact_at = step;
    }
  }
  INFO("the pair reached its minimum distance at step " << contact_at);
  REQUIRE(contact_at >= 0);
  REQUIRE(contact_at + 21 < 200);
  for (size_t k = static_cast<size_t>(contact_at) + 20; k < qs.size(); ++k) {
    INFO("step " << k);
    CHECK_FALSE(stalls[k]);
    CHECK(maxAbsDiff(qs[k], qs[k - 1], kArmVars, kArmVars + kWristVars) < 0.005);
    CHECK(std::abs(rolls[k] - rolls[k - 1]) < 0.005);
  }
}

TEST_CASE("random reachable 5-finger targets near the table: stalls a quarter of the pre-wave solver's or fewer",
          "[ik][avoid]") {
  // 1000 seeded goals: random poses around the start pose, lowered towards the table,
  // kept when collision-free with the lowest fingertip site within 3 cm of the top;
  // all five tips sent to the goal's tips from the start pose for 60 steps (1.2 s).
  Context c = makeContext();  // with the table
  IkData& d = *c.ikd;
  const int table = mj_name2id(c.m.get(), mjOBJ_SITE, "table_center");
  const double top_z = c.d->site_xpos[3 * table + 2];
  std::mt19937 rng(1100);
  std::vector<std::array<Eigen::Vector3d, kFingers>> goals;
  while (goals.size() < 1000) {
    Vars q = randomVars(rng, *c.ik, 0.15, 0.35);
    ikForward(*c.ik, d, q.data());
    double low = 1e300;
    for (const auto& t : d.tip) low = std::min(low, t.z());
    if (low - top_z > 0.03 || low < top_z) continue;
    const auto tips = d.tip;
    if (ikForbiddenContacts(*c.ik, d, q.data(), d.cand_contacts) > 0) continue;
    goals.push_back(tips);
  }
  struct Tally { long stalled = 0, steps = 0; double err_sum = 0; int met = 0; };
  auto run = [&](const IkSettings& s) {
    Tally t;
    for (const auto& g : goals) {
      d.q = startPose();
      d.active.fill(true);
      for (size_t f = 0; f < kFingers; ++f) d.target[f] = g[f];
      for (int step = 0; step < 60; ++step) {
        ikStep(*c.ik, d, s);
        t.stalled += d.stalled ? 1 : 0;
        ++t.steps;
      }
      t.err_sum += d.error_m;
      t.met += d.error_m < 5e-4 ? 1 : 0;
    }
    return t;
  };
  const Tally now = run(IkSettings{}), before = run(preWave());
  const double f_now = double(now.stalled) / now.steps, f_before = double(before.stalled) / before.steps;
  WARN("stalled steps: " << 100 * f_now << "% (pre-wave " << 100 * f_before << "%); mean final worst-tip error "
                         << 1e3 * now.err_sum / 1000 << " mm (pre-wave " << 1e3 * before.err_sum / 1000
                         << " mm); within 0.5 mm: " << now.met << "/1000 (pre-wave " << before.met << ")");
  REQUIRE(before.stalled > 0);  // the set does hold hard cases
  CHECK(f_now <= 0.25 * f_before);
}

TEST_CASE("priority holds: with avoidance on, a reachable target is met within 1 mm of the error without it",
          "[ik][avoid]") {
  // Reachable goals (poses around the start pose with no forbidden contact and no link
  // in the table); from the start pose, 80 steps with the avoidance levels and without.
  Context c = makeContext();
  IkData& d = *c.ikd;
  const int table_top = mj_name2id(c.m.get(), mjOBJ_GEOM, "table_top");
  std::mt19937 rng(4242);
  IkSettings off;
  off.avoidance = false;
  off.posture_gain = 0;
  int trials = 0;
  while (trials < 60) {
    const Vars q = randomVars(rng, *c.ik, 0.12, 0.3);
    if (ikForbiddenContacts(*c.ik, d, q.data(), d.cand_contacts) > 0) continue;
    ikForward(*c.ik, d, q.data());
    if (std::abs(ikPalmRoll(*c.ik, d)) > 0.2) continue;  // within the roll limit
    const auto goal = d.tip;
    // Reachable in the known world: no fingertip in the table either (the pre-wave rule
    // let tips go through it; the surface pairs now stop them on the top).
    if (deepestInto(c, *c.ik, q, table_top) > 0) continue;
    ++trials;
    const int mask = 1 + trials % 31;
    auto solve = [&](const IkSettings& s) {
      d.q = startPose();
      for (size_t f = 0; f < kFingers; ++f) {
        d.active[f] = (mask >> f) & 1;
        d.target[f] = goal[f];
      }
      for (int step = 0; step < 80; ++step) ikStep(*c.ik, d, s);
      return d.error_m;
    };
    const double e_off = solve(off), e_on = solve(IkSettings{});
    INFO("trial " << trials << " mask " << mask << ": error " << e_on << " m with avoidance, " << e_off << " without");
    CHECK(e_on <= e_off + 1e-3);
  }
}

TEST_CASE("a pinch held at full reach with the palm roll at its limit keeps following its targets",
          "[ik][avoid]") {
  // The IK's own pose (27 variables) and the thumb and index targets 8.54 s into a
  // watching operator's screwdriver pick-and-place (seed 3), as the carry began: both
  // wrist joints at their limits, the palm roll 0.22 rad, the targets 3 cm toward -y
  // and 4.6 cm above the thumb. Following them brings the roll to its 0.3 rad limit
  // within the first step, where level 0 holds it. Then the targets move on toward -y
  // at the carry's 0.1 m/s. Without the retry every later trial step is refused (the
  // palm-roll level, whose row level 0 already holds, leaks a full-speed move against
  // the tips), so the pose stops changing and the error grows without a stall: only
  // the refused iterations report it.
  Context c = makeContext();
  IkData& d = *c.ikd;
  const bool retry = GENERATE(true, false);
  INFO("retry_without_roll " << retry);
  const Eigen::Vector3d thumb0(0.94416, -0.32740, 0.788), index0(0.97418, -0.31968, 0.788);
  startPinch(d,
             {0.7876, 0.5491, -0.5157, -1.2054, -0.8174, -0.2596, 0.0992, 0.1745, -0.6981,
              0.7772, 0.0000, 0.2094, 0.3851, 1.5708, -0.3491, -0.2618, 1.5708, 0.0000,
              0.4500, 0.2000, 0.0000, 0.4500, 0.2000, 0.0000, 0.0000, 0.4500, 0.2000},
             thumb0, index0);
  IkSettings s;
  s.retry_without_roll = retry;
  const Vars q0 = d.q;
  ikForward(*c.ik, d, d.q.data());
  const double roll_start = std::abs(ikPalmRoll(*c.ik, d));
  double worst_late = 0, roll_max = 0, roll_first = 0;
  int dropped = 0, refused_steps = 0;
  for (int step = 0; step < 100; ++step) {  // 2 s at 50 Hz: the targets travel 0.2 m
    const Eigen::Vector3d v(0, -0.1 * 0.02 * step, 0);
    d.target[0] = thumb0 + v;
    d.target[1] = index0 + v;
    ikStep(*c.ik, d, s);
    REQUIRE(std::isfinite(d.error_m));
    if (step == 0) roll_first = std::abs(d.roll_rad);
    roll_max = std::max(roll_max, std::abs(d.roll_rad));
    dropped += d.roll_dropped;
    refused_steps += d.refused > 0 ? 1 : 0;
    CHECK_FALSE(d.stalled);
    if (step >= 50) worst_late = std::max(worst_late, d.error_m);
  }
  INFO("the arm moved " << maxAbsDiff(d.q, q0, 0, kArmVars) << " rad; worst tip error over the last second "
                        << worst_late << " m; palm roll " << roll_start << " rad at the start, " << roll_first
                        << " rad after the first step, at most "
                        << roll_max << " rad; " << dropped << " iterations without the palm-roll level; "
                        << refused_steps << " of 100 steps ended refused");
  if (retry) {
    CHECK(maxAbsDiff(d.q, q0, 0, kArmVars) > 0.05);
    CHECK(worst_late < 0.03);
    CHECK(dropped > 0);  // the retry is what moved it
    // The roll, within its limit at the start, is never taken past it.
    CHECK(roll_max <= std::max(roll_start, s.roll_limit_rad) + 1e-9);
  } else {
    // The freeze as it was: no stall, yet after its first step the hand does not
    // follow; the refused iterations are what report it.
    CHECK(worst_late > 0.1);
    CHECK(refused_steps > 90);
  }
}

TEST_CASE("a thumb wedged under the palm at the table lifts free when level 0's holds are released",
          "[ik][avoid]") {
  // The IK's own pose and the thumb and index targets 22 s into a watching operator's
  // screwdriver pick-and-place (seed 14), as the lift after the grasp began: the thumb
  // tip under the palm (0.36 mm from it and 0.42 mm from the index knuckle), the thumb
  // hub and middle phalanx 0.27-0.42 mm above the table, the little fingertip 0.2 mm
  // into it; all just inside their minimum distance (0.5 mm; 0 for a tip on the table).
  // The targets sit 5 cm above the tips. Level 0 holds each such pair at its distance,
  // an equality that also forbids the lift that would free it, so every trial fails;
  // without the retry the hand never moves again, with no stall.
  Context c = makeContext();
  IkData& d = *c.ikd;
  const bool retry = GENERATE(true, false);
  INFO("retry_release_held " << retry);
  startPinch(d,
             {0.598753, 1.919900, -0.330122, -0.199228, -0.396618, 1.131019, 0.620226, -0.523599, -0.698132,
              0.745981, 0.886809, -0.209440, 0.290555, 1.562644, 0.349066, -0.261799, 1.570800, 0.0,
              0.45, 0.2, 0.0, 0.45, 0.2, 0.0, 0.0, 0.45, 0.2},
             Eigen::Vector3d(0.980617, -0.271332, 0.727), Eigen::Vector3d(0.985415, -0.289717, 0.727));
  IkSettings s;
  s.retry_release_held = retry;
  const Vars q0 = d.q;
  ikForward(*c.ik, d, d.q.data());
  const double e0 = std::max((d.target[0] - d.tip[0]).norm(), (d.target[1] - d.tip[1]).norm());
  REQUIRE(e0 > 0.04);
  int released = 0, refused_steps = 0;
  double closest_inside = 0;  // deepest any pair goes inside its minimum after a step, m
  for (int step = 0; step < 50; ++step) {  // 1 s at 50 Hz
    ikStep(*c.ik, d, s);
    REQUIRE(std::isfinite(d.error_m));
    CHECK_FALSE(d.stalled);
    released += d.held_released;
    refused_steps += d.refused > 0 ? 1 : 0;
    CHECK(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) == 0);
    ikForward(*c.ik, d, d.q.data());
    const int nn = ikNearPairs(*c.ik, d, s);
    for (int i = 0; i < nn; ++i)
      closest_inside = std::min(closest_inside, d.near[static_cast<size_t>(i)].dist - d.near[static_cast<size_t>(i)].min_dist);
  }
  INFO("error " << e0 << " m at the start, " << d.error_m << " m after 1 s; " << released
                << " iterations with the holds released; " << refused_steps << " of 50 steps ended refused; "
                << "deepest inside a minimum " << closest_inside << " m");
  if (retry) {
    CHECK(d.error_m < 1e-4);
    CHECK(released > 0);  // the retry is what freed it
    CHECK(refused_steps <= 2);
    // Released, a pair inside its minimum joins level 0 as soon as the step would take
    // it deeper: none goes deeper than the start's 0.23 mm.
    CHECK(closest_inside > -2.5e-4);
  } else {
    CHECK(d.error_m > 0.04);
    CHECK(refused_steps == 50);
    CHECK(maxAbsDiff(d.q, q0, 0, kVars) < 1e-12);  // frozen
  }
}

TEST_CASE("a forearm lying along the table top does not turn about its closest point into it", "[ik][avoid]") {
  // The IK's pose and the thumb and index targets 17.6 s into a watching operator's
  // screwdriver pick-and-place (seed 14, with the retry above): the forearm's capsule
  // lies along the table top, its core's ends 0.45 and 1.0 mm above it (its minimum
  // distance is 0.5 mm). With the closest point alone, level 0 holds the lower end and
  // the step turns the forearm about it: the other end goes 2.3 mm into the table, the
  // §3.4 check refuses the step, and the hand stalled for 12.9 s. With both ends as
  // pairs of their own (IkSettings::avoid_witnesses) neither end goes in.
  Context c = makeContext();
  IkData& d = *c.ikd;
  const bool witnesses = GENERATE(true, false);
  INFO("avoid_witnesses " << witnesses);
  startPinch(d,
             {0.827609, 1.705646, -0.066084, -0.484829, -0.736396, 1.388976, 0.626493, -0.339209, -0.383238,
              0.009920, 1.075941, -0.006742, 0.189480, 0.733646, 0.156934, 1.352087, 0.411160, 0.0,
              0.45, 0.2, 0.0, 0.45, 0.2, 0.0, 0.0, 0.45, 0.2},
             Eigen::Vector3d(0.968163, -0.274182, 0.671), Eigen::Vector3d(0.975505, -0.291706, 0.671));
  IkSettings s;
  s.avoid_witnesses = witnesses;
  const int forearm = mj_name2id(c.m.get(), mjOBJ_GEOM, "rh_forearm");
  const int table_top = mj_name2id(c.m.get(), mjOBJ_GEOM, "table_top");
  const int table = mj_name2id(c.m.get(), mjOBJ_SITE, "table_center");
  const double top_z = c.d->site_xpos[3 * table + 2];
  const ProxGeom* g = nullptr;
  for (const ProxGeom& x : c.ik->prox)
    if (x.geom == forearm) g = &x;
  REQUIRE(g != nullptr);
  REQUIRE(g->kind == ProxGeom::kSegment);
  // Heights of the forearm capsule's two core ends above the table top, less its radius.
  auto ends = [&]() {
    ikForward(*c.ik, d, d.q.data());
    const size_t n = static_cast<size_t>(g->node);
    const Eigen::Vector3d mid = d.p[n] + d.R[n] * g->pos_local;
    const Eigen::Vector3d axis = (d.R[n] * g->rot_local).col(2);
    const double h0 = mid.z() - g->half_len * axis.z() - g->radius - top_z;
    const double h1 = mid.z() + g->half_len * axis.z() - g->radius - top_z;
    return std::make_pair(std::min(h0, h1), std::max(h0, h1));
  };
  const auto start = ends();
  REQUIRE(start.first > 4e-4);
  REQUIRE(start.second < 1.1e-3);
  const double e0 = std::max((d.target[0] - d.tip[0]).norm(), (d.target[1] - d.tip[1]).norm());
  int stalled = 0;
  double lowest = start.first;
  for (int step = 0; step < 25; ++step) {  // 0.5 s
    ikStep(*c.ik, d, s);
    stalled += d.stalled ? 1 : 0;
    lowest = std::min(lowest, ends().first);
  }
  INFO("ends " << start.first << " and " << start.second << " m above the top at the start; lowest end "
               << lowest << " m; " << stalled << " of 25 steps stalled; error " << e0 << " -> " << d.error_m << " m");
  if (witnesses) {
    CHECK(stalled == 0);
    CHECK(lowest > 2.5e-4);  // held within level 0's tolerance of its 0.5 mm minimum
    CHECK(d.error_m < 0.5 * e0);
    CHECK(deepestInto(c, *c.ik, d.q, table_top) == 0.0);
  } else {
    // Refused from the first step: the thesis's rule, and the hand never moves.
    CHECK(stalled == 25);
    CHECK(d.error_m == Approx(e0).margin(1e-9));
  }
}

TEST_CASE("the retry with the holds released never takes the thumb into the palm", "[ik][avoid]") {
  // The IK's pose and targets 19.9 s into a watching operator's screwdriver
  // pick-and-place (seed 21), as the hand withdrew: the thumb's middle phalanx 0.5 mm
  // from the palm, its tip 0.5 mm from the middle and ring fingers' proximal phalanges,
  // the targets 5 cm away. Every plain solve is refused. The retry's unchecked steps
  // drove the thumb 2.6 mm into the palm and 3.8 mm into the ring finger, so the §3.4
  // check refused the step: a stall (3.4 s in that run). Checked against the IK's own
  // distances (ik_solve.cpp nearDeepened), the hand stays clear and does not stall.
  // (It stays still too: no step from here lowers the tip error.)
  Context c = makeContext();
  IkData& d = *c.ikd;
  startPinch(d,
             {1.100591, 0.009634, -0.218394, -1.626124, -1.213805, 0.418649, 1.386715, -0.230227, -0.496525,
              0.983563, 1.022040, 0.209440, 0.698132, -0.223836, -0.219212, 0.597766, 0.0, 0.0,
              0.45, 0.2, 0.0, 0.45, 0.2, 0.0, 0.0, 0.45, 0.2},
             Eigen::Vector3d(0.765782, -0.679255, 0.71), Eigen::Vector3d(0.853175, -0.654553, 0.71));
  const IkSettings s;
  ikForward(*c.ik, d, d.q.data());
  const double e0 = std::max((d.target[0] - d.tip[0]).norm(), (d.target[1] - d.tip[1]).norm());
  REQUIRE(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) == 0);
  int stalled = 0, tries = 0;
  for (int step = 0; step < 50; ++step) {
    ikStep(*c.ik, d, s);
    stalled += d.stalled ? 1 : 0;
    tries += d.release_tries;
    CHECK(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) == 0);
  }
  INFO("error " << e0 << " -> " << d.error_m << " m; " << stalled << " of 50 steps stalled; " << tries
                << " solves with the holds released");
  CHECK(tries >= 50);  // the retry runs on every step here: it is what the test is about
  CHECK(stalled == 0);
}

TEST_CASE("a reachable target is met with no refused iteration", "[ik][avoid]") {
  Context c = makeContext();
  IkData& d = *c.ikd;
  const IkSettings s;
  d.q = startPose();
  ikForward(*c.ik, d, d.q.data());
  const Eigen::Vector3d tip0 = d.tip[1];
  d.active.fill(false);
  d.active[1] = true;
  d.target[1] = tip0 + Eigen::Vector3d(0.02, -0.01, 0.01);
  int refused = 0;
  for (int step = 0; step < 50; ++step) {
    ikStep(*c.ik, d, s);
    refused += d.refused;
  }
  CHECK(d.error_m < 1e-4);
  CHECK(refused == 0);
}
