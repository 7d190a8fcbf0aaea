// Render suite: frames per second of offscreen video for the teleop scene, bare
// MuJoCo (mjv_updateScene + mjr_render + mjr_readPixels, default settings) beside
// sticky's path (SceneRenderer with overlay + row flip + H.264 encoding) in the same
// run. time_us is the median time of one frame; error is unused (0).
#include <cstdio>
#include <memory>

#include "bench/bench.h"
#include "render/offscreen_context.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "teleop/scene.h"

namespace sticky::bench {

std::vector<Row> runRenderBench(const SuiteOptions& opt) {
  std::vector<Row> rows;
  render::OffscreenContext gl(64, 64);
  teleop::SceneSpec spec;
  spec.objects.push_back({"book", {0.95, -0.33, 0.66}, {1, 0, 0, 0}, false});
  mj::ModelPtr m = teleop::loadScene(spec);
  mj::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  render::CameraDef cam;
  cam.lookat = {0.85, -0.33, 0.7};
  cam.distance = 1.2;
  cam.azimuth_deg = 200;
  cam.elevation_deg = -35;
  const int reps = opt.quick ? 5 : 20;
  struct Size { int w, h; };
  for (const Size sz : {Size{1280, 720}, Size{640, 360}}) {
    if (opt.quick && sz.w == 640) continue;
    auto add = [&](const std::string& impl, const std::string& what, double us) {
      Row r;
      r.suite = "render";
      r.case_name = std::to_string(sz.w) + "x" + std::to_string(sz.h);
      r.impl = impl;
      r.size = sz.h;
      r.iterations = reps;
      r.time_us = us;
      r.error = 0;
      r.error_unit = "none";
      r.settings = what + " fps=" + std::to_string(static_cast<int>(1e6 / us));
      rows.push_back(r);
    };
    {  // bare MuJoCo: its defaults (shadows, 4x multisampling), pixels read back
      m->vis.global.offwidth = sz.w;
      m->vis.global.offheight = sz.h;
      mjvScene scn;
      mjvCamera c;
      mjvOption o;
      mjrContext con;
      mjv_defaultScene(&scn);
      mjv_defaultCamera(&c);
      mjv_defaultOption(&o);
      mjr_defaultContext(&con);
      mjv_makeScene(m.get(), &scn, 6000);
      mjr_makeContext(m.get(), &con, mjFONTSCALE_150);
      mjr_setBuffer(mjFB_OFFSCREEN, &con);
      c.lookat[0] = cam.lookat[0], c.lookat[1] = cam.lookat[1], c.lookat[2] = cam.lookat[2];
      c.distance = cam.distance, c.azimuth = cam.azimuth_deg, c.elevation = cam.elevation_deg;
      std::vector<unsigned char> rgb(static_cast<size_t>(sz.w) * sz.h * 3);
      const mjrRect vp{0, 0, sz.w, sz.h};
      const double us = medianTimeUs([&] {
        mjv_updateScene(m.get(), d.get(), &o, nullptr, &c, mjCAT_ALL, &scn);
        mjr_render(vp, &scn, &con);
        mjr_readPixels(rgb.data(), nullptr, vp, &con);
      }, reps, 2);
      add("mujoco", "bare mjr_render+readPixels", us);
      mjr_freeContext(&con);
      mjv_freeScene(&scn);
    }
    for (const bool shadows : {true, false}) {  // sticky: overlay, flip, and encode
      render::RendererSettings rs;
      rs.width = sz.w;
      rs.height = sz.h;
      rs.shadows = shadows;
      render::SceneRenderer r(m.get(), rs);
      r.setCamera(cam);
      render::Overlay ov;
      ov.regions.push_back({{0.87, -0.33, 0.66}, 0.26, 0.195, {1, 0.85f, 0.1f, 1}});
      for (int k = 0; k < 5; ++k) ov.markers.push_back({{0.9 + 0.02 * k, -0.3, 0.66}, 0.005, {0.1f, 1, 0.3f, 1}});
      ov.text_left = "t\nIK error";
      ov.text_right = "1.00 s\n0.10 mm";
      std::vector<std::uint8_t> rgb;
      r.render(d.get(), ov);
      r.readRgb(rgb);
      const double render_us = medianTimeUs([&] { r.render(d.get(), ov); r.readRgb(rgb); }, reps, 2);
      add("sticky", std::string("render+readback") + (shadows ? " shadows" : " no-shadows"), render_us);
      render::VideoSettings vs;
      vs.width = sz.w;
      vs.height = sz.h;
      render::VideoWriter w("/tmp/sticky_bench_render.mp4", vs);
      const double total_us = medianTimeUs([&] { r.render(d.get(), ov); r.readRgb(rgb); w.write(rgb.data()); }, reps, 2);
      w.close();
      std::remove("/tmp/sticky_bench_render.mp4");
      add("sticky", std::string("render+readback+encode") + (shadows ? " shadows" : " no-shadows"), total_us);
    }
  }
  return rows;
}

}  // namespace sticky::bench
