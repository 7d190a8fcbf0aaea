#include "live/replay_video.h"

#include <cmath>
#include <memory>

#include "render/offscreen_video.h"
#include "scenario/scene_overlay.h"

namespace sticky::live {

ReplayVideoResult replayScene(session::Session& scene, const touch::tuio::ReplayResult& rec,
                              const std::vector<KeyEvent>& keys, const ReplayVideoSettings& s) {
  std::unique_ptr<render::OffscreenVideo> video;
  if (!s.video_path.empty()) {
    render::RendererSettings rs;
    rs.width = s.width, rs.height = s.height, rs.shadows = s.shadows;
    video = std::make_unique<render::OffscreenVideo>(s.video_path, scene.model(), rs, s.fps, scene.camera());
  }
  ReplayVideoResult out;
  const double dt = scene.dt();
  const long n = static_cast<long>(std::ceil(rec.end_s / dt - 1e-9));
  size_t next_frame = 0, next_key = 0;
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
    if (video && video->due(t)) {
      video->setModel(scene.model());  // a reset may have made a new one
      video->setCamera(scene.camera());  // camera keys may have moved it
      render::Overlay ov = scene.overlay();
      scenario::setOverlayText(ov, scene.status());
      video->frame(scene.data(), ov);
    }
    if (k == n) break;
    scene.step();
    ++out.steps;
  }
  out.sim_s = scene.time();
  if (video) out.video_frames = video->close();
  return out;
}

}  // namespace sticky::live
