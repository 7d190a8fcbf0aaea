#include "scenario/scene_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cloth/cloth_app.h"
#include "scenario/towel.h"
#include "teleop/teleop_app.h"
#include "touch/region.h"
#include "touch/text.h"

namespace sticky::scenario {

void setOverlayText(render::Overlay& ov, const StatusLines& lines) {
  ov.text_left.clear();
  ov.text_right.clear();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i) ov.text_left += '\n', ov.text_right += '\n';
    ov.text_left += lines[i].first;
    ov.text_right += lines[i].second.empty() ? std::string(" ") : lines[i].second;
  }
}

StatusLines clothStatus(const cloth::ClothApp& app, const touch::TouchFrame& latest) {
  using text::number;
  StatusLines s;
  s.emplace_back("t", number("%.2f s", app.time()));
  s.emplace_back("mode", cloth::clothModeName(app.mode()));
  s.emplace_back("lift / top only",
                 std::string(app.liftHotkey() ? "on" : "off") + " / " + (app.stickToTopOnly() ? "on" : "off"));
  s.emplace_back("finger radius", number("%.1f cm", app.fingerRadius() * 100.0));
  s.emplace_back("tear threshold", number("x%.2f", app.tearScale()));
  s.emplace_back("create", app.createOutline() ? "any outline" : "rectangle");
  s.emplace_back("contact", app.contactEllipse() ? "2Dblb ellipse" : "disc");
  s.emplace_back("tearing", app.tearMode() == cloth::TearMode::SplitParticles ? "split (area kept)" : "remove");
  s.emplace_back("repulsion", app.repulsion() > 0 ? number("%.1f mm", app.repulsion() * 1000.0) : std::string("off"));
  {  // the touch plane: the thesis's floor plane, or tilted (a camera's view plane)
    const auto& r = app.region();
    const double tilt = std::acos(std::clamp(touch::regionNormal(r)[2], -1.0, 1.0)) * 180 / M_PI;
    s.emplace_back("touch plane", touch::isLevel(r) ? std::string("floor") : number("tilted %.0f deg", tilt));
  }
  if (!app.lastEdit().reason.empty()) s.emplace_back("last swipe", app.lastEdit().reason);
  s.emplace_back("touches / fingers",
                 std::to_string(latest.touches.size()) + " / " + std::to_string(app.fingers().size()));
  s.emplace_back("cloths / pins",
                 std::to_string(app.world().cloths.size()) + " / " + std::to_string(app.pins().size()));
  return s;
}

StatusLines teleopStatus(const teleop::TeleopApp& app, const touch::TouchFrame& latest, const Towel* towel) {
  using text::number;
  const auto& ik = app.ik();
  int active = 0;
  for (bool a : ik.active) active += a ? 1 : 0;
  StatusLines s;
  s.emplace_back("t", number("%.2f s", app.time()));
  s.emplace_back("IK error", number("%.2f mm", ik.error_m * 1000));
  s.emplace_back("touches / fingers", std::to_string(latest.touches.size()) + " / " + std::to_string(active));
  s.emplace_back("stalled", ik.stalled ? "yes" : "no");
  s.emplace_back("region z", number("%.3f m", app.region().region.center[2]));
  s.emplace_back("tilt", latest.tilt_rad ? number("%.2f rad", *latest.tilt_rad) : std::string("-"));
  if (towel) s.emplace_back("towel held", std::to_string(towel->heldParticles()) + " particles (by friction)");
  return s;
}

void visibleTrianglesByCloth(const cloth::ClothApp& app, std::vector<std::vector<std::int32_t>>& tris) {
  const std::vector<std::int32_t> all = app.visibleTriangles();
  tris.resize(app.world().cloths.size());
  for (auto& t : tris) t.clear();
  for (size_t k = 0; k + 2 < all.size(); k += 3) {
    const int c = app.world().model.cloth_of[static_cast<size_t>(all[k])];
    tris[static_cast<size_t>(c)].insert(tris[static_cast<size_t>(c)].end(), all.begin() + long(k), all.begin() + long(k) + 3);
  }
}

render::Overlay clothOverlay(const cloth::ClothApp& app, const std::vector<std::vector<std::int32_t>>& tris,
                             const touch::TouchFrame& frame) {
  render::Overlay ov;
  const auto& r = app.region();
  const bool level = touch::isLevel(r);
  const touch::Axis3 n = touch::regionNormal(r);
  for (const auto& f : app.fingers()) {
    render::Overlay::Disk d;
    if (level) {
      d.center = {f.p[0], f.p[1], std::max(0.0f, f.p[2]) + 0.008};  // drawn just above the cloth it holds
    } else {  // on a tilted touch plane: just out of it, towards the camera
      d.center = {f.p[0] + 0.008 * n[0], f.p[1] + 0.008 * n[1], f.p[2] + 0.008 * n[2]};
      d.normal = n;
    }
    d.radius = f.radius;
    d.rgba = f.pinched ? render::Rgba{1.0f, 0.4f, 0.9f, 1.0f} : render::Rgba{0.1f, 0.5f, 1.0f, 1.0f};
    ov.touches.push_back(d);
  }
  for (const auto& p : app.pins()) {
    render::Overlay::Marker mk;
    mk.center = {p.p[0], p.p[1], p.p[2] + 0.01};
    mk.radius = 0.008;
    mk.rgba = {0.9f, 0.1f, 0.1f, 1.0f};
    ov.markers.push_back(mk);
  }
  ov.regions.push_back({{r.center[0], r.center[1], r.center[2]}, r.half_x, r.half_y, {1.0f, 0.85f, 0.1f, 1.0f},
                        r.axis_u, r.axis_v});
  // Every touch as a small white dot at its pad point on the region plane, drawn below
  // the finger disks: it shows where a lifted finger's touch is on the pad.
  for (const touch::Touch& t : frame.touches) {
    render::Overlay::Marker m;
    const auto p = touch::padToWorld(r, t.u, t.v);
    m.center = level ? render::Vec3{p[0], p[1], p[2] + 0.004}
                     : render::Vec3{p[0] + 0.004 * n[0], p[1] + 0.004 * n[1], p[2] + 0.004 * n[2]};
    m.radius = 0.005;
    m.rgba = {1.0f, 1.0f, 1.0f, 1.0f};
    ov.markers.push_back(m);
  }
  // One mesh per cloth, each lifted by a millimetre per layer for display only:
  // stacked cloths share a height (there is no cloth-cloth collision) and would
  // otherwise fight in the depth buffer.
  static const render::Rgba kColors[] = {{0.85f, 0.35f, 0.25f, 1}, {0.25f, 0.55f, 0.85f, 1},
                                         {0.35f, 0.7f, 0.35f, 1}, {0.85f, 0.7f, 0.25f, 1}};
  const cloth::ClothWorld& w = app.world();
  for (size_t c = 0; c < w.cloths.size(); ++c) {
    render::MeshView mv;
    mv.xyz = app.positions().data();
    mv.n_vertices = static_cast<int>(app.positions().size() / 3);
    mv.tri = tris[c].data();
    mv.n_triangles = static_cast<int>(tris[c].size() / 3);
    mv.front = kColors[c % 4];
    mv.back = {mv.front[0] * 0.65f, mv.front[1] * 0.65f, mv.front[2] * 0.65f, 1};
    mv.z_offset = 0.001f * static_cast<float>(w.cloths[c].layer);
    ov.meshes.push_back(mv);
  }
  return ov;
}

render::Overlay teleopOverlay(const teleop::TeleopApp& app, const touch::TouchFrame& frame) {
  render::Overlay ov;
  const auto& r = app.region().region;
  ov.regions.push_back({{r.center[0], r.center[1], r.center[2]}, r.half_x, r.half_y, {1.0f, 0.85f, 0.1f, 1.0f}});
  for (const auto& t : frame.touches) {
    render::Overlay::Disk disk;
    const auto p = touch::padToWorld(r, t.u, t.v);
    disk.center = {p[0], p[1], p[2]};
    disk.radius = 0.008;
    ov.touches.push_back(disk);
  }
  const auto& ik = app.ik();
  for (int f = 0; f < teleop::kFingers; ++f) {
    if (!ik.active[static_cast<size_t>(f)]) continue;
    render::Overlay::Marker mk;
    const auto& p = ik.target[static_cast<size_t>(f)];
    mk.center = {p.x(), p.y(), p.z()};
    mk.radius = 0.005;
    ov.markers.push_back(mk);
  }
  setOverlayText(ov, teleopStatus(app, frame, nullptr));
  return ov;
}

}  // namespace sticky::scenario
