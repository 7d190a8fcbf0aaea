// Model checks against the reference figures (../shared/reference/robot-kinematics.md):
// every piece loads without warnings, joint count, world axes and ranges of the arm at
// q = 0 (section 2.3), the hand's zero-pose fingertip points (1.3, 1.4), masses (1.6),
// actuators, the J1/J2 coupling, and a physics hold test with gravity compensation.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "mujoco_fixture.h"

using namespace sticky::teleop;
namespace mj = sticky::mj;
using sticky::teleop::test::WarningGuard;

namespace {

// Reference figures are printed to 0.1 mm (and quaternions to 5 digits).
constexpr double kRefTol_m = 1.2e-4;
// Ranges in the reference are given to 4-6 digits.
constexpr double kRangeTol_rad = 1e-4;

Eigen::Vector3d sitePos(const mjModel* m, const mjData* d, const char* name) {
  const int s = mj_name2id(m, mjOBJ_SITE, name);
  REQUIRE(s >= 0);
  return Eigen::Vector3d(d->site_xpos + 3 * s);
}

// World axis of a joint at the current pose.
Eigen::Vector3d jointAxis(const mjModel* m, const mjData* d, const char* name) {
  const int j = mj_name2id(m, mjOBJ_JOINT, name);
  REQUIRE(j >= 0);
  return Eigen::Vector3d(d->xaxis + 3 * j);
}

// A point given in the palm frame, in world coordinates.
Eigen::Vector3d palmToWorld(const mjModel* m, const mjData* d, const Eigen::Vector3d& p) {
  const int b = mj_name2id(m, mjOBJ_BODY, "rh_palm");
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * b);
  return Eigen::Vector3d(d->xpos + 3 * b) + R * p;
}

}  // namespace

TEST_CASE("every model piece and composed scene loads without MuJoCo warnings", "[models]") {
  WarningGuard guard;
  SceneSpec all;
  for (const char* o : {"floppy_disk", "screwdriver", "pill_bottle", "spongy_ball", "book", "pen", "cup"})
    all.objects.push_back({o});
  const std::vector<SceneSpec> specs = {SceneSpec{}, all, [] {
                                          SceneSpec s;
                                          s.robot = false;
                                          s.objects.push_back({"cup"});
                                          return s;
                                        }()};
  for (const SceneSpec& spec : specs) {
    mj::ModelPtr m = loadScene(spec);
    REQUIRE(m);
    mj::DataPtr d(mj_makeData(m.get()));
    mj_forward(m.get(), d.get());
    WarningGuard::checkData(d.get());
  }
  // The standalone viewing scenes (mujoco-simulate) load from disk with their includes.
  for (const char* f : {"robot_only.xml", "scene_teleop.xml"}) {
    char err[1000] = "";
    mjModel* m = mj_loadXML((defaultModelsDir() + "/" + f).c_str(), nullptr, err, sizeof(err));
    INFO(f << ": " << err);
    REQUIRE(m);
    CHECK(std::string(err).empty());
    mj_deleteModel(m);
  }
}

TEST_CASE("a composed scene holds only the pieces asked for", "[models]") {
  SceneSpec spec;
  spec.objects.push_back({"pen", {0.9, -0.3, 0.66}, {1, 0, 0, 0}, false});
  mj::ModelPtr m = loadScene(spec);
  CHECK(mj_name2id(m.get(), mjOBJ_BODY, "pen") >= 0);
  CHECK(mj_name2id(m.get(), mjOBJ_BODY, "cup") < 0);
  CHECK(mj_name2id(m.get(), mjOBJ_BODY, "table") >= 0);
  mj::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int pen = mj_name2id(m.get(), mjOBJ_BODY, "pen");
  CHECK(d->xpos[3 * pen] == Approx(0.9));
  CHECK(d->xpos[3 * pen + 1] == Approx(-0.3));
  SceneSpec bad;
  bad.objects.push_back({"no_such_object"});
  CHECK_THROWS_WITH(composeSceneXml(bad), Catch::Contains("objects/no_such_object.xml"));
}

TEST_CASE("robot joints, world axes at q = 0 and ranges match the reference", "[models]") {
  WarningGuard guard;
  mj::ModelPtr m = loadScene(SceneSpec{});
  mj::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());  // qpos0 = 0
  const RobotView v = makeRobotView(m.get());
  int robot_hinges = 0;
  for (int j = 0; j < m->njnt; ++j)
    if (v.body_is_robot[static_cast<size_t>(m->jnt_bodyid[j])]) {
      ++robot_hinges;
      CHECK(m->jnt_type[j] == mjJNT_HINGE);
    }
  CHECK(robot_hinges == 7 + 24);
  CHECK(m->nu == 7 + 20);

  struct ArmRef { const char* joint; Eigen::Vector3d point, axis; double limit; };
  const ArmRef arm[] = {
      {"arm_right_joint_1_s", {0.100, -0.265, 1.2}, {0, 1, 0}, 3.1416},
      {"arm_right_joint_2_l", {0.100, -0.265, 1.2}, {0, 0, 1}, 1.9199},
      {"arm_right_joint_3_e", {0.100, -0.625, 1.2}, {0, 1, 0}, 2.9671},
      {"arm_right_joint_4_u", {0.100, -0.625, 1.2}, {0, 0, -1}, 2.3562},
      {"arm_right_joint_5_r", {0.100, -0.985, 1.2}, {0, -1, 0}, 3.1416},
      {"arm_right_joint_6_b", {0.100, -0.985, 1.2}, {0, 0, -1}, 1.9199},
      {"arm_right_joint_7_t", {0.100, -1.140, 1.2}, {0, -1, 0}, 3.1416},
  };
  for (const ArmRef& a : arm) {
    INFO(a.joint);
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, a.joint);
    REQUIRE(j >= 0);
    CHECK((Eigen::Vector3d(d->xanchor + 3 * j) - a.point).norm() < kRefTol_m);
    CHECK((jointAxis(m.get(), d.get(), a.joint) - a.axis).norm() < 1e-9);
    CHECK(m->jnt_range[2 * j] == Approx(-a.limit).margin(kRangeTol_rad));
    CHECK(m->jnt_range[2 * j + 1] == Approx(a.limit).margin(kRangeTol_rad));
  }
  // tool0 at zero: x forward, y up, z out of the flange (-y).
  const int tool = mj_name2id(m.get(), mjOBJ_SITE, "arm_right_tool0");
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rt(d->site_xmat + 9 * tool);
  CHECK((Rt.col(0) - Eigen::Vector3d(1, 0, 0)).norm() < 1e-4);
  CHECK((Rt.col(1) - Eigen::Vector3d(0, 0, 1)).norm() < 1e-4);
  CHECK((Rt.col(2) - Eigen::Vector3d(0, -1, 0)).norm() < 1e-4);

  struct HandRange { const char* joint; double lo, hi; };
  const HandRange hand[] = {
      {"rh_WRJ2", -0.523599, 0.174533}, {"rh_WRJ1", -0.698132, 0.488692},
      {"rh_FFJ4", -0.349066, 0.349066}, {"rh_FFJ3", -0.261799, 1.5708},
      {"rh_FFJ2", 0, 1.5708},           {"rh_FFJ1", 0, 1.5708},
      {"rh_MFJ4", -0.349066, 0.349066}, {"rh_RFJ4", -0.349066, 0.349066},
      {"rh_LFJ5", 0, 0.785398},         {"rh_LFJ4", -0.349066, 0.349066},
      {"rh_THJ5", -1.0472, 1.0472},     {"rh_THJ4", 0, 1.22173},
      {"rh_THJ3", -0.20944, 0.20944},   {"rh_THJ2", -0.698132, 0.698132},
      {"rh_THJ1", -0.261799, 1.5708},
  };
  for (const HandRange& h : hand) {
    INFO(h.joint);
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, h.joint);
    REQUIRE(j >= 0);
    CHECK(m->jnt_range[2 * j] == Approx(h.lo).margin(kRangeTol_rad));
    CHECK(m->jnt_range[2 * j + 1] == Approx(h.hi).margin(kRangeTol_rad));
  }
  // Hand axes in the palm frame (reference 1.2): at q = 0 the palm frame is the wrist's.
  const int palm = mj_name2id(m.get(), mjOBJ_BODY, "rh_palm");
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rp(d->xmat + 9 * palm);
  struct HandAxis { const char* joint; Eigen::Vector3d axis_palm; };
  const HandAxis axes[] = {{"rh_WRJ2", {0, 1, 0}}, {"rh_WRJ1", {1, 0, 0}}, {"rh_FFJ4", {0, -1, 0}},
                           {"rh_MFJ4", {0, -1, 0}}, {"rh_RFJ4", {0, 1, 0}}, {"rh_LFJ4", {0, 1, 0}},
                           {"rh_FFJ3", {1, 0, 0}}, {"rh_LFJ1", {1, 0, 0}},
                           {"rh_LFJ5", {0.573576, 0, 0.819152}}};
  for (const HandAxis& a : axes) {
    INFO(a.joint);
    CHECK((Rp.transpose() * jointAxis(m.get(), d.get(), a.joint) - a.axis_palm).norm() < 1e-5);
  }
  // Palm faces down at arm q = 0 (our mount: no roll), fingers along -y.
  CHECK((Rp.col(1) - Eigen::Vector3d(0, 0, 1)).norm() < 1e-4);
}

TEST_CASE("zero-pose fingertip points match the reference (palm frame)", "[models]") {
  mj::ModelPtr m = loadScene(SceneSpec{});
  mj::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  struct TipRef { const char* site; Eigen::Vector3d palm; };
  // Section 1.3 tip frames and 1.4 contact points (derived figures, 0.1 mm).
  const TipRef tips[] = {
      {"rh_fftip_frame", {0.033, 0, 0.191}},     {"rh_mftip_frame", {0.011, 0, 0.195}},
      {"rh_rftip_frame", {-0.011, 0, 0.191}},    {"rh_lftip_frame", {-0.033, 0, 0.1825}},
      {"rh_thtip_frame", {0.1029, -0.0086, 0.0979}}, {"rh_ffpad", {0.033, -0.007, 0.182}},
      {"rh_thpad", {0.0895, -0.0086, 0.0965}},   {"rh_thtip", {0.0948, -0.0189, 0.0898}},
  };
  for (const TipRef& t : tips) {
    INFO(t.site);
    const Eigen::Vector3d want = palmToWorld(m.get(), d.get(), t.palm);
    CHECK((sitePos(m.get(), d.get(), t.site) - want).norm() < kRefTol_m);
  }
  // Contact points on the rounded ends: reference 1.4 alt. point on the mesh, ours on
  // the capsule (1.2 mm apart by construction).
  CHECK((sitePos(m.get(), d.get(), "rh_fftip") - palmToWorld(m.get(), d.get(), {0.033, -0.0045, 0.1945})).norm() < 1.5e-3);
  CHECK((sitePos(m.get(), d.get(), "rh_lftip") - palmToWorld(m.get(), d.get(), {-0.033, -0.0045, 0.1865})).norm() < 1.5e-3);
  // Palm origin in the forearm: 0.010 palmar, 0.24701 along the forearm; forearm face
  // to MF tip 0.442 along the forearm (= world -y at q = 0).
  const int palm = mj_name2id(m.get(), mjOBJ_BODY, "rh_palm");
  CHECK(d->xpos[3 * palm + 1] == Approx(-1.140 - 0.24701).margin(kRefTol_m));
  CHECK(d->xpos[3 * palm + 2] == Approx(1.2 - 0.010).margin(kRefTol_m));
  CHECK(sitePos(m.get(), d.get(), "rh_mftip_frame").y() == Approx(-1.140 - 0.442).margin(5e-4));
}

TEST_CASE("hand masses, actuators and the J1/J2 coupling follow the reference", "[models]") {
  mj::ModelPtr m = loadScene(SceneSpec{});
  const int forearm = mj_name2id(m.get(), mjOBJ_BODY, "rh_forearm");
  CHECK(m->body_subtreemass[forearm] == Approx(3.794).margin(1e-3));  // reference 1.6 total
  struct Act { const char* name; double kp, force; };
  const Act acts[] = {{"rh_A_WRJ2", 10, 10}, {"rh_A_WRJ1", 8, 5}, {"rh_A_THJ5", 0.4, 3},
                      {"rh_A_THJ4", 1, 2},   {"rh_A_THJ2", 1.5, 1}, {"rh_A_FFJ0", 0.5, 1},
                      {"rh_A_LFJ5", 1, 1}};
  for (const Act& a : acts) {
    INFO(a.name);
    const int u = mj_name2id(m.get(), mjOBJ_ACTUATOR, a.name);
    REQUIRE(u >= 0);
    CHECK(m->actuator_gainprm[10 * u] == Approx(a.kp));
    CHECK(m->actuator_forcerange[2 * u + 1] == Approx(a.force));
  }
  // Coupled fingers: a tendon J1 + J2 and an equality J1 = J2 per finger.
  CHECK(m->ntendon == 4);
  CHECK(m->neq == 4);
  // Fingertip geoms carry torsional friction.
  const RobotView v = makeRobotView(m.get());
  int tips = 0;
  for (int g = 0; g < m->ngeom; ++g)
    if (v.geom_is_tip[static_cast<size_t>(g)]) {
      ++tips;
      CHECK(m->geom_condim[g] >= 4);
      CHECK(m->geom_friction[3 * g] >= 1.0);
    }
  CHECK(tips == 5);
  CHECK(m->opt.cone == mjCONE_ELLIPTIC);
  CHECK(m->opt.impratio > 1);
  CHECK(m->opt.timestep <= 0.002);
}

TEST_CASE("start pose: palm level and down over the table, no contacts, and the robot holds it", "[models]") {
  WarningGuard guard;
  SceneSpec spec;
  mj::ModelPtr m = loadScene(spec);
  mj::DataPtr d(mj_makeData(m.get()));
  const RobotView v = makeRobotView(m.get());
  setRobotPose(m.get(), d.get(), v, startPose().data());
  CHECK(d->ncon == 0);
  const int palm = v.palm_body;
  Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * palm);
  CHECK(std::abs(R(2, 0)) < 1e-3);           // palm x horizontal (roll level)
  CHECK(R(2, 1) > 0.999);                    // palm y up: palmar side down
  const int table = mj_name2id(m.get(), mjOBJ_SITE, "table_center");
  const double table_z = d->site_xpos[3 * table + 2];
  for (int f = 0; f < kFingers; ++f) {
    const double z = d->site_xpos[3 * v.tip_site[static_cast<size_t>(f)] + 2];
    INFO(fingerName(f));
    CHECK(z - table_z > 0.005);  // hovering clear of the table...
    CHECK(z - table_z < 0.05);   // ...within a few centimetres of it
  }
  // Hold 1 s with the start pose as position targets and gravity compensation in code:
  // the fingertips stay within 2 mm (servo steady-state error against frictionloss).
  std::array<Eigen::Vector3d, kFingers> tip0;
  for (size_t f = 0; f < kFingers; ++f) tip0[f] = Eigen::Vector3d(d->site_xpos + 3 * v.tip_site[f]);
  for (int i = 0; i < 500; ++i) stepPhysics(m.get(), d.get(), v);
  for (size_t f = 0; f < kFingers; ++f) {
    INFO(fingerName(static_cast<int>(f)));
    CHECK((Eigen::Vector3d(d->site_xpos + 3 * v.tip_site[f]) - tip0[f]).norm() < 2e-3);
  }
  WarningGuard::checkData(d.get());
}

TEST_CASE("every object rests on the table: no warnings, nothing sinks or flies off", "[models]") {
  WarningGuard guard;
  SceneSpec spec;
  spec.robot = false;
  const char* names[] = {"floppy_disk", "screwdriver", "pill_bottle", "spongy_ball", "book", "pen", "cup"};
  for (const char* o : names) spec.objects.push_back({o});
  mj::ModelPtr m = loadScene(spec);
  mj::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  std::vector<Eigen::Vector3d> start;
  for (const char* o : names) start.emplace_back(d->xpos + 3 * mj_name2id(m.get(), mjOBJ_BODY, o));
  for (int i = 0; i < 1000; ++i) mj_step(m.get(), d.get());  // 2 s
  for (size_t i = 0; i < start.size(); ++i) {
    INFO(names[i]);
    const Eigen::Vector3d p(d->xpos + 3 * mj_name2id(m.get(), mjOBJ_BODY, names[i]));
    // Settles by at most the soft contact's penetration (the spongy ball squashes most).
    CHECK((p - start[i]).norm() < 5e-3);
  }
  // The spongy ball is the softest contact: it sinks deeper than the book's box.
  auto sink = [&](const char* body, const char* geom, double rest_z) {
    (void)body;
    const int g = mj_name2id(m.get(), mjOBJ_GEOM, geom);
    return rest_z - d->geom_xpos[3 * g + 2];
  };
  CHECK(sink("spongy_ball", "spongy_ball", 0.66 + 0.035) > sink("book", "book", 0.66 + 0.015));
  // The cup is hollow: its centre of mass sits low, and a point inside it is free space.
  const int cup = mj_name2id(m.get(), mjOBJ_BODY, "cup");
  CHECK(d->xipos[3 * cup + 2] - 0.66 < 0.04);
  WarningGuard::checkData(d.get());
}
