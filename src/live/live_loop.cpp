#include "live/live_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

#include "live/loopback_sender.h"
#include "live/mouse_touches.h"
#include "live/pad_view.h"
#include "live/window.h"
#include "render/offscreen_context.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "scenario/scene_overlay.h"
#include "touch/text.h"

namespace sticky::live {

namespace {

constexpr double kTiltStepRad = 0.05;    // one wheel step or w / s
constexpr double kTiltMaxRad = 0.6;
constexpr double kTiltSendHz = 30;       // the stand-in accelerometer's rate while tilted
constexpr double kKeepaliveS = 0.25;     // re-send held mouse touches this often (touch timeout)

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void writeInfo(const std::string& path, const LoopSettings& s, const PadView& pad) {
  nlohmann::ordered_json j;
  j["width"] = s.width;
  j["height"] = s.height;
  nlohmann::ordered_json c = nlohmann::ordered_json::array();
  for (const auto& p : pad.corners()) c.push_back({p[0], p[1]});
  j["pad_corners_px"] = c;  // pad (0,0), (1,0), (1,1), (0,1)
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << j.dump() << '\n';
  }
  std::rename(tmp.c_str(), path.c_str());
}

}  // namespace

double LoopStats::latencyQuantile(double q) const {
  if (latency_ms.empty()) return std::nan("");
  std::vector<double> v = latency_ms;
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[k];
}

std::string LoopStats::summary() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s %.1f s wall, %.1f s simulated, %llu steps (%llu dropped), %llu frames rendered (%.1f ms), "
                "%llu presented (%.1f fps, %.1f ms), %llu video frames, latency p50 %.1f ms p95 %.1f ms (%zu)",
                windowed ? "window" : "headless", wall_s, sim_s, static_cast<unsigned long long>(steps),
                static_cast<unsigned long long>(steps_dropped), static_cast<unsigned long long>(frames_rendered),
                render_ms_mean, static_cast<unsigned long long>(frames_presented), presentFps(), present_ms_mean,
                static_cast<unsigned long long>(video_frames), latencyQuantile(0.5), latencyQuantile(0.95),
                latency_ms.size());
  return buf;
}

std::vector<std::pair<std::string, std::string>> helpLines(const LiveScene& scene) {
  std::vector<std::pair<std::string, std::string>> l;
  l.emplace_back("left drag", "one finger");
  l.emplace_back("Ctrl + click", "leave a finger down (drag it later)");
  l.emplace_back("right click", "lift a held finger");
  l.emplace_back("x", "lift all mouse fingers");
  l.emplace_back("wheel / w s / 0", "tilt up / down / level");
  for (const KeyBinding& k : scene.keys()) l.emplace_back(k.label, k.help);
  l.emplace_back("h", "help on / off");
  l.emplace_back("q / Esc", "quit");
  return l;
}

LoopStats runLiveLoop(LiveScene& scene, touch::tuio::TuioReceiver& rx, const LoopSettings& s,
                      const std::function<void(const touch::TouchFrame&)>& on_frame,
                      const std::atomic<bool>& stop) {
  LoopStats st;
  std::unique_ptr<Window> window;
  if (s.window) {
    std::string why;
    WindowSettings ws;
    ws.width = s.width, ws.height = s.height;
    window = Window::open(ws, why);
    if (!window) std::fprintf(stderr, "sticky live: no window (%s): running headless\n", why.c_str());
  }
  st.windowed = window != nullptr;
  const bool draw = window || !s.video_path.empty();

  std::unique_ptr<render::OffscreenContext> gl;
  std::unique_ptr<render::SceneRenderer> renderer;
  std::unique_ptr<render::VideoWriter> video;
  const mjModel* drawn_model = nullptr;
  std::vector<std::uint8_t> rgb;
  if (draw) {
    gl = std::make_unique<render::OffscreenContext>(64, 64);
    render::RendererSettings rs;
    rs.width = s.width, rs.height = s.height, rs.shadows = s.shadows;
    drawn_model = scene.model();
    renderer = std::make_unique<render::SceneRenderer>(drawn_model, rs);
    renderer->setCamera(scene.camera());
  }
  if (!s.video_path.empty()) {
    render::VideoSettings vs;
    vs.width = s.width, vs.height = s.height, vs.fps = s.video_fps;
    video = std::make_unique<render::VideoWriter>(s.video_path, vs);
  }
  std::unique_ptr<LoopbackSender> sender;
  if (window) sender = std::make_unique<LoopbackSender>(rx.port());

  if (renderer) {  // warm up (shader compilation, shadow map) before the clock starts
    renderer->render(scene.data(), scene.overlay());
    renderer->readRgb(rgb);
    if (window) window->present(rgb.data(), s.width, s.height);  // not black until the first pass
  }
  MouseTouches mouse;
  PadView pad;
  std::uint64_t sent_version = 0;
  double last_send = -1e9, tilt = 0, last_tilt_send = -1e9;
  bool tilt_used = false, help = false, quit = false;
  const double dt = scene.dt();
  const double t0 = rx.now();
  double next_step = t0;          // wall time (receiver clock) of the next fixed step
  double next_video = t0;         // wall time of the next video frame
  double next_render = t0;
  double pending_input = -1;      // arrival time of the oldest frame not yet shown (-1 none)
  bool stepped_since_input = false, dirty = true;
  double render_ms = 0, present_ms = 0;
  std::array<std::array<double, 2>, 4> info_corners{};

  // Hot-keys go into the recording as markers of the session (never over the
  // network: the receiver drops /sticky/ messages from packets).
  auto recordKey = [&](const std::string& action, bool down) {
    touch::tuio::OscMessage m;
    m.path = "/sticky/key";
    m.args = {touch::tuio::OscArg::str(action), touch::tuio::OscArg::i32(down ? 1 : 0)};
    rx.recordMarker(m);
  };
  while (!stop && !quit) {
    double now = rx.now();
    if (s.duration_s > 0 && now - t0 >= s.duration_s) break;
    // 1. window events -> mouse touches, tilt, hot-keys
    if (window) {
      if (window->closeRequested()) break;
      for (const InputEvent& e : window->poll()) {
        const auto uv = pad.valid() ? pad.toPad(e.x, e.y) : std::array<double, 2>{0.5, 0.5};
        switch (e.kind) {
          case InputEvent::Kind::Button:
            if (e.button == GLFW_MOUSE_BUTTON_LEFT && e.down) mouse.press(uv[0], uv[1], (e.mods & GLFW_MOD_CONTROL) != 0, now);
            else if (e.button == GLFW_MOUSE_BUTTON_LEFT) mouse.release(now);
            else if (e.button == GLFW_MOUSE_BUTTON_RIGHT && e.down) mouse.lift(uv[0], uv[1]);
            break;
          case InputEvent::Kind::Move: mouse.move(uv[0], uv[1], now); break;
          case InputEvent::Kind::Scroll:
            tilt = std::clamp(tilt + kTiltStepRad * e.scroll, -kTiltMaxRad, kTiltMaxRad), tilt_used = true;
            break;
          case InputEvent::Kind::Key: {
            if (e.key == GLFW_KEY_H && e.down) help = !help, dirty = true;
            else if ((e.key == GLFW_KEY_Q || e.key == GLFW_KEY_ESCAPE) && e.down) quit = true;
            else if (e.key == GLFW_KEY_X && e.down) mouse.clear();
            else if (e.key == GLFW_KEY_W && e.down) tilt = std::min(kTiltMaxRad, tilt + kTiltStepRad), tilt_used = true;
            else if (e.key == GLFW_KEY_S && e.down) tilt = std::max(-kTiltMaxRad, tilt - kTiltStepRad), tilt_used = true;
            else if (e.key == GLFW_KEY_0 && e.down) tilt = 0, tilt_used = true;
            else
              for (const KeyBinding& b : scene.keys())
                if (b.key == e.key && (e.down || b.hold)) {
                  scene.apply(b.action, e.down);
                  recordKey(b.action, e.down);
                  dirty = true;
                }
            break;
          }
        }
      }
      if (mouse.version() != sent_version || (!mouse.cursors().empty() && now - last_send > kKeepaliveS)) {
        sender->sendFrame(mouse.cursors());
        sent_version = mouse.version();
        last_send = now;
      }
      if (tilt_used && now - last_tilt_send >= 1.0 / kTiltSendHz) {
        sender->sendTilt(tilt, s.tilt.axis, s.tilt.sign);
        last_tilt_send = now;
      }
    }
    // 2. touch frames: every one, in order, before the next step
    for (const touch::TouchFrame& f : rx.take(now)) {
      on_frame(f);
      scene.ingest(f);
      ++st.touch_frames;
      if (pending_input < 0) pending_input = f.t_s, stepped_since_input = false;
      dirty = true;
    }
    // 3. fixed steps up to now; a backlog beyond max_lag_s is dropped
    now = rx.now();
    if (now - next_step > s.max_lag_s) {
      const auto skip = static_cast<std::uint64_t>((now - next_step - s.max_lag_s) / dt) + 1;
      st.steps_dropped += skip;
      next_step += static_cast<double>(skip) * dt;
    }
    const int max_steps = static_cast<int>(std::ceil(s.max_lag_s / dt)) + 1;
    for (int n = 0; next_step <= now && n < max_steps; ++n) {
      scene.step();
      ++st.steps;
      next_step += dt;
      stepped_since_input = true;
      dirty = true;
    }
    // 4. draw the newest state: for the window when something changed, for the video
    // whenever a video frame is due (repeating the last frame if rendering is slow)
    now = rx.now();
    const bool video_due = video && now >= next_video;
    if (draw && ((window && dirty && now >= next_render) || video_due)) {
      if (scene.model() != drawn_model) {  // a reset that made a new model
        drawn_model = scene.model();
        renderer.reset();
        render::RendererSettings rs;
        rs.width = s.width, rs.height = s.height, rs.shadows = s.shadows;
        renderer = std::make_unique<render::SceneRenderer>(drawn_model, rs);
        renderer->setCamera(scene.camera());
      }
      const auto r0 = std::chrono::steady_clock::now();
      render::Overlay ov = scene.overlay();
      std::vector<std::pair<std::string, std::string>> lines;
      if (help) {
        lines = helpLines(scene);
      } else {
        lines = scene.status();
        lines.emplace_back("display", text::number("%.1f fps", st.wall_s > 0 ? st.presentFps() : 0.0));
        lines.emplace_back("latency", st.latency_ms.empty() ? std::string("-") : text::number("%.1f ms", st.latency_ms.back()));
        lines.emplace_back("h", "help");
      }
      scenario::setOverlayText(ov, lines);
      renderer->setCamera(scene.camera());  // camera keys may have moved it
      renderer->render(scene.data(), ov);
      renderer->readRgb(rgb);
      render_ms += msSince(r0);
      ++st.frames_rendered;
      if (pad.update(*renderer, scene.region()) && !s.info_path.empty() && pad.corners() != info_corners) {
        info_corners = pad.corners();
        writeInfo(s.info_path, s, pad);
      }
      if (window) {
        const auto p0 = std::chrono::steady_clock::now();
        window->present(rgb.data(), s.width, s.height);
        present_ms += msSince(p0);
        ++st.frames_presented;
        if (pending_input >= 0 && stepped_since_input) {
          st.latency_ms.push_back((rx.now() - pending_input) * 1000.0);
          pending_input = -1;
        }
      }
      while (video && now >= next_video) {
        video->write(rgb.data());
        ++st.video_frames;
        next_video += 1.0 / s.video_fps;
      }
      dirty = false;
      next_render = now + 1.0 / s.max_display_fps;
      st.wall_s = rx.now() - t0;
    } else {
      // Nothing to do until the next step (or event): sleep a little, never long.
      const double idle = std::min({next_step, next_render, video ? next_video : 1e300}) - rx.now();
      if (idle > 0) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(std::min(idle, 0.002) * 1e6)));
    }
  }
  st.wall_s = rx.now() - t0;
  st.sim_s = scene.time();
  if (st.frames_rendered) render_ms /= static_cast<double>(st.frames_rendered);
  if (st.frames_presented) present_ms /= static_cast<double>(st.frames_presented);
  st.render_ms_mean = render_ms;
  st.present_ms_mean = present_ms;
  if (video) video->close();
  if (!s.stats_path.empty()) {
    nlohmann::ordered_json j;
    j["windowed"] = st.windowed;
    j["width"] = s.width;
    j["height"] = s.height;
    j["wall_s"] = st.wall_s;
    j["sim_s"] = st.sim_s;
    j["steps"] = st.steps;
    j["steps_dropped"] = st.steps_dropped;
    j["frames_rendered"] = st.frames_rendered;
    j["frames_presented"] = st.frames_presented;
    j["present_fps"] = st.presentFps();
    j["render_ms_mean"] = st.render_ms_mean;
    j["present_ms_mean"] = st.present_ms_mean;
    j["video_frames"] = st.video_frames;
    j["touch_frames"] = st.touch_frames;
    j["latency_ms"] = st.latency_ms;
    const double p50 = st.latencyQuantile(0.5), p95 = st.latencyQuantile(0.95);
    j["latency_p50_ms"] = p50 == p50 ? nlohmann::ordered_json(p50) : nlohmann::ordered_json(nullptr);
    j["latency_p95_ms"] = p95 == p95 ? nlohmann::ordered_json(p95) : nlohmann::ordered_json(nullptr);
    std::ofstream out(s.stats_path);
    out << j.dump() << '\n';
  }
  return st;
}

}  // namespace sticky::live
