#include "live/replay_video.h"

#include <cmath>
#include <memory>

#include "live/live_loop.h"
#include "render/offscreen_context.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "scenario/scene_overlay.h"

namespace sticky::live {

ReplayVideoResult replayScene(session::Session& scene, const touch::tuio::ReplayResult& rec,
                              const std::vector<KeyEvent>& keys, const ReplayVideoSettings& s) {
  std::unique_ptr<render::OffscreenContext> gl;
  std::unique_ptr<render::SceneRenderer> renderer;
  std::unique_ptr<render::VideoWriter> video;
  const mjModel* drawn_model = nullptr;
  std::vector<std::uint8_t> rgb;
  render::RendererSettings rs;
  rs.width = s.width, rs.height = s.height, rs.shadows = s.shadows;
  if (!s.video_path.empty()) {
    gl = std::make_unique<render::OffscreenContext>(64, 64);
    drawn_model = scene.model();
    renderer = std::make_unique<render::SceneRenderer>(drawn_model, rs);
    renderer->setCamera(scene.camera());
    render::VideoSettings vs;
    vs.width = s.width, vs.height = s.height, vs.fps = s.fps;
    video = std::make_unique<render::VideoWriter>(s.video_path, vs);
  }
  ReplayVideoResult out;
  const double dt = scene.dt();
  const long n = static_cast<long>(std::ceil(rec.end_s / dt - 1e-9));
  size_t next_frame = 0, next_key = 0;
  double next_video = 0;
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    for (;;) {
      const bool key_ok = next_key < keys.size() && keys[next_key].t_s <= t;
      const bool frame_ok = next_frame < rec.frames.size() && rec.frames[next_frame].t_s <= t;
      if (key_ok && (!frame_ok || keys[next_key].t_s <= rec.frames[next_frame].t_s)) {
        scene.apply(keys[next_key].action, keys[next_key].down);
        ++next_key;
      } else if (frame_ok) {
        scene.ingest(rec.frames[next_frame++]);
      } else {
        break;
      }
    }
    if (video && t >= next_video - 1e-9) {
      if (scene.model() != drawn_model) {
        drawn_model = scene.model();
        renderer.reset();
        renderer = std::make_unique<render::SceneRenderer>(drawn_model, rs);
        renderer->setCamera(scene.camera());
      }
      render::Overlay ov = scene.overlay();
      scenario::setOverlayText(ov, scene.status());
      renderer->setCamera(scene.camera());  // camera keys may have moved it
      renderer->render(scene.data(), ov);
      renderer->readRgb(rgb);
      video->write(rgb.data());
      next_video += 1.0 / s.fps;
    }
    if (k == n) break;
    scene.step();
    ++out.steps;
  }
  out.sim_s = scene.time();
  if (video) {
    video->close();
    out.video_frames = video->frames();
  }
  return out;
}

}  // namespace sticky::live
