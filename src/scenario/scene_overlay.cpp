#include "scenario/scene_overlay.h"

#include <algorithm>
#include <cstdio>

#include "cloth/cloth_app.h"
#include "teleop/teleop_app.h"
#include "touch/region.h"

namespace sticky::scenario {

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
  for (const auto& f : app.fingers()) {
    render::Overlay::Disk d;
    d.center = {f.p[0], f.p[1], std::max(0.0f, f.p[2]) + 0.008};  // drawn just above the cloth it holds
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
  const auto& r = app.region();
  ov.regions.push_back({{r.center[0], r.center[1], r.center[2]}, r.half_x, r.half_y, {1.0f, 0.85f, 0.1f, 1.0f}});
  // Every touch as a small white dot at its pad point on the region plane, drawn below
  // the finger disks: it shows where a lifted finger's touch is on the pad.
  for (const touch::Touch& t : frame.touches) {
    render::Overlay::Marker m;
    const auto p = touch::padToWorld(r, t.u, t.v);
    m.center = {p[0], p[1], p[2] + 0.004};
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
  char buf[256];
  std::snprintf(buf, sizeof buf, "t\nIK error\nfingers\nstalled");
  ov.text_left = buf;
  int active = 0;
  for (bool a : ik.active) active += a ? 1 : 0;
  std::snprintf(buf, sizeof buf, "%.2f s\n%.2f mm\n%d\n%s", app.time(), ik.error_m * 1000, active,
                ik.stalled ? "yes" : "no");
  ov.text_right = buf;
  return ov;
}

}  // namespace sticky::scenario
