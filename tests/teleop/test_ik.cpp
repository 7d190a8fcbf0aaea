// Whole-tree IK: kinematics identities (own FK = MuJoCo, Jacobian = finite differences
// = mj_jacSite) and the behaviours of thesis §3.4 (convergence with the palm level,
// monotone error, zero motion at the goal, bounded steps and no NaN near singularities
// and for unreachable targets, limits, collisions).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "mujoco_fixture.h"
#include "teleop/ik_geometry.h"
#include "teleop/teleop_app.h"

using namespace sticky::teleop;
namespace mj = sticky::mj;
using sticky::teleop::test::Context;
using sticky::teleop::test::makeContext;
using sticky::teleop::test::WarningGuard;

namespace {

// Own FK and MuJoCo compose the same rotations in a different order: agreement to
// rounding (1e-10 m over a 1.5 m tree).
constexpr double kFkTol_m = 1e-10;
// The brief's Jacobian check: central differences with h = 1e-6 have truncation error
// ~h^2 |d3x/dq3| ~ 1e-12 and rounding ~eps/h ~ 1e-10; 1e-6 leaves a wide margin.
constexpr double kJacTol = 1e-6;
// Convergence goals of issue 4: 0.5 mm within 50 control steps, palm roll within 2 deg.
constexpr double kConverged_m = 5e-4;
const double kRollTol_rad = 2.0 * M_PI / 180.0;
// Monotonicity: the RMS error may not rise by more than rounding.
constexpr double kMonotoneSlack_m = 1e-12;

std::array<double, kVars> randomVars(std::mt19937& rng, const IkModel& k, double spread_arm,
                                     double spread_hand) {
  std::array<double, kVars> q = startPose();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < kVars; ++i) {
    const double s = i < kArmVars + kWristVars ? spread_arm : spread_hand;
    q[i] = std::min(k.hi[i] - 0.02, std::max(k.lo[i] + 0.02, q[i] + s * u(rng)));
  }
  return q;
}

bool allFinite(const IkData& d) {
  for (double x : d.q)
    if (!std::isfinite(x)) return false;
  for (const auto& t : d.tip)
    if (!t.allFinite()) return false;
  return std::isfinite(d.error_m) && std::isfinite(d.roll_rad);
}

double maxStepRatio(const IkModel& k, const std::array<double, kVars>& a,
                    const std::array<double, kVars>& b, double dt) {
  double r = 0;
  for (size_t i = 0; i < kVars; ++i) r = std::max(r, std::abs(b[i] - a[i]) / (k.vmax[i] * dt));
  return r;
}

}  // namespace

TEST_CASE("own tree FK matches MuJoCo's sites and palm frame", "[ik]") {
  Context c = makeContext();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const auto q = randomVars(rng, *c.ik, 1.0, 1.0);
    varsToQpos(c.ik->view, q.data(), c.d->qpos);
    mj_kinematics(c.m.get(), c.d.get());
    ikForward(*c.ik, *c.ikd, q.data());
    for (size_t f = 0; f < kFingers; ++f)
      CHECK((c.ikd->tip[f] - Eigen::Vector3d(c.d->site_xpos + 3 * c.ik->view.tip_site[f])).norm() < kFkTol_m);
    const int palm = c.ik->view.palm_body;
    CHECK(std::abs(std::sin(ikPalmRoll(*c.ik, *c.ikd)) - c.d->xmat[9 * palm + 6]) < 1e-12);
  }
}

TEST_CASE("fingertip and roll Jacobians agree with finite differences and mj_jacSite", "[ik]") {
  Context c = makeContext();
  std::mt19937 rng(11);
  Eigen::MatrixXd J(3 * kFingers, kVars), Jfd(3 * kFingers, kVars);
  Eigen::RowVectorXd J2(kVars), J2fd(kVars);
  for (int trial = 0; trial < 5; ++trial) {
    const auto q = randomVars(rng, *c.ik, 0.8, 0.8);
    ikForward(*c.ik, *c.ikd, q.data());
    ikJacobian(*c.ik, *c.ikd, J);
    ikRollJacobian(*c.ik, *c.ikd, J2);
    const double h = 1e-6;
    for (int v = 0; v < kVars; ++v) {
      auto qp = q, qm = q;
      qp[static_cast<size_t>(v)] += h;
      qm[static_cast<size_t>(v)] -= h;
      ikForward(*c.ik, *c.ikd, qp.data());
      Eigen::VectorXd tp(3 * kFingers), tm(3 * kFingers);
      for (int f = 0; f < kFingers; ++f) tp.segment<3>(3 * f) = c.ikd->tip[static_cast<size_t>(f)];
      const double rp = std::sin(ikPalmRoll(*c.ik, *c.ikd));
      ikForward(*c.ik, *c.ikd, qm.data());
      for (int f = 0; f < kFingers; ++f) tm.segment<3>(3 * f) = c.ikd->tip[static_cast<size_t>(f)];
      const double rm = std::sin(ikPalmRoll(*c.ik, *c.ikd));
      Jfd.col(v) = (tp - tm) / (2 * h);
      J2fd(v) = v < kArmVars ? (rp - rm) / (2 * h) : 0.0;  // J2 is over the arm joints only
    }
    CHECK((J - Jfd).cwiseAbs().maxCoeff() < kJacTol);
    CHECK((J2 - J2fd).cwiseAbs().maxCoeff() < kJacTol);
    // MuJoCo's Jacobian of the same sites, coupled dofs summed into one column.
    varsToQpos(c.ik->view, q.data(), c.d->qpos);
    mj_forward(c.m.get(), c.d.get());
    const int nv = c.m->nv;
    std::vector<double> jac(static_cast<size_t>(3 * nv));
    for (int f = 0; f < kFingers; ++f) {
      mj_jacSite(c.m.get(), c.d.get(), jac.data(), nullptr, c.ik->view.tip_site[static_cast<size_t>(f)]);
      for (int v = 0; v < kVars; ++v) {
        const size_t vi = static_cast<size_t>(v);
        for (int r = 0; r < 3; ++r) {
          double col = jac[static_cast<size_t>(r * nv + c.m->jnt_dofadr[c.ik->view.joint1[vi]])];
          if (c.ik->view.joint2[vi] >= 0)
            col += jac[static_cast<size_t>(r * nv + c.m->jnt_dofadr[c.ik->view.joint2[vi]])];
          CHECK(std::abs(col - J(3 * f + r, v)) < 1e-9);
        }
      }
    }
  }
}

TEST_CASE("random reachable targets converge within 50 steps, palm level, error never rising", "[ik]") {
  // No table: this is about the solver; the collision check still guards self-contact.
  SceneSpec spec;
  spec.table = false;
  Context c = makeContext(spec);
  const IkSettings s;
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> subset(1, 31);
  int trials = 0;
  while (trials < 30) {
    const auto goal = randomVars(rng, *c.ik, 0.12, 0.3);
    ikForward(*c.ik, *c.ikd, goal.data());
    if (std::abs(ikPalmRoll(*c.ik, *c.ikd)) > 0.5 * kRollTol_rad) continue;  // level goals only
    std::array<Eigen::Vector3d, kFingers> targets = c.ikd->tip;
    if (ikForbiddenContacts(*c.ik, *c.ikd, goal.data(), c.ikd->cand_contacts) > 0) continue;
    ++trials;
    const int mask = subset(rng);
    IkData& d = *c.ikd;
    d.q = startPose();
    for (size_t f = 0; f < kFingers; ++f) {
      d.active[f] = (mask >> f) & 1;
      d.target[f] = targets[f];
    }
    INFO("trial " << trials << " mask " << mask);
    double prev = std::numeric_limits<double>::infinity();
    for (int step = 0; step < 50; ++step) {
      const auto q_before = d.q;
      ikStep(*c.ik, d, s);
      REQUIRE(allFinite(d));
      CHECK(d.rms_error_m <= prev + kMonotoneSlack_m);
      CHECK(maxStepRatio(*c.ik, q_before, d.q, s.dt_s) <= 1.0 + 1e-9);
      prev = d.rms_error_m;
    }
    CHECK(d.error_m < kConverged_m);
    CHECK(std::abs(d.roll_rad) < kRollTol_rad);
    CHECK_FALSE(d.stalled);
  }
}

TEST_CASE("targets already met give exactly zero motion", "[ik]") {
  Context c = makeContext();
  IkData& d = *c.ikd;
  d.q = startPose();
  ikForward(*c.ik, d, d.q.data());
  for (size_t f = 0; f < kFingers; ++f) {
    d.active[f] = true;
    d.target[f] = d.tip[f];
  }
  for (int i = 0; i < 5; ++i) ikStep(*c.ik, d, IkSettings{});
  CHECK(d.q == startPose());
  CHECK(d.error_m == 0.0);
}

TEST_CASE("outstretched (singular) arm and unreachable targets: bounded steps, no NaN", "[ik]") {
  SceneSpec spec;
  spec.table = false;
  Context c = makeContext(spec);
  const IkSettings s;
  IkData& d = *c.ikd;
  SECTION("arm straight out at q = 0, targets far beyond reach") {
    d.q.fill(0.0);
    for (size_t f = 0; f < kFingers; ++f) {
      d.active[f] = true;
      d.target[f] = Eigen::Vector3d(0.1 + 0.02 * static_cast<double>(f), -3.0, 1.2);
    }
  }
  SECTION("arm straight out, targets back towards the shoulder (through the singularity)") {
    d.q.fill(0.0);
    for (size_t f = 0; f < kFingers; ++f) {
      d.active[f] = true;
      d.target[f] = Eigen::Vector3d(0.15, -0.9 - 0.01 * static_cast<double>(f), 1.2);
    }
  }
  SECTION("from the start pose, targets 3 m away") {
    d.q = startPose();
    for (size_t f = 0; f < kFingers; ++f) {
      d.active[f] = true;
      d.target[f] = Eigen::Vector3d(3.0, -0.35 + 0.02 * static_cast<double>(f), 0.7);
    }
  }
  ikForward(*c.ik, d, d.q.data());
  double e0 = 0;  // RMS error at the start (the measure the solver never lets rise)
  for (size_t f = 0; f < kFingers; ++f) e0 += (d.target[f] - d.tip[f]).squaredNorm();
  e0 = std::sqrt(e0 / kFingers);
  std::vector<double> err;
  for (int step = 0; step < 250; ++step) {
    const auto before = d.q;
    ikStep(*c.ik, d, s);
    REQUIRE(allFinite(d));
    CHECK(maxStepRatio(*c.ik, before, d.q, s.dt_s) <= 1.0 + 1e-9);
    for (size_t i = 0; i < kVars; ++i) {
      CHECK(d.q[i] >= c.ik->lo[i] - 1e-12);
      CHECK(d.q[i] <= c.ik->hi[i] + 1e-12);
    }
    err.push_back(d.rms_error_m);
  }
  CHECK(err.back() <= e0);                               // moved towards the targets
  // ...and nearly stopped: at most a creep along the reach boundary (fingers whose
  // contact stalled held, the rest re-solved), under 0.25 mm per step at the end.
  CHECK(std::abs(err[249] - err[229]) < 5e-3);
}

TEST_CASE("non-finite targets are ignored, never propagated", "[ik]") {
  Context c = makeContext();
  IkData& d = *c.ikd;
  d.active.fill(true);
  for (auto& t : d.target) t = Eigen::Vector3d(std::nan(""), 0, 0);
  ikStep(*c.ik, d, IkSettings{});
  CHECK(allFinite(d));
  CHECK(d.q == startPose());
}

TEST_CASE("a start outside a joint limit recovers at the velocity limit", "[ik]") {
  Context c = makeContext();
  const IkSettings s;
  IkData& d = *c.ikd;
  const size_t B = 5, WRJ1 = 8, FF3 = 15;
  d.q = startPose();
  ikForward(*c.ik, d, d.q.data());
  for (size_t f = 0; f < kFingers; ++f) {
    d.active[f] = true;
    d.target[f] = d.tip[f];
  }
  d.q[B] = c.ik->hi[B] + 0.25;      // arm joint B 0.25 rad past its upper limit
  d.q[WRJ1] = c.ik->hi[WRJ1] + 0.2; // wrist past its limit
  d.q[FF3] = c.ik->hi[FF3] + 0.1;   // index J3 beyond full flexion
  const double stepB = c.ik->vmax[B] * s.dt_s;
  int steps = 0;
  while (d.q[B] > c.ik->hi[B] && steps < 100) {
    const double before = d.q[B];
    ikStep(*c.ik, d, s);
    ++steps;
    REQUIRE(allFinite(d));
    // Back towards the range at full speed, never overshooting into it.
    CHECK(before - d.q[B] == Approx(std::min(stepB, before - c.ik->hi[B])).margin(1e-12));
  }
  CHECK(steps == static_cast<int>(std::ceil(0.25 / stepB)));
  for (int i = 0; i < 60; ++i) ikStep(*c.ik, d, s);
  CHECK(d.q[WRJ1] <= c.ik->hi[WRJ1]);
  CHECK(d.q[FF3] <= c.ik->hi[FF3]);
  CHECK(d.error_m < kConverged_m);  // then tracks its targets again
}

TEST_CASE("a start in self-collision outside a limit still backs out", "[ik]") {
  // Elbow folded 0.25 rad past U's limit: links L and U/R overlap. The step that only
  // recovers the limit is taken even when the solver's full step is rejected.
  Context c = makeContext();
  const IkSettings s;
  IkData& d = *c.ikd;
  const size_t U = 3;
  d.q = startPose();
  ikForward(*c.ik, d, d.q.data());
  for (size_t f = 0; f < kFingers; ++f) {
    d.active[f] = true;
    d.target[f] = d.tip[f];
  }
  d.q[U] = c.ik->lo[U] - 0.25;
  REQUIRE(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) > 0);
  for (int i = 0; i < 10; ++i) {
    ikStep(*c.ik, d, s);
    REQUIRE(allFinite(d));
  }
  CHECK(d.q[U] >= c.ik->lo[U]);
}

TEST_CASE("joints clamp at their limits and the others take over", "[ik]") {
  SceneSpec spec;
  spec.table = false;
  Context c = makeContext(spec);
  const IkSettings s;
  IkData& d = *c.ikd;
  const size_t FF3 = 15;
  // Index and middle active. The middle holds still; the index wants to be where it
  // would be with J3 hyper-extended to -0.6 rad (limit -0.26): a motion relative to the
  // middle finger that J3 cannot make alone.
  auto beyond = startPose();
  beyond[FF3] = -0.6;
  ikForward(*c.ik, d, beyond.data());
  const Eigen::Vector3d target = d.tip[kIndex];
  auto at_limit = startPose();  // the best J3 alone can do
  at_limit[FF3] = c.ik->lo[FF3];
  ikForward(*c.ik, d, at_limit.data());
  const double j3_alone = (d.tip[kIndex] - target).norm();
  d.q = startPose();
  ikForward(*c.ik, d, d.q.data());
  d.active.fill(false);
  d.active[kIndex] = d.active[kMiddle] = true;
  d.target[kMiddle] = d.tip[kMiddle];
  d.target[kIndex] = target;
  int clamped = 0;
  for (int step = 0; step < 100; ++step) {
    ikStep(*c.ik, d, s);
    clamped += d.clamped;
    CHECK(d.q[FF3] >= c.ik->lo[FF3] - 1e-12);
  }
  CHECK(clamped > 0);
  // Held at the limit, not fighting it (a scaled or halved step may stop it 0.1 mrad short).
  CHECK(d.q[FF3] == Approx(c.ik->lo[FF3]).margin(1e-3));
  CHECK((d.tip[kIndex] - target).norm() < 0.5 * j3_alone); // the other joints took over
}

TEST_CASE("the thesis rule: a step that would make the hand hit the table is not executed at all", "[ik]") {
  WarningGuard guard;
  Context c = makeContext();  // with the table
  IkSettings s;
  s.avoidance = false;  // nothing steers clear, so steps towards the targets collide
  IkData& d = *c.ikd;
  const int table = mj_name2id(c.m.get(), mjOBJ_SITE, "table_center");
  const double table_z = c.d->site_xpos[3 * table + 2];
  // Targets 10 cm under the table top: the palm and phalanges would go through it.
  ikForward(*c.ik, d, d.q.data());
  for (size_t f = 0; f < kFingers; ++f) {
    d.active[f] = true;
    d.target[f] = d.tip[f];
    d.target[f].z() = table_z - 0.10;
  }
  int stalls = 0;
  for (int step = 0; step < 100; ++step) {
    const auto before = d.q;
    ikStep(*c.ik, d, s);
    // The commanded pose never has a forbidden contact, and a refused step moves no joint.
    CHECK(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) == 0);
    if (d.stalled) {
      ++stalls;
      CHECK(d.q == before);
      CHECK_FALSE(d.stall_contacts.empty());
      // The trace's stall_pairs: each names a body of the robot and the table it meets.
      const auto pairs = sticky::teleop::stallBodyPairs(c.m.get(), d);
      CHECK_FALSE(pairs.empty());
      for (const auto& [a, b] : pairs) CHECK((a == "table" || b == "table"));
    } else {
      CHECK(sticky::teleop::stallBodyPairs(c.m.get(), d).empty());
    }
  }
  CHECK(stalls > 0);
  for (size_t f = 0; f < kFingers; ++f) CHECK(d.tip[f].z() > table_z - 0.02);
  SECTION("without the check the same targets drive links into the table") {
    IkSettings off = s;
    off.check_collisions = false;
    d.q = startPose();
    for (int step = 0; step < 100; ++step) ikStep(*c.ik, d, off);
    CHECK(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) > 0);
  }
  SECTION("with avoidance the hand steers clear: the tips settle on the table, no stall") {
    d.q = startPose();
    int stalled = 0;
    for (int step = 0; step < 100; ++step) {
      ikStep(*c.ik, d, IkSettings{});
      stalled += d.stalled ? 1 : 0;
      CHECK(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) == 0);
    }
    CHECK(stalled <= 5);  // 0.1 s
    for (size_t f = 0; f < kFingers; ++f) CHECK(d.tip[f].z() > table_z - 0.02);
  }
}

TEST_CASE("the proximity prefilter never hides a forbidden contact", "[ik]") {
  // Table and objects next to the hand; configurations from near the start pose to far
  // from it. Whenever the prefilter says "clear", MuJoCo must find no forbidden contact.
  SceneSpec spec;
  spec.objects.push_back({"book", {0.85, -0.30, 0.66}, {1, 0, 0, 0}, false});
  spec.objects.push_back({"cup", {0.80, -0.45, 0.66}, {1, 0, 0, 0}, false});
  Context c = makeContext(spec);
  std::mt19937 rng(99);
  int clear = 0, forbidden = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double spread = trial < 1500 ? 0.15 : 0.8;
    const auto q = randomVars(rng, *c.ik, spread, 1.0);
    const bool may = ikMayCollide(*c.ik, *c.ikd, q.data());
    const int n = ikForbiddenContacts(*c.ik, *c.ikd, q.data(), c.ikd->cand_contacts);
    if (!may) {
      ++clear;
      INFO("trial " << trial);
      CHECK(n == 0);
    }
    forbidden += n > 0 ? 1 : 0;
  }
  CHECK(clear > 100);      // it does skip passes...
  CHECK(forbidden > 100);  // ...and the sample holds real collisions too
}

TEST_CASE("a released finger returns to its rest posture at its velocity limit", "[ik]") {
  SceneSpec spec;
  spec.table = false;
  Context c = makeContext(spec);
  const IkSettings s;
  IkData& d = *c.ikd;
  ikForward(*c.ik, d, d.q.data());
  d.active.fill(false);
  d.active[kIndex] = d.active[kMiddle] = true;  // the middle holds, so the index must move
  d.target[kMiddle] = d.tip[kMiddle];
  d.target[kIndex] = d.tip[kIndex] + Eigen::Vector3d(0.0, 0.012, -0.01);  // spread and down
  for (int i = 0; i < 50; ++i) ikStep(*c.ik, d, s);
  REQUIRE(d.error_m < kConverged_m);
  const size_t ff0 = 14;  // FF J4, J3, J1=J2 are variables 14..16
  double off = 0;
  for (size_t v = ff0; v < ff0 + 3; ++v) off = std::max(off, std::abs(d.q[v] - c.ik->rest[v]));
  REQUIRE(off > 0.05);
  d.active[kIndex] = false;  // lifted; the middle keeps its target
  const int need = static_cast<int>(std::ceil(off / (2.0 * s.dt_s)));  // finger joints: 2 rad/s
  for (int i = 0; i < need; ++i) {
    const auto before = d.q;
    ikStep(*c.ik, d, s);
    CHECK(maxStepRatio(*c.ik, before, d.q, s.dt_s) <= 1.0 + 1e-9);
  }
  for (size_t v = ff0; v < ff0 + 3; ++v) CHECK(d.q[v] == Approx(c.ik->rest[v]).margin(1e-12));
}

TEST_CASE("stall_fallback: fingers in a stalled contact hold while the rest of the hand carries on", "[ik]") {
  // The pre-wave fallbacks (IkSettings::stall_fallback, off by default), without the
  // avoidance task, so the thumb's step does hit the table.
  Context c = makeContext();  // with the table
  IkSettings s;
  s.stall_fallback = true;
  s.avoidance = false;
  IkData& d = *c.ikd;
  ikForward(*c.ik, d, d.q.data());
  d.active.fill(false);
  d.active[kThumb] = d.active[kIndex] = d.active[kRing] = true;
  d.target[kIndex] = d.tip[kIndex];
  // The thumb is sent 6 cm down, through the table top: its middle phalanx would hit
  // the table (a forbidden contact), so the thumb stalls...
  d.target[kThumb] = d.tip[kThumb] - Eigen::Vector3d(0, 0, 0.06);
  // ...while the ring has a reachable target.
  d.target[kRing] = d.tip[kRing] + Eigen::Vector3d(0.008, -0.006, 0.004);
  bool stalled = false;
  for (int step = 0; step < 60; ++step) {
    ikStep(*c.ik, d, s);
    stalled = stalled || d.stalled;
    CHECK(ikForbiddenContacts(*c.ik, d, d.q.data(), d.cand_contacts) == 0);
  }
  CHECK(stalled);
  CHECK((d.tip[kRing] - d.target[kRing]).norm() < kConverged_m);   // the ring got there
  CHECK((d.tip[kThumb] - d.target[kThumb]).norm() > 0.01);         // the thumb did not
}

TEST_CASE("the IK's world: table and links known, objects not unless named as fixtures", "[ik]") {
  // A spongy ball centred on the index's middle phalanx at the start pose: it overlaps
  // the index's distal (tip) and middle links. The IK does not know objects being
  // handled (thesis §3.4: only the robot and the known workspace), so the overlap is no
  // forbidden contact; named as a known fixture, the middle-link contact is forbidden.
  const std::string mid = "rh_ffmiddle";
  Eigen::Vector3d centre;
  {
    Context c0 = makeContext();
    mj_forward(c0.m.get(), c0.d.get());
    const int g = mj_name2id(c0.m.get(), mjOBJ_GEOM, mid.c_str());
    REQUIRE(g >= 0);
    centre = Eigen::Vector3d(c0.d->geom_xpos + 3 * g);
  }
  SceneSpec spec;
  spec.table = false;
  ObjectPlacement ball;
  ball.name = "spongy_ball";
  ball.at_home = false;
  ball.pos = {centre.x(), centre.y(), centre.z()};  // the ball's origin is its centre
  spec.objects.push_back(ball);
  const mj::ModelPtr m = loadScene(spec);
  mj::DataPtr live(mj_makeData(m.get()));
  const int g_mid = mj_name2id(m.get(), mjOBJ_GEOM, mid.c_str());
  const int g_ball = mj_name2id(m.get(), mjOBJ_GEOM, "spongy_ball");
  REQUIRE(g_ball >= 0);
  auto ballContacts = [&](const IkWorldSpec& world, bool* mid_pair) {
    const IkModel k = makeIkModel(m.get(), world);
    IkData d = makeIkData(k);
    setRobotPose(m.get(), live.get(), k.view, startPose().data());
    ikSyncWorld(k, d, live.get());
    ikForbiddenContacts(k, d, startPose().data(), d.cand_contacts);
    int n = 0;
    *mid_pair = false;
    for (const auto& c : d.cand_contacts)
      if (c.g1 == g_ball || c.g2 == g_ball) {
        ++n;
        *mid_pair = *mid_pair || c.g1 == g_mid || c.g2 == g_mid;
      }
    return n;
  };
  bool mid_pair = false;
  CHECK(ballContacts(IkWorldSpec{}, &mid_pair) == 0);
  CHECK(ballContacts(IkWorldSpec{{"spongy_ball"}}, &mid_pair) > 0);
  CHECK(mid_pair);
  CHECK_THROWS(makeIkModel(m.get(), IkWorldSpec{{"no_such_body"}}));
  const int b_ball = mj_name2id(m.get(), mjOBJ_BODY, "spongy_ball");
  CHECK_FALSE(makeIkModel(m.get()).body_known[static_cast<size_t>(b_ball)]);
  // The table is known without being named (static), and the IK keeps pairs with it.
  Context t = makeContext();  // with the table
  const int b_table = mj_name2id(t.m.get(), mjOBJ_BODY, "table");
  CHECK(t.ik->body_known[static_cast<size_t>(b_table)]);
  int table_pairs = 0, surface_pairs = 0;
  for (const ProxPair& p : t.ik->prox_pairs) {
    const int gb = t.ik->prox[static_cast<size_t>(p.b)].geom;
    if (t.m->geom_bodyid[gb] == b_table) (p.surface ? surface_pairs : table_pairs) += 1;
  }
  CHECK(table_pairs > 0);
  CHECK(surface_pairs >= kFingers);  // every fingertip against the table top at least
}

TEST_CASE("near-pair distance rows agree with finite differences of the distance", "[ik]") {
  // The avoidance rows (ik.h: n^T (J_a - J_b)) are the derivative of the pair's distance:
  // a small random step dq changes each near pair's distance by row . dq, up to second
  // order (1e-5 rad steps: |d2/dq2| ~ 1 m/rad^2 gives ~1e-10 m; 1e-8 leaves a margin for
  // the box corners, where the distance is only piecewise smooth). Separated pairs only:
  // inside an overlap the row is a push-out direction, not a derivative.
  Context c = makeContext();  // with the table
  IkData& d = *c.ikd;
  IkSettings s;
  s.avoid_activation_m = 0.05;
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    auto q = randomVars(rng, *c.ik, 0.1, 0.6);
    q[1] += 0.1;  // towards the table
    ikForward(*c.ik, d, q.data());
    const int n = ikNearPairs(*c.ik, d, s);
    std::array<NearPair, kMaxNear> near0 = d.near;
    std::array<double, kVars> dq{}, q1 = q;
    for (size_t i = 0; i < kVars; ++i) q1[i] += dq[i] = 1e-5 * g(rng);
    for (int i = 0; i < n; ++i) {
      const NearPair& np = near0[static_cast<size_t>(i)];
      if (np.dist <= 1e-4) continue;
      const ProxPair& pr = c.ik->prox_pairs[static_cast<size_t>(np.pair)];
      ikForward(*c.ik, d, q.data());
      RowV row = RowV::Zero(1, kVars);
      ikAddPointRow(*c.ik, d, c.ik->prox[static_cast<size_t>(pr.a)].node, np.pa, np.n, 1.0, row);
      ikAddPointRow(*c.ik, d, c.ik->prox[static_cast<size_t>(pr.b)].node, np.pb, np.n, -1.0, row);
      double pred = 0;
      for (size_t v = 0; v < kVars; ++v) pred += row(static_cast<Eigen::Index>(v)) * dq[v];
      ikForward(*c.ik, d, q1.data());
      ikNearPairs(*c.ik, d, s);
      for (int j = 0; j < d.near_pairs; ++j)
        if (d.near[static_cast<size_t>(j)].pair == np.pair && d.near[static_cast<size_t>(j)].witness == np.witness) {
          INFO("trial " << trial << " pair " << np.pair << " witness " << np.witness << " dist " << np.dist);
          CHECK(d.near[static_cast<size_t>(j)].dist - np.dist == Approx(pred).margin(1e-8));
          ++checked;
        }
    }
  }
  CHECK(checked > 100);
}

TEST_CASE("near pairs: the cheap culls never drop a pair the full search finds", "[ik]") {
  // ikNearPairs culls a pair by its bounding spheres and by the boxes' face normals
  // before the closest-point search. Over random configurations near and into the
  // table, every pair whose closest-point distance (proxClosest on every pair, no cull)
  // is within the activation distance must be kept, with the same distance; and the face
  // bound and the prefilter's lower bound never exceed that distance (nor 0 in an overlap).
  Context c = makeContext();  // with the table
  const IkModel& k = *c.ik;
  IkData& d = *c.ikd;
  IkSettings s;
  std::mt19937 rng(11);
  int near_total = 0, box_pairs = 0;
  for (int trial = 0; trial < 600; ++trial) {
    auto q = randomVars(rng, k, trial < 300 ? 0.15 : 0.6, 1.0);
    q[1] += 0.1 * (trial % 3);  // towards and into the table
    ikForward(k, d, q.data());
    const int n = ikNearPairs(k, d, s);
    // A full list holds the kMaxNear closest: a pair left out is no closer than its farthest.
    double farthest = -1e300;
    for (int i = 0; n == kMaxNear && i < n; ++i) farthest = std::max(farthest, d.near[static_cast<size_t>(i)].dist);
    for (size_t p = 0; p < k.prox_pairs.size(); ++p) {
      const ProxPair& pr = k.prox_pairs[p];
      const size_t a = static_cast<size_t>(pr.a), b = static_cast<size_t>(pr.b);
      const ProxGeom &A = k.prox[a], &B = k.prox[b];
      const ProxClosest full = proxClosest(A, d.prox_pos[a], d.prox_rot[a], B, d.prox_pos[b], d.prox_rot[b]);
      INFO("trial " << trial << " pair " << p << " dist " << full.dist);
      const double gap = std::max(full.dist, 0.0);  // overlaps: the bounds need only be <= 0
      if (B.kind != ProxGeom::kPlane && (A.kind == ProxGeom::kBox || B.kind == ProxGeom::kBox)) {
        ++box_pairs;
        CHECK(proxFaceBound(A, d.prox_pos[a], d.prox_rot[a], B, d.prox_pos[b], d.prox_rot[b]) <= gap + 1e-12);
      }
      if (static_cast<int>(p) < k.n_forbid_pairs)
        CHECK(proxLowerBound(A, d.prox_pos[a], d.prox_rot[a], B, d.prox_pos[b], d.prox_rot[b]) <= gap + 1e-12);
      if (full.dist >= s.avoid_activation_m) continue;
      ++near_total;
      bool listed = false;
      for (int i = 0; i < n; ++i)
        if (d.near[static_cast<size_t>(i)].pair == static_cast<int>(p) && d.near[static_cast<size_t>(i)].witness < 0) {
          listed = true;
          CHECK(d.near[static_cast<size_t>(i)].dist == full.dist);
        }
      if (!listed) {
        CHECK(n == kMaxNear);
        CHECK(full.dist >= farthest);
      }
    }
  }
  CHECK(near_total > 3000);  // the sample holds many near pairs...
  CHECK(box_pairs > 10000);  // ...and many pairs with a box
}

TEST_CASE("broadphase: a kept pair list gives the near pairs and the prefilter of a fresh one", "[ik]") {
  // ikNearPairs and ikMayCollide visit only the broadphase's list, which is kept while the
  // shapes move less than its skin. Along random walks of small steps (as a control step
  // moves the hand) into and near the table, the kept list must give exactly what a list
  // built at the same configuration gives: the same near pairs, in order, the same bits.
  Context c = makeContext();
  const IkModel& k = *c.ik;
  IkData& d = *c.ikd;
  IkData fresh = makeIkData(k);
  IkSettings s;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int calls = 0, near_total = 0;
  const int builds0 = d.broad.builds;
  for (int walk = 0; walk < 20; ++walk) {
    auto q = randomVars(rng, k, 0.15, 0.8);
    q[1] += 0.05 * (walk % 3);
    const double stride = walk % 2 ? 0.002 : 0.01;  // rad per step and variable
    for (int step = 0; step < 40; ++step, ++calls) {
      for (size_t i = 0; i < kVars; ++i) q[i] = std::min(k.hi[i], std::max(k.lo[i], q[i] + stride * u(rng)));
      ikForward(k, d, q.data());
      ikForward(k, fresh, q.data());
      const int n = ikNearPairs(k, d, s);
      fresh.broad.built = false;
      const int nf = ikNearPairs(k, fresh, s);
      INFO("walk " << walk << " step " << step);
      REQUIRE(n == nf);
      near_total += n;
      for (size_t i = 0; i < static_cast<size_t>(n); ++i) {
        CHECK(d.near[i].pair == fresh.near[i].pair);
        CHECK(d.near[i].dist == fresh.near[i].dist);
      }
      const bool may = ikMayCollide(k, d, q.data());
      fresh.broad.built = false;
      CHECK(may == ikMayCollide(k, fresh, q.data()));
    }
  }
  CHECK(near_total > 1000);
  CHECK(d.broad.builds - builds0 < calls / 2);  // a list serves several of the 2 * calls asks
}

TEST_CASE("near pairs: a pair whose links move as one body has a row of rounding only", "[ik]") {
  // The solver leaves the row of such a pair zero (NearPair::inert): every joint between
  // its links is locked (here: the fingers without a target), and the closest points'
  // difference lies along the normal, so no unlocked variable changes its distance. The
  // row ikAddPointRow would give must be rounding over the unlocked variables.
  Context c = makeContext();
  const IkModel& k = *c.ik;
  IkData& d = *c.ikd;
  IkSettings s;
  std::mt19937 rng(23);
  int rigid = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto q = randomVars(rng, k, 0.3, 0.8);
    const int active = trial % kFingers;  // one finger with a target, the others locked
    std::array<bool, kVars> lock{};
    for (size_t i = 0; i < kVars; ++i) lock[i] = k.var_finger[i] >= 0 && k.var_finger[i] != active;
    ikForward(k, d, q.data());
    const int n = ikNearPairs(k, d, s);
    for (int i = 0; i < n; ++i) {
      const NearPair& np = d.near[static_cast<size_t>(i)];
      const ProxPair& pr = k.prox_pairs[static_cast<size_t>(np.pair)];
      const int na = k.prox[static_cast<size_t>(pr.a)].node, nb = k.prox[static_cast<size_t>(pr.b)].node;
      uint64_t between = k.chain_joints[static_cast<size_t>(na)] ^ (nb < 0 ? 0 : k.chain_joints[static_cast<size_t>(nb)]);
      bool locked = true;
      for (; between; between &= between - 1)
        locked = locked && lock[static_cast<size_t>(k.var[static_cast<size_t>(__builtin_ctzll(between))])];
      if (!locked) continue;
      ++rigid;
      RowV row = RowV::Zero(1, kVars);
      ikAddPointRow(k, d, na, np.pa, np.n, 1.0, row);
      ikAddPointRow(k, d, nb, np.pb, np.n, -1.0, row);
      for (size_t v = 0; v < kVars; ++v) {
        INFO("trial " << trial << " pair " << np.pair << " variable " << v);
        if (!lock[v]) CHECK(std::abs(row(static_cast<Eigen::Index>(v))) < 1e-12);
      }
    }
  }
  CHECK(rigid > 1000);  // 1472 at this seed
}

TEST_CASE("FK cache: the active chains, then the rest, give the bits of the whole tree", "[ik]") {
  // ikForwardChains computes the nodes on the paths to the palm and the chosen tips;
  // ikForward at the same variables adds the rest. Same arithmetic per node: the cache
  // after both equals a fresh ikForward exactly, for every set of fingers.
  Context c = makeContext();
  const IkModel& k = *c.ik;
  IkData& d = *c.ikd;
  std::mt19937 rng(5);
  for (int set = 0; set < (1 << kFingers); ++set) {
    const auto q = randomVars(rng, k, 0.3, 1.0);
    auto q_other = q;
    q_other[0] += 0.1;
    ikForward(k, d, q_other.data());  // something else in the cache first
    ikForwardChains(k, d, q.data(), set);
    for (size_t f = 0; f < kFingers; ++f)
      if (set & (1 << f)) {
        const Eigen::Vector3d tip = d.tip[f];
        ikForward(k, d, q_other.data());
        ikForward(k, d, q.data());
        CHECK(tip == d.tip[f]);
        ikForwardChains(k, d, q.data(), set);  // cache hit: nothing changes
        CHECK(tip == d.tip[f]);
      }
    ikForwardChains(k, d, q.data(), set);
    ikForward(k, d, q.data());  // completes the tree
    const auto p = d.p;
    const auto R = d.R;
    const auto tips = d.tip;
    ikForward(k, d, q_other.data());
    ikForward(k, d, q.data());  // from scratch
    INFO("fingers " << set);
    CHECK(p == d.p);
    CHECK(R == d.R);
    CHECK(tips == d.tip);
  }
}

TEST_CASE("priority stack: each level is met in the nullspace of the levels above", "[ik][priority]") {
  // Random full-rank levels over 12 variables with 3 + 4 + 2 rows (9 < 12): every level
  // is met exactly (to the damping), and adding a lower level never changes what the
  // higher levels achieve (R_k dq unchanged to 1e-9 with lambda 1e-6).
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  using Stack = PriorityStack<kMaxNear, kVars>;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 12;
    Eigen::MatrixXd R0(3, n), R1(4, n), R2(2, n);
    Eigen::VectorXd x0(3), x1(4), x2(2);
    for (auto* M : {&R0, &R1, &R2})
      for (int i = 0; i < M->rows(); ++i)
        for (int j = 0; j < n; ++j) (*M)(i, j) = g(rng);
    for (auto* v : {&x0, &x1, &x2})
      for (int i = 0; i < v->size(); ++i) (*v)(i) = g(rng);
    Stack st;
    st.reset(n);
    VecV dq = VecV::Zero(n);
    st.add(R0, x0, dq, 1e-6);
    const Eigen::VectorXd a0 = R0 * dq;
    st.add(R1, x1, dq, 1e-6);
    const Eigen::VectorXd a1 = R1 * dq;
    st.add(R2, x2, dq, 1e-6);
    CHECK((R0 * dq - x0).norm() < 1e-8);
    CHECK((R1 * dq - x1).norm() < 1e-8);
    CHECK((R2 * dq - x2).norm() < 1e-8);
    CHECK((R0 * dq - a0).norm() < 1e-9);
    CHECK((R1 * dq - a1).norm() < 1e-9);
    // The projector: N z is orthogonal to every level's rows.
    VecV z = VecV::Zero(n);
    for (int j = 0; j < n; ++j) z(j) = g(rng);
    st.project(z);
    CHECK((R0 * z).norm() < 1e-8);
    CHECK((R1 * z).norm() < 1e-8);
    CHECK((R2 * z).norm() < 1e-8);
  }
}
