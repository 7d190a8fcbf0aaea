// A touch plane that follows the camera (thesis ch. 4: "allowing manipulation of the
// control plane by interactively moving the camera"): the region's axes are the
// camera's right and up (touch::viewPlaneAxes), fingers drag within that plane and lift
// along its normal; a ramp is a rotated box with static friction.
#include <catch2/catch.hpp>

#include <cstring>

#include "cloth/colliders.h"
#include "cloth_test_context.h"

using namespace clothtest;

namespace {

// Points on a tilted plane are sums of a few products of order 1 m: float32 and
// double rounding stay far below a micrometre.
constexpr double kPlaneRoundM = 1e-6;

touch::Region cameraRegion(double az_deg, double el_deg, const std::array<double, 3>& lookat, double half_x = 0.3) {
  touch::Region r;
  r.center = lookat;
  r.half_x = half_x;
  r.half_y = half_x * 0.75;
  touch::viewPlaneAxes(az_deg, el_deg, r.axis_u, r.axis_v);
  return r;
}

// A cloth of size w x w lying in the region's plane, centred `lift` above its centre.
GridDef clothInPlane(const touch::Region& r, double w, double lift, int side = 13) {
  const touch::Axis3 n = touch::regionNormal(r);
  GridDef d;
  d.cols = d.rows = side;
  for (size_t k = 0; k < 3; ++k) {
    d.origin[k] = static_cast<float>(r.center[k] + lift * n[k] - w / 2 * r.axis_u[k] - w / 2 * r.axis_v[k]);
    d.edge_u[k] = static_cast<float>(w * r.axis_u[k]);
    d.edge_v[k] = static_cast<float>(w * r.axis_v[k]);
  }
  d.mass_kg = static_cast<float>(0.2 * w * w);
  return d;
}

touch::TouchFrame frameAt(double t, double u, double v) {
  touch::TouchFrame f;
  f.t_s = t;
  touch::Touch tc;
  tc.uid = 1;
  tc.u = u;
  tc.v = v;
  f.touches.push_back(tc);
  return f;
}

// The particle nearest p.
int nearest(const ClothWorld& w, const std::array<double, 3>& p) {
  int best = 0;
  double bd = 1e300;
  for (int i = 0; i < w.model.particles(); ++i) {
    const auto q = pos(w, i);
    const double d = std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
    if (d < bd) bd = d, best = i;
  }
  return best;
}

double along(const std::array<float, 3>& a, const std::array<float, 3>& b, const touch::Axis3& e) {
  return (double(b[0]) - a[0]) * e[0] + (double(b[1]) - a[1]) * e[1] + (double(b[2]) - a[2]) * e[2];
}

}  // namespace

TEST_CASE("touch plane: a camera straight down at azimuth 90 gives the thesis's plane, bit for bit",
          "[cloth][touch_plane]") {
  touch::Axis3 u, v;
  touch::viewPlaneAxes(90, -90, u, v);
  CHECK(u == touch::Axis3{1, 0, 0});
  CHECK(v == touch::Axis3{0, 1, 0});
  touch::Region level;
  level.center = {0.1, -0.05, 0.0};
  touch::Region cam = level;
  cam.axis_u = u;
  cam.axis_v = v;
  REQUIRE(touch::isLevel(cam));
  // The mappings: identical bytes on a grid of pad points (the thesis's formulas).
  for (double pu = -0.1; pu <= 1.1; pu += 0.0625)
    for (double pv = -0.1; pv <= 1.1; pv += 0.0625) {
      const auto a = touch::padToWorld(level, pu, pv), b = touch::padToWorld(cam, pu, pv);
      CHECK(std::memcmp(a.data(), b.data(), sizeof a) == 0);
      const auto pa = touch::worldToPad(level, a[0], a[1]), pb = touch::worldToPad(cam, a[0], a[1]);
      CHECK(std::memcmp(pa.data(), pb.data(), sizeof pa) == 0);
    }
  // The tilted-plane formulas agree with the level ones on the thesis's axes: a region
  // off the level path only by a 1e-300 tilt maps every pad point to the same place.
  touch::Region general = level;
  general.axis_u = {1, 0, 1e-300};
  REQUIRE_FALSE(touch::isLevel(general));
  for (double pu = -0.1; pu <= 1.1; pu += 0.0625)
    for (double pv = -0.1; pv <= 1.1; pv += 0.0625) {
      const auto a = touch::padToWorld(level, pu, pv), g = touch::padToWorld(general, pu, pv);
      for (size_t k = 0; k < 3; ++k) CHECK(g[k] == Approx(a[k]).margin(1e-15));
      const auto pa = touch::worldToPad(level, a[0], a[1]), pg = touch::worldToPad(general, a[0], a[1]);
      CHECK(pg[0] == Approx(pa[0]).margin(1e-12));
      CHECK(pg[1] == Approx(pa[1]).margin(1e-12));
      const auto va = touch::padVelocityToWorld(level, pu, pv), vg = touch::padVelocityToWorld(general, pu, pv);
      for (size_t k = 0; k < 3; ++k) CHECK(vg[k] == Approx(va[k]).margin(1e-15));
    }
  // A whole drag with lifting: the same state, byte for byte.
  auto run = [](const touch::Region& r) {
    ClothAppSettings st;
    st.region = r;
    ClothApp app(st);
    app.addCloth(flatCloth(0, 0, 0.4, 0.4));
    Script s(app);
    s.finger({{0.05, -0.1, 0.0}, {0.8, 0.1, 0.05}});
    s.finger({{0.05, 0.1, 0.05}, {0.5, 0.12, 0.05}, {0.8, 0.0, 0.0}});
    app.play(s.frames(), 0.4);
    app.setLiftHotkey(true);
    app.play(s.frames(), 1.2);
    return app.world().state.x;
  };
  const std::vector<float> a = run(level), b = run(cam);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

TEST_CASE("touch plane: the pad centre maps to the plane's point; the plane faces the camera",
          "[cloth][touch_plane]") {
  const touch::Region r = cameraRegion(35, -50, {0.2, -0.1, 0.3});
  const auto c = touch::padToWorld(r, 0.5, 0.5);
  CHECK(c == r.center);
  const auto uv = touch::worldToPad(r, r.center[0], r.center[1]);
  CHECK(uv[0] == Approx(0.5).margin(1e-12));
  CHECK(uv[1] == Approx(0.5).margin(1e-12));
  // Orthonormal, and the normal is minus MuJoCo's free-camera forward direction.
  const touch::Axis3 n = touch::regionNormal(r);
  const double az = 35 * M_PI / 180, el = -50 * M_PI / 180;
  CHECK(n[0] == Approx(-std::cos(el) * std::cos(az)).margin(1e-12));
  CHECK(n[1] == Approx(-std::cos(el) * std::sin(az)).margin(1e-12));
  CHECK(n[2] == Approx(-std::sin(el)).margin(1e-12));
  CHECK(touch::dot(r.axis_u, r.axis_v) == Approx(0).margin(1e-15));
  CHECK(r.axis_u[2] == 0);  // the camera's right is level: pad x never climbs
  // worldToPad inverts padToWorld for points on the plane (by their x, y).
  for (double pu : {0.1, 0.5, 0.93})
    for (double pv : {0.0, 0.4, 0.8}) {
      const auto w = touch::padToWorld(r, pu, pv);
      const auto back = touch::worldToPad(r, w[0], w[1]);
      CHECK(back[0] == Approx(pu).margin(1e-12));
      CHECK(back[1] == Approx(pv).margin(1e-12));
    }
}

TEST_CASE("touch plane: a drag of d moves a stuck particle by d·2a along the plane's axis, 0 along its normal",
          "[cloth][touch_plane]") {
  const touch::Region r = cameraRegion(20, -55, {0.0, 0.0, 0.5});
  const touch::Axis3 n = touch::regionNormal(r);
  ClothAppSettings st;
  st.region = r;
  ClothApp app(st);
  REQUIRE_FALSE(touch::isLevel(app.region()));
  app.addCloth(clothInPlane(r, 0.3, 0.002));
  const int i = nearest(app.world(), r.center);
  app.ingest(frameAt(0, 0.5, 0.5));
  app.step();
  REQUIRE(app.fingers().at(0).stuck > 1);
  REQUIRE(app.world().state.n_stuck[i] == 1);
  const auto p0 = pos(app.world(), i);
  // Pad x by du: along axis_u by du·2a, nothing along v or the normal.
  const double du = 0.1;
  app.ingest(frameAt(0.1, 0.5 + du, 0.5));
  app.step();
  const auto p1 = pos(app.world(), i);
  CHECK(along(p0, p1, r.axis_u) == Approx(du * 2 * r.half_x).margin(kPlaneRoundM));
  CHECK(along(p0, p1, r.axis_v) == Approx(0).margin(kPlaneRoundM));
  CHECK(along(p0, p1, n) == Approx(0).margin(kPlaneRoundM));
  // Pad up by dv: along axis_v by dv·2b.
  const double dv = 0.08;
  app.ingest(frameAt(0.2, 0.5 + du, 0.5 - dv));
  app.step();
  const auto p2 = pos(app.world(), i);
  CHECK(along(p1, p2, r.axis_v) == Approx(dv * 2 * r.half_y).margin(kPlaneRoundM));
  CHECK(along(p1, p2, r.axis_u) == Approx(0).margin(kPlaneRoundM));
  CHECK(along(p1, p2, n) == Approx(0).margin(kPlaneRoundM));
  // Lifting: pad up moves along the normal (towards the camera), not along v.
  app.setLiftHotkey(true);
  app.ingest(frameAt(0.3, 0.5 + du, 0.5 - dv));  // the hot-key is read when fingers are updated
  app.ingest(frameAt(0.4, 0.5 + du, 0.5 - 2 * dv));
  app.step();
  const auto p3 = pos(app.world(), i);
  CHECK(along(p2, p3, n) == Approx(dv * 2 * r.half_y).margin(kPlaneRoundM));
  CHECK(along(p2, p3, r.axis_v) == Approx(0).margin(kPlaneRoundM));
  // ...and never below the plane: pad down past the start stops on it.
  app.ingest(frameAt(0.5, 0.5 + du, 0.5 + 0.3));
  app.step();
  const auto f = app.fingers().at(0).p;
  CHECK(along({float(r.center[0]), float(r.center[1]), float(r.center[2])}, f, n) == Approx(0).margin(kPlaneRoundM));
}

TEST_CASE("touch plane: a finger captures by distance within the plane, not in xy", "[cloth][touch_plane]") {
  // A steep plane (60° from level): in xy the cloth is foreshortened by cos 60° along
  // v, so an xy disc would hold twice the rows a disc in the plane holds.
  const touch::Region r = cameraRegion(90, -30, {0.0, 0.0, 0.5});
  ClothAppSettings st;
  st.region = r;
  st.finger_radius_m = 0.0505f;  // 5 cm and a little: no lattice point sits on the rim
  ClothApp app(st);
  app.addCloth(clothInPlane(r, 0.3, 0.0, 31));  // 1 cm spacing
  app.ingest(frameAt(0, 0.5, 0.5));
  const int held = app.fingers().at(0).stuck;
  // Particles within 5 cm in the plane on a 1 cm grid: the lattice points in a disc of
  // radius 5 (81 of them).
  CHECK(held == 81);
}

TEST_CASE("rotated box: turned 90° about z it is the box with x and y swapped; its faces push along its axes",
          "[cloth][collide][touch_plane]") {
  const Collider a = rotatedBoxCollider({0.1f, 0.2f, 0.3f}, {0.2f, 0.1f, 0.05f}, {0, 0, 1}, M_PI / 2);
  const Collider b = boxCollider({0.1f, 0.2f, 0.3f}, {0.1f, 0.2f, 0.05f});
  for (const auto& q : std::vector<std::array<float, 3>>{{0.15f, 0.37f, 0.31f}, {0.05f, 0.2f, 0.34f}, {0.19f, 0.1f, 0.27f}}) {
    std::array<float, 3> pa = q, pb = q, na{}, nb{};
    REQUIRE(projectOut(b, 0.002f, pb, nb));
    REQUIRE(projectOut(a, 0.002f, pa, na));
    for (size_t k = 0; k < 3; ++k) {
      CHECK(pa[k] == Approx(pb[k]).margin(1e-6));
      CHECK(na[k] == Approx(nb[k]).margin(1e-6));
    }
  }
  // A 30° ramp (rising along +x): a point just under its top face leaves along the
  // face's normal (-sin 30°, 0, cos 30°) to offset above it.
  const Collider ramp = rotatedBoxCollider({0, 0, 0}, {0.3f, 0.2f, 0.04f}, {0, 1, 0}, -M_PI / 6);
  const std::array<double, 3> nt{-0.5, 0, std::sqrt(0.75)};
  std::array<float, 3> p{static_cast<float>(0.035 * nt[0]), 0, static_cast<float>(0.035 * nt[2])}, n{};
  REQUIRE(projectOut(ramp, 0.002f, p, n));
  for (size_t k = 0; k < 3; ++k) CHECK(n[k] == Approx(nt[k]).margin(1e-6));
  CHECK(p[0] * nt[0] + p[2] * nt[2] == Approx(0.042).margin(1e-6));
  // Angle 0 is the axis-aligned box itself.
  CHECK(rotatedBoxCollider({0, 0, 0}, {1, 1, 1}, {0, 1, 0}, 0).rot == boxCollider({0, 0, 0}, {1, 1, 1}).rot);
}

TEST_CASE("static friction: a cloth rests on a 30° ramp when tan 30° < mu_s, and creeps without it",
          "[cloth][collide][touch_plane]") {
  auto slide = [](float mu_s) {
    const touch::Region r = cameraRegion(0, -60, {0, 0, 0.25});
    ClothAppSettings st;
    st.step.iterations = 10;
    st.step.substeps = 4;
    ClothApp app(st);
    Collider ramp = rotatedBoxCollider({0.02f, 0, static_cast<float>(0.25 - 0.04 * std::sqrt(0.75))}, {0.3f, 0.25f, 0.04f},
                                       {0, 1, 0}, -M_PI / 6);
    ramp.friction = 0.5f;
    ramp.static_friction = mu_s;
    app.addCollider(ramp);
    app.addCloth(clothInPlane(r, 0.24, 0.002));
    const auto c0 = centroid(app.world().model, app.world().state);
    for (int k = 0; k < 120; ++k) app.step();  // 2 s
    const auto c1 = centroid(app.world().model, app.world().state);
    return -(c1[0] - c0[0]) * std::sqrt(0.75) - (c1[2] - c0[2]) * 0.5;  // down the slope, m
  };
  CHECK(std::fabs(slide(1.0f)) < 1e-4);  // tan 30° = 0.577 < 1: at rest
  CHECK(slide(0.0f) > 0.02);             // kinetic friction only: slides
  CHECK(slide(0.4f) > 0.02);             // tan 30° > 0.4: slides
}

TEST_CASE("a cloth on a 30° ramp dragged 10 cm up the slope on the camera plane moves 10 cm within 1.5 cm",
          "[cloth][task][touch_plane]") {
  // The ramp of scenarios/cloth/slope.yaml: top face through (0, 0, 0.25), the camera
  // square-on (azimuth 0, elevation -60), so the touch plane is the top face.
  auto drag = [](bool camera_plane, double& up, double& normal, double& side, int& inside_held) {
    touch::Region r = cameraRegion(0, -60, {0, 0, 0.25}, 0.25);
    const touch::Region on_ramp = r;
    if (!camera_plane) {  // the thesis's plane through the same point
      r.axis_u = {1, 0, 0};
      r.axis_v = {0, 1, 0};
    }
    ClothAppSettings st;
    st.step.iterations = 10;
    st.step.substeps = 4;
    st.finger_radius_m = 0.05f;
    st.region = r;
    ClothApp app(st);
    Collider ramp = rotatedBoxCollider({0.02f, 0, static_cast<float>(0.25 - 0.04 * std::sqrt(0.75))}, {0.3f, 0.25f, 0.04f},
                                       {0, 1, 0}, -M_PI / 6);
    ramp.friction = 0.5f;
    ramp.static_friction = 1.0f;
    app.addCollider(ramp);
    GridDef g = clothInPlane(on_ramp, 0.24, 0.002);
    g.mass_kg = 0.03f;
    app.addCloth(g);
    const auto c0 = centroid(app.world().model, app.world().state);
    // One finger at the cloth's middle slides 10 cm up the slope (the script's world
    // point 10 cos 30° cm along x), then lets go.
    Script s(app);
    s.finger({{0.2, 0.0, 0.0}, {1.2, 0.1 * std::sqrt(0.75), 0.0}});
    app.play(s.frames(), 1.2);
    inside_held = 0;
    for (int i = 0; i < app.world().model.particles(); ++i) {
      std::array<float, 3> p = pos(app.world(), i), nn{};
      if (app.world().state.n_stuck[i] > 0 && projectOut(ramp, -0.001f, p, nn)) ++inside_held;
    }
    touch::TouchFrame none;
    none.t_s = 1.2;
    app.ingest(none);
    app.play({}, 2.5);
    const auto c1 = centroid(app.world().model, app.world().state);
    const std::array<float, 3> a{float(c0[0]), float(c0[1]), float(c0[2])}, b{float(c1[0]), float(c1[1]), float(c1[2])};
    up = along(a, b, on_ramp.axis_v);
    normal = along(a, b, touch::regionNormal(on_ramp));
    side = along(a, b, on_ramp.axis_u);
  };
  double up = 0, normal = 0, side = 0;
  int inside = 0;
  drag(true, up, normal, side, inside);
  CHECK(up == Approx(0.10).margin(0.015));
  CHECK(std::fabs(normal) < 0.003);
  CHECK(std::fabs(side) < 0.01);
  CHECK(inside == 0);
  // The thesis's level plane: the same script drags horizontally, pushing the held
  // patch into the ramp (colliders skip stuck particles), 8.7 cm x tan 30° = 5 cm deep.
  drag(false, up, normal, side, inside);
  CHECK(inside > 10);
}

TEST_CASE("touch plane: a rectangle drawn in create mode on a tilted plane lies in it, edges along its axes",
          "[cloth][touch_plane][creation]") {
  const touch::Region r = cameraRegion(0, -60, {0, 0, 0.3});
  ClothAppSettings st;
  st.region = r;
  ClothApp app(st);
  app.setMode(ClothMode::Create);
  // A closed stroke round pad [0.3, 0.7] x [0.35, 0.65], drawn in 1 s.
  touch::TrackDef def;
  touch::TrackTouch tt;
  tt.id = 1;
  tt.keys = {{0.1, 0.3, 0.35}, {0.35, 0.7, 0.35}, {0.6, 0.7, 0.65}, {0.85, 0.3, 0.65}, {1.1, 0.3, 0.36}};
  def.touches.push_back(tt);
  app.play(touch::sampleTrack(def), touch::trackEnd(def) + 0.05);
  REQUIRE(app.lastCreation().ok);
  const ClothWorld& w = app.world();
  REQUIRE(w.cloths.size() == 1);
  const ClothInfo& ci = w.cloths[0];
  const touch::Axis3 n = touch::regionNormal(r);
  const auto p0 = pos(w, ci.first_particle), p1 = pos(w, ci.first_particle + ci.cols - 1),
             p2 = pos(w, ci.first_particle + ci.cols * (ci.rows - 1));
  // Width 0.4 x 2a along u, height 0.3 x 2b along v, nothing along the normal (the
  // cloth has fallen a few frames since, as a whole: its shape is the drawn one).
  CHECK(along(p0, p1, r.axis_u) == Approx(0.4 * 2 * r.half_x).margin(1e-4));
  CHECK(along(p0, p1, n) == Approx(0).margin(1e-4));
  CHECK(along(p0, p2, r.axis_v) == Approx(0.3 * 2 * r.half_y).margin(1e-4));
  CHECK(along(p0, p2, n) == Approx(0).margin(1e-4));
  CHECK(ci.cols == static_cast<int>(std::lround(0.4 * 2 * r.half_x / 0.025)) + 1);
  // Its corner started at the stroke's pad corner (u 0.3, v 0.65), one surface offset
  // out along the normal; since then it only fell (no component along u).
  const auto c = touch::padToWorld(r, 0.3, 0.65);
  const std::array<float, 3> cf{float(c[0]), float(c[1]), float(c[2])};
  CHECK(along(cf, p0, r.axis_u) == Approx(0).margin(1e-4));
}
