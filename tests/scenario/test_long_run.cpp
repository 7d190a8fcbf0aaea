// Long teleop run (issue 7): 10 simulated minutes of a slow, repeated operator motion
// in a light scene (robot, table, one book at its home spot, no floor; the fingertips
// hover 1.5 cm over the table, so the book on the table is the one lasting contact:
// measured 34 s of CPU, 48 s of wall time at a load of 7 on 2 cores, 135 s at a load
// of 11; with the fingertips sliding on the table it is ~25% slower). Every control
// step: qpos/qvel finite, MuJoCo's energy (mjENBL_ENERGY: potential of gravity and
// springs, kinetic) finite and bounded. At the end: the energy at the same phase of the
// motion has not drifted, the commanded posture has not drifted, the untouched book is
// where it started on the table, and MuJoCo raised no warning. Tagged [long]
// and built as its own program test_long_run with the ctest label "long".
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <mujoco/mujoco.h>

#include "teleop/mujoco_fixture.h"
#include "teleop/teleop_app.h"
#include "touch/region.h"

using namespace sticky::teleop;
namespace mj = sticky::mj;
using sticky::teleop::test::WarningGuard;
using sticky::touch::Touch;
using sticky::touch::TouchFrame;

namespace {

// The operator: two touches, registered as thumb and index (uid order), at those
// fingers' start-pose tips, sliding 2 cm
// forward and back along x with a triangle wave of period kPeriod_s (4 mm/s), for the
// whole run. Pad coordinates of the region the app starts with (it never scrolls: the
// touches stay far from the pad's edges).
constexpr double kPeriod_s = 10.0;
constexpr double kStroke_m = 0.02;
constexpr double kHover_m = 0.015;   // fingertip targets over the table top
constexpr double kSettle_s = 1.0;    // the fingers come down (at full joint speed) first

double triangle(double t) {  // 0 -> 1 -> 0 over one period
  const double p = std::fmod(t / kPeriod_s, 1.0);
  return p < 0.5 ? 2 * p : 2 - 2 * p;
}

TouchFrame operatorFrame(const TeleopApp& app, const std::array<Eigen::Vector3d, kFingers>& tips0, double t) {
  TouchFrame f;
  f.t_s = t;
  for (int k = 0; k < 2; ++k) {
    const int finger = k == 0 ? kThumb : kIndex;
    const auto& p = tips0[static_cast<size_t>(finger)];
    const auto uv = sticky::touch::worldToPad(app.region().region, p.x() + kStroke_m * triangle(t), p.y());
    Touch touch;
    touch.uid = 1 + k;
    touch.id = 1 + k;
    touch.source = "long_run";
    touch.u = uv[0];
    touch.v = uv[1];
    f.touches.push_back(touch);
  }
  return f;
}

bool finite(const double* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

}  // namespace

TEST_CASE("long run: 10 simulated minutes of slow teleop keep energy bounded, no MuJoCo warnings",
          "[scenario][teleop][long]") {
  WarningGuard guard;
  const auto wall0 = std::chrono::steady_clock::now();
  TeleopSettings s;
  s.scene.floor = false;
  s.scene.objects.push_back({"book"});  // at its home spot, beside the hand
  s.region.target_z_offset_m = kHover_m;
  mj::ModelPtr model = loadScene(s.scene);
  model->opt.enableflags |= mjENBL_ENERGY;  // d->energy = {potential, kinetic} each mj_step1
  TeleopApp app(s, model.get());
  const mjModel* m = app.model();
  const mjData* d = app.data();
  const int book = mj_name2id(m, mjOBJ_BODY, "book");
  REQUIRE(book >= 0);
  const Eigen::Vector3d book0(d->xpos + 3 * book);
  const std::array<Eigen::Vector3d, kFingers> tips0 = app.ik().tip;

  const double dt = s.ik.dt_s;
  const int steps = static_cast<int>(std::lround(600.0 / dt));
  const int per_period = static_cast<int>(std::lround(kPeriod_s / dt));
  // Energy and posture once per period, at the same phase (the start of the stroke).
  std::vector<double> energy_at_phase;
  std::vector<std::array<double, kVars>> q_at_phase;
  // After the settling second: the range of the total energy and the kinetic maximum.
  double e_min = 1e300, e_max = -1e300, ke_max = 0, ke_max_settle = 0, ik_err_max = 0;
  int bad_steps = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const TouchFrame frame = operatorFrame(app, tips0, t);
    app.step(&frame);
    const bool ok = finite(d->qpos, m->nq) && finite(d->qvel, m->nv) && finite(d->energy, 2);
    if (!ok) {
      ++bad_steps;
      FAIL("non-finite state at t = " << app.time());
    }
    const double e = d->energy[0] + d->energy[1];
    if (t < kSettle_s) {
      ke_max_settle = std::max(ke_max_settle, d->energy[1]);
      continue;
    }
    e_min = std::min(e_min, e);
    e_max = std::max(e_max, e);
    ke_max = std::max(ke_max, d->energy[1]);
    ik_err_max = std::max(ik_err_max, app.ik().error_m);
    if ((k + 1) % per_period == 0) {
      energy_at_phase.push_back(e);
      q_at_phase.push_back(app.ik().q);
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const Eigen::Vector3d book1(d->xpos + 3 * book);
  double q_drift = 0;
  for (size_t i = 0; i < kVars; ++i)
    q_drift = std::max(q_drift, std::abs(q_at_phase.back()[i] - q_at_phase.front()[i]));
  double e_drift = 0;  // largest |E - E of the first period| at the same phase
  for (double e : energy_at_phase) e_drift = std::max(e_drift, std::abs(e - energy_at_phase.front()));
  std::printf("long run: %.0f s simulated in %.1f s wall (%.1fx real time); kinetic max %.3g J while "
              "settling, %.3g J after; total energy range %.4f J; drift at the same phase over %zu periods "
              "%.3g J (last - first %.3g J); posture drift %.3g rad; book moved %.3g m; max IK error %.3g m\n",
              app.time(), wall_s, app.time() / wall_s, ke_max_settle, ke_max, e_max - e_min,
              energy_at_phase.size() - 1, e_drift, energy_at_phase.back() - energy_at_phase.front(), q_drift,
              (book1 - book0).norm(), ik_err_max);
  CHECK(bad_steps == 0);
  CHECK(app.time() == Approx(600.0));
  CHECK(energy_at_phase.size() == 60);
  // Bounded. Settling: the hand moves 1 cm down at the joints' velocity limits (the
  // arm's ~30 kg at up to ~0.3 m/s: ~1 J); 5 J is a blow-up. After it the fingertips
  // move at 4 mm/s and the arm barely: kinetic energy stays under 1 mJ (measured
  // ~0.2 mJ, the arm's share of the stroke), where a chattering contact or an
  // unstable actuator is orders above.
  CHECK(ke_max_settle < 5.0);
  CHECK(ke_max < 1e-3);
  // The stroke moves the arm's links up and down by ~1 cm (placeholder masses):
  // the total energy swings ~1.5 J per period, within 3 J; the same phase of every
  // period has the same energy to 10 mJ (a 0.1 mm sag of the arm).
  CHECK(e_max - e_min < 3.0);
  CHECK(e_drift < 1e-2);
  // Bounded motion: the commanded posture repeats to 1 mrad (no runaway nullspace
  // drift), the tips track their targets.
  CHECK(q_drift < 1e-3);
  CHECK(ik_err_max < 1e-3);
  // The book, never touched, rests where it was: on the table top, moved < 1 mm.
  CHECK((book1 - book0).norm() < 1e-3);
  CHECK(std::abs(book1.z() - 0.66) < 1e-3);
  WarningGuard::checkData(d);
}
