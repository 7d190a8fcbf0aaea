// The towel by contact (issue 13): small MJCF scenes (a table box, capsule fingertips
// on slide joints or mocap) with a Verlet towel coupled by towel_contact.h, checked
// against closed-form predictions: Coulomb's drag threshold, a pinch holding the
// towel's weight, momentum balance, energy at rest.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "cloth/cloth_world.h"
#include "cloth/step.h"
#include "scenario/towel_contact.h"
#include "teleop/mujoco_fixture.h"
#include "teleop/scene.h"

namespace {

using namespace sticky;
using teleop::test::WarningGuard;

constexpr double kG = 9.81;
constexpr double kTowelKg = 0.1;       // a light hand towel
constexpr double kMuTip = 1.2;         // the robot's fingertip friction (models/robot/common.xml)
constexpr double kMuTable = 0.5;       // the table top's (models/table.xml)
constexpr float kRadius = 0.002f;      // towel particle radius (TowelContactSettings default)

// A scene, a towel in it and the coupled step, as the teleop app runs it: mj_step1,
// cloth step, contacts, wrenches into xfrc_applied, mj_step2.
struct Coupled {
  mj::ModelPtr m;
  mj::DataPtr d;
  cloth::ClothWorld w;
  cloth::StepSettings ss;
  scenario::TowelContactModel tm;
  scenario::TowelContactState ts;
  double h = 0;

  Coupled(const std::string& xml, const cloth::GridDef& g, const scenario::TowelContactSettings& cs = {}) {
    m = mj::loadModelFromString(xml);
    d.reset(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    h = m->opt.timestep;
    ss.frame_dt_s = ss.max_substep_dt_s = h;
    ss.substeps = 1;
    ss.floor = false;
    cloth::GridDef gd = g;
    gd.material.tear_ratio = {0, 0, 0};
    REQUIRE(cloth::addGridCloth(w, gd, h).valid());
    std::vector<int> geoms, tips;
    for (int i = 0; i < m->ngeom; ++i) {
      if (m->geom_contype[i] == 0 && m->geom_conaffinity[i] == 0) continue;
      geoms.push_back(i);
      if (std::string(mj_id2name(m.get(), mjOBJ_GEOM, i)).rfind("tip", 0) == 0) tips.push_back(i);
    }
    tm = scenario::makeTowelContactModel(m.get(), geoms, tips, w.cloths[0].rest_area_m2 / w.model.particles(), cs);
    ts = scenario::makeTowelContactState(tm, w.model.particles());
  }
  void step() {
    mj_step1(m.get(), d.get());
    cloth::stepWorld(w, ss, h);
    scenario::collideTowel(tm, ts, m.get(), d.get(), w.model, w.state, h);
    scenario::applyTowelWrenches(ts, d.get());
    mj_step2(m.get(), d.get());
  }
  void run(double seconds) {
    const long n = std::lround(seconds / h);
    for (long k = 0; k < n; ++k) step();
  }
  std::array<double, 3> centroid() const {
    std::array<double, 3> c{0, 0, 0};
    const int n = w.model.particles();
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] += w.state.x[3 * static_cast<size_t>(i) + k] / n;
    return c;
  }
  double qpos(const char* joint) const { return d->qpos[m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, joint)]]; }
};

// A table whose top is z = 0 (friction kMuTable), then `bodies`.
std::string scene(const std::string& bodies, const std::string& actuators = "") {
  return R"(<mujoco><option timestep="0.002"><flag energy="enable"/></option><worldbody>
    <geom name="table" type="box" pos="0 0 -0.02" size="0.5 0.5 0.02" friction="0.5 0.005 0.0001"
          contype="1" conaffinity="1"/>)" +
         bodies + "</worldbody><actuator>" + actuators + "</actuator></mujoco>";
}

// A 0.1 x 0.1 m towel of 11 x 11 particles lying flat on the table, centred at the origin.
cloth::GridDef flatTowel() {
  cloth::GridDef g;
  g.cols = g.rows = 11;
  g.origin = {-0.05f, -0.05f, kRadius};
  g.edge_u = {0.1f, 0, 0};
  g.edge_v = {0, 0.1f, 0};
  g.mass_kg = static_cast<float>(kTowelKg);
  return g;
}

// A fingertip capsule (along y, radius 8 mm, friction kMuTip) of mass M resting on the
// towel's top surface at the centre, free in z (its weight is the pressing force
// F = M g), driven along x by a velocity servo (a 1 kg armature on the x slide keeps
// the explicit servo stable without adding weight). It does not collide with the table in
// MuJoCo (contype 2): only the towel carries it.
std::string dragScene(double mass_kg) {
  const std::string body = R"(<body name="finger" pos="0 0 0.012">
      <joint name="fx" type="slide" axis="1 0 0" armature="1"/><joint name="fz" type="slide" axis="0 0 1"/>
      <geom name="tip" type="capsule" fromto="0 -0.02 0 0 0.02 0" size="0.008" mass=")" +
                           std::to_string(mass_kg) +
                           R"(" friction="1.2 0.02 0.0001" contype="2" conaffinity="2"/></body>)";
  return scene(body, R"(<velocity name="vx" joint="fx" kv="200"/>)");
}

// Presses with finger mass M for 0.3 s, then slides 3 cm along +x at 5 cm/s: the towel
// centroid's x displacement over the finger's.
double dragFraction(double mass_kg) {
  Coupled c(dragScene(mass_kg), flatTowel());
  c.run(0.3);
  const double cx0 = c.centroid()[0], fx0 = c.qpos("fx");
  c.d->ctrl[0] = 0.05;
  c.run(0.6);
  const double moved = c.qpos("fx") - fx0;
  REQUIRE(moved > 0.025);  // the servo moved the finger (kv overcomes friction)
  return (c.centroid()[0] - cx0) / moved;
}

}  // namespace

TEST_CASE("towel contact: a towel on the table stays put under a fingertip hovering 5 mm above", "[towel]") {
  WarningGuard guard;
  // A mocap fingertip whose lowest point is 5 mm above the towel's top surface (z = 2r),
  // sweeping 5 cm across it.
  Coupled c(scene(R"(<body name="finger" mocap="true" pos="-0.03 0 0.017">
      <geom name="tip" type="capsule" fromto="0 -0.02 0 0 0.02 0" size="0.008" contype="2" conaffinity="2"/>
      </body>)"),
            flatTowel());
  const std::vector<float> x0 = c.w.state.x;
  double max_force = 0;
  for (int k = 0; k < 1000; ++k) {
    c.d->mocap_pos[0] = -0.03 + 0.06 * k / 1000.0;
    c.step();
    const int b = mj_name2id(c.m.get(), mjOBJ_BODY, "finger");
    max_force = std::max(max_force, std::fabs(c.ts.body_wrench[6 * static_cast<size_t>(b) + 2]));
  }
  double moved = 0;
  for (size_t i = 0; i < x0.size(); ++i) moved = std::max(moved, static_cast<double>(std::fabs(c.w.state.x[i] - x0[i])));
  CHECK(moved < 1e-5);  // resting on the table: only the float rounding of gravity's push-back
  CHECK(max_force == 0.0);
  WarningGuard::checkData(c.d.get());
}

TEST_CASE("towel contact: a pressing fingertip drags the towel only if mu_tip F > mu_table (F + W)", "[towel]") {
  WarningGuard guard;
  // Threshold mass: 1.2 M = 0.5 (M + 0.1 kg) -> M* = 0.0714 kg. Ratios
  // mu_tip F / (mu_table (F + W)) of 0.7 and 1.4 on either side.
  auto massAt = [](double ratio) { return kMuTable * ratio * kTowelKg / (kMuTip - kMuTable * ratio); };
  const double below = dragFraction(massAt(0.7));
  const double above = dragFraction(massAt(1.4));
  INFO("towel moved " << below << " of the finger's travel below the threshold, " << above << " above");
  CHECK(below < 0.1);  // the finger slides over the towel
  CHECK(above > 0.8);  // the towel goes with the finger
}

namespace {

// Two fingertip capsules along x (radius 8 mm, 12 cm long) on y-slides, each pushed
// towards y = 0 by a motor of force ctrl (N), squeezing the top row of a towel
// hanging from z = 0.3 m in the x-z plane.
struct Pinch : Coupled {
  Pinch()
      : Coupled(scene(R"(
      <body name="a" pos="0 0.0099 0.3"><joint name="ya" type="slide" axis="0 1 0" damping="2"/>
        <geom name="tip_a" type="capsule" fromto="-0.06 0 0 0.06 0 0" size="0.008" mass="0.05"
              friction="1.2 0.02 0.0001" contype="2" conaffinity="2"/></body>
      <body name="b" pos="0 -0.0099 0.3"><joint name="yb" type="slide" axis="0 1 0" damping="2"/>
        <geom name="tip_b" type="capsule" fromto="-0.06 0 0 0.06 0 0" size="0.008" mass="0.05"
              friction="1.2 0.02 0.0001" contype="2" conaffinity="2"/></body>)",
                      R"(<motor name="ma" joint="ya" gear="-1"/><motor name="mb" joint="yb" gear="1"/>)"),
                hanging()) {}
  static cloth::GridDef hanging() {
    cloth::GridDef g;
    g.cols = g.rows = 11;
    g.origin = {-0.05f, 0, 0.3f};
    g.edge_u = {0.1f, 0, 0};
    g.edge_v = {0, 0, -0.1f};
    g.mass_kg = static_cast<float>(kTowelKg);
    return g;
  }
  void squeeze(double force_n) { d->ctrl[0] = d->ctrl[1] = force_n; }
  double topZ() const {  // mean height of the pinched row
    double z = 0;
    for (int c = 0; c < 11; ++c) z += w.state.x[3 * static_cast<size_t>(c) + 2] / 11;
    return z;
  }
};

}  // namespace

TEST_CASE("towel contact: a two-finger pinch holds the towel's weight when 2 mu F > W, and drops it", "[towel]") {
  WarningGuard guard;
  const double W = kTowelKg * kG;  // 0.98 N; a pinch holds it for F > W / (2 mu) = 0.41 N
  SECTION("a squeeze of 2.5x the need holds, and the towel falls when released") {
    Pinch p;
    p.squeeze(2.5 * W / (2 * kMuTip));
    p.run(1.0);
    INFO("pinched row at " << p.topZ() << " m after 1 s (started at 0.3)");
    CHECK(p.topZ() > 0.3 - 0.003);
    p.squeeze(-0.5);  // the fingers open
    p.run(0.4);
    CHECK(p.topZ() < 0.1);  // fallen most of the way to the table (free fall: 0.78 m in 0.4 s)
  }
  SECTION("a squeeze of half the need lets it slip") {
    Pinch p;
    p.squeeze(0.5 * W / (2 * kMuTip));
    p.run(0.5);
    INFO("pinched row at " << p.topZ() << " m after 0.5 s");
    CHECK(p.topZ() < 0.3 - 0.05);
  }
  SECTION("the same squeeze gives the same towel (determinism)") {
    Pinch p1, p2;
    p1.squeeze(1.0), p2.squeeze(1.0);
    p1.run(0.5), p2.run(0.5);
    CHECK(p1.w.state.x == p2.w.state.x);
    CHECK(std::equal(p1.d->qpos, p1.d->qpos + p1.m->nq, p2.d->qpos));
  }
}

TEST_CASE("towel contact: impulses on the particles sum to minus those on the bodies", "[towel]") {
  WarningGuard guard;
  // A pinch (two fingertip contacts a particle) and a press onto the table (tip and
  // table): the particles' momentum change in the contact stage, from their stored
  // positions (x and x_prev), against the wrenches the bodies receive through
  // xfrc_applied.
  for (int scene_kind = 0; scene_kind < 2; ++scene_kind) {
    std::unique_ptr<Coupled> c = scene_kind == 0 ? std::unique_ptr<Coupled>(new Pinch())
                                                 : std::make_unique<Coupled>(dragScene(0.2), flatTowel());
    if (scene_kind == 0) static_cast<Pinch&>(*c).squeeze(1.0);
    else c->d->ctrl[0] = 0.05;
    double worst = 0;
    int contacts = 0;
    for (int k = 0; k < 200; ++k) {
      mj_step1(c->m.get(), c->d.get());
      cloth::stepWorld(c->w, c->ss, c->h);
      const std::vector<float> before = c->w.state.x, before_prev = c->w.state.x_prev;
      for (int b = 0; b < c->m->nbody * 6; ++b) c->d->xfrc_applied[b] = 0;
      c->ts.written.assign(c->ts.written.size(), 0.0);
      scenario::collideTowel(c->tm, c->ts, c->m.get(), c->d.get(), c->w.model, c->w.state, c->h);
      scenario::applyTowelWrenches(c->ts, c->d.get());
      contacts += c->ts.contacts;
      for (int a = 0; a < 3; ++a) {
        double particles = 0, bodies = 0;
        for (int i = 0; i < c->w.model.particles(); ++i) {
          const size_t j = 3 * static_cast<size_t>(i) + static_cast<size_t>(a);
          // Verlet's velocity is (x - x_prev) / h: the contact changed both.
          const double dv = ((static_cast<double>(c->w.state.x[j]) - before[j]) -
                             (static_cast<double>(c->w.state.x_prev[j]) - before_prev[j])) / c->h;
          particles += dv / c->w.model.inv_mass[static_cast<size_t>(i)];
        }
        for (int b = 0; b < c->m->nbody; ++b) bodies += c->d->xfrc_applied[6 * b + a] * c->h;
        worst = std::max(worst, std::fabs(particles + bodies));
      }
      mj_step2(c->m.get(), c->d.get());
    }
    INFO("scene " << scene_kind << ": " << contacts << " contacts; worst |sum J_particles + sum J_bodies| " << worst);
    CHECK(contacts > 1000);
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("towel contact: at rest on the table the coupled energy does not grow over 60 s", "[towel]") {
  WarningGuard guard;
  // A towel on the table and a 50 g free box lying on it (carried by the towel only):
  // towel kinetic + potential energy plus MuJoCo's (the box's).
  Coupled c(scene(R"(<body name="box" pos="0.0 0.0 0.0141"><freejoint/>
      <geom name="box" type="box" size="0.02 0.02 0.01" mass="0.05" contype="2" conaffinity="2"/></body>)"),
            flatTowel());
  auto energy = [&] {
    double e = c.d->energy[0] + c.d->energy[1];
    for (int i = 0; i < c.w.model.particles(); ++i) {
      const double mass = 1.0 / c.w.model.inv_mass[static_cast<size_t>(i)];
      double v2 = 0;
      for (int k = 0; k < 3; ++k) {
        const size_t j = 3 * static_cast<size_t>(i) + static_cast<size_t>(k);
        const double v = (static_cast<double>(c.w.state.x[j]) - c.w.state.x_prev[j]) / c.h;
        v2 += v * v;
      }
      e += 0.5 * mass * v2 + mass * kG * c.w.state.x[3 * static_cast<size_t>(i) + 2];
    }
    return e;
  };
  c.run(0.1);  // the box settles onto the towel (its sinking releases energy)
  const double e0 = energy();
  double worst = -1e300;
  for (int s = 0; s < 120; ++s) {
    c.run(0.5);
    worst = std::max(worst, energy() - e0);
  }
  INFO("largest energy gain over 60 s: " << worst << " J");
  // 1e-6 J: a 50 g box rising 2 um, below anything a step could mean physically.
  CHECK(worst < 1e-6);
  const int box = mj_name2id(c.m.get(), mjOBJ_BODY, "box");
  CHECK(std::fabs(c.d->xpos[3 * box + 2] - 0.014) < 0.002);  // still on the towel
  WarningGuard::checkData(c.d.get());
}

TEST_CASE("towel contact: the four-at-once path for particles on the table gives the general path's bits", "[towel]") {
  // A fingertip pressing and dragging (its chunks take the general path, the rest of
  // the towel the vector path where the CPU has AVX), run with and without it.
  scenario::TowelContactSettings general;
  general.vector_path = false;
  Coupled a(dragScene(0.2), flatTowel()), b(dragScene(0.2), flatTowel(), general);
  a.d->ctrl[0] = b.d->ctrl[0] = 0.05;
  for (int k = 0; k < 400; ++k) {
    a.step(), b.step();
    REQUIRE(a.w.state.x == b.w.state.x);
    REQUIRE(a.w.state.x_prev == b.w.state.x_prev);
    REQUIRE(a.ts.body_wrench == b.ts.body_wrench);
    REQUIRE(a.ts.contacts == b.ts.contacts);
  }
  CHECK(std::equal(a.d->qpos, a.d->qpos + a.m->nq, b.d->qpos));
  CHECK(a.ts.particle_impulse == b.ts.particle_impulse);
  CHECK(a.ts.contacts > 100);
}
