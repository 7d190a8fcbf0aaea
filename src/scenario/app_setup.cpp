#include "scenario/app_setup.h"

#include <array>
#include <cmath>
#include <stdexcept>

#include "cloth/colliders.h"
#include "touch/input_error.h"

namespace sticky::scenario {

namespace {

// v turned by angle_deg about the axis (Rodrigues), double precision.
std::array<double, 3> turned(const std::array<double, 4>& aa, const std::array<double, 3>& v) {
  const double l = std::hypot(aa[0], aa[1], aa[2]);
  const double k[3] = {aa[0] / l, aa[1] / l, aa[2] / l};
  const double th = aa[3] * M_PI / 180, c = std::cos(th), s = std::sin(th);
  const double kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  const double kxv[3] = {k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]};
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[static_cast<size_t>(i)] = v[static_cast<size_t>(i)] * c + kxv[i] * s + k[i] * kv * (1 - c);
  return out;
}

}  // namespace

touch::Region cameraTouchRegion(const touch::Region& region, const render::CameraDef& camera) {
  touch::Region r = region;
  r.center = camera.lookat;
  touch::Axis3 u, v;
  touch::viewPlaneAxes(camera.azimuth_deg, camera.elevation_deg, u, v);
  r.axis_u = u;
  r.axis_v = v;
  return r;
}

std::unique_ptr<cloth::ClothApp> makeClothApp(const ScenarioDef& def) {
  cloth::ClothAppSettings settings;
  if (def.scene.region) settings.region = *def.scene.region;
  if (def.scene.touch_plane == "camera") settings.region = cameraTouchRegion(settings.region, def.camera);
  if (def.scene.tear == "split") settings.tear_mode = cloth::TearMode::SplitParticles;
  settings.stick_by_contact_ellipse = def.scene.contact == "ellipse";
  settings.create_outline = def.scene.create == "outline";
  if (def.scene.iterations) settings.step.iterations = *def.scene.iterations;
  if (def.scene.substeps) settings.step.substeps = *def.scene.substeps;
  if (def.scene.repulsion_m) settings.step.repulsion_m = static_cast<float>(*def.scene.repulsion_m);
  if (def.scene.finger_radius_m) settings.finger_radius_m = static_cast<float>(*def.scene.finger_radius_m);
  auto app_ptr = std::make_unique<cloth::ClothApp>(settings);
  cloth::ClothApp& app = *app_ptr;
  if (def.scene.region) app.setAspectOverride(def.scene.region->half_y / def.scene.region->half_x);
  for (size_t k = 0; k < def.scene.cloths.size(); ++k) {
    const ClothPiece& p = def.scene.cloths[k];
    cloth::GridDef g;
    g.cols = p.particles[0];
    g.rows = p.particles[1];
    g.origin = {static_cast<float>(p.center[0] - p.size[0] / 2), static_cast<float>(p.center[1] - p.size[1] / 2),
                static_cast<float>(p.z)};
    g.edge_u = {static_cast<float>(p.size[0]), 0, 0};
    g.edge_v = {0, static_cast<float>(p.size[1]), 0};
    if (p.axisangle) {  // turned about its centre
      const std::array<double, 3> eu = turned(*p.axisangle, {p.size[0], 0, 0}), ev = turned(*p.axisangle, {0, p.size[1], 0});
      for (size_t k = 0; k < 3; ++k) {
        const double c = k < 2 ? p.center[k] : p.z;
        g.origin[k] = static_cast<float>(c - eu[k] / 2 - ev[k] / 2);
        g.edge_u[k] = static_cast<float>(eu[k]);
        g.edge_v[k] = static_cast<float>(ev[k]);
      }
    }
    g.mass_kg = static_cast<float>(p.mass_kg);
    g.wrinkle_amplitude_m = static_cast<float>(p.wrinkles[0]);
    g.wrinkle_waves = static_cast<int>(p.wrinkles[1]);
    g.fix_all = p.fixed;
    if (p.tear_ratio)
      for (int i = 0; i < 3; ++i) g.material.tear_ratio[static_cast<size_t>(i)] = static_cast<float>((*p.tear_ratio)[static_cast<size_t>(i)]);
    if (p.stiffness)
      for (int i = 0; i < 3; ++i) g.material.stiffness[static_cast<size_t>(i)] = static_cast<float>((*p.stiffness)[static_cast<size_t>(i)]);
    // The reader bounds every value, so this names a gap in its checks.
    if (!app.addCloth(g).valid())
      throw InputError(def.file, 0, "scene.cloths[" + std::to_string(k) + "]", "this cloth could not be made");
  }
  for (const ShapePiece& s : def.scene.shapes) {
    const std::array<float, 3> c{static_cast<float>(s.center[0]), static_cast<float>(s.center[1]), static_cast<float>(s.center[2])};
    cloth::Collider col;
    if (s.type == "sphere") col = cloth::sphereCollider(c, static_cast<float>(s.radius));
    else if (s.type == "box" && s.axisangle)
      col = cloth::rotatedBoxCollider(c, {static_cast<float>(s.half[0]), static_cast<float>(s.half[1]), static_cast<float>(s.half[2])},
                                      {(*s.axisangle)[0], (*s.axisangle)[1], (*s.axisangle)[2]}, (*s.axisangle)[3] * M_PI / 180);
    else if (s.type == "box")
      col = cloth::boxCollider(c, {static_cast<float>(s.half[0]), static_cast<float>(s.half[1]), static_cast<float>(s.half[2])});
    else
      col = cloth::capsuleCollider(c, {static_cast<float>(s.end[0]), static_cast<float>(s.end[1]), static_cast<float>(s.end[2])},
                                   static_cast<float>(s.radius));
    col.friction = static_cast<float>(s.friction);
    col.static_friction = static_cast<float>(s.static_friction);
    app.addCollider(col);
  }
  return app_ptr;
}

teleop::TeleopSettings teleopSettings(const ScenarioDef& def) {
  teleop::TeleopSettings s;
  s.scene.robot = true;
  s.scene.table = def.scene.table;
  for (const ObjectPiece& o : def.scene.objects) {
    teleop::ObjectPlacement p;
    p.name = o.name;
    p.pos = o.pos;
    p.quat = {std::cos(o.yaw_rad / 2), 0, 0, std::sin(o.yaw_rad / 2)};
    p.at_home = false;
    p.known = o.known;
    s.scene.objects.push_back(p);
  }
  if (def.ik_pre_wave) {
    s.scene.objects_known = true;
    s.ik.avoidance = false;
    s.ik.posture_gain = 0;
    s.ik.roll_limit_rad = M_PI;
    s.ik.stall_fallback = true;
    s.ik.bound_each_level = false;
  }
  // The region starts where the scene puts it; its size is the pad's (control_region.h)
  // unless the scene widens it and says why (ScenarioDef::region_half_reason).
  if (def.scene.region) {
    s.region.center = def.scene.region->center;
    if (!def.region_half_reason.empty()) {
      s.region.half_x_m = def.scene.region->half_x;
      s.region.half_y_m = def.scene.region->half_y;
      s.region.clamp_to_pad = false;
    }
  }
  // Hidden conditions: the task object's mass and friction, the fingertips' friction.
  if (def.hidden_def) {
    for (teleop::ObjectPlacement& p : s.scene.objects)
      if (p.name == def.hidden_def->object) {
        p.mass_scale = def.hidden.mass_scale;
        p.friction_scale = def.hidden.friction_scale;
      }
    s.scene.tip_friction = def.hidden.tip_friction;
  }
  return s;
}

}  // namespace sticky::scenario
