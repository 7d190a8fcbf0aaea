#include "live/live_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <memory>
#include <thread>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <nlohmann/json.hpp>

#include "live/draw_state.h"
#include "live/loopback_sender.h"
#include "live/mouse_touches.h"
#include "live/pad_view.h"
#include "live/png_file.h"
#include "live/quality.h"
#include "live/sim_thread.h"
#include "live/view_camera.h"
#include "live/window.h"
#include "render/offscreen_context.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "scenario/scene_overlay.h"
#include "touch/text.h"

namespace sticky::live {

namespace {

constexpr double kResizeSettleS = 0.15;  // a new window size is drawn once it held this long

constexpr double kTiltStepRad = 0.05;    // one Ctrl + wheel step or w / s
constexpr double kTiltMaxRad = 0.6;
constexpr double kTiltSendHz = 30;       // the stand-in accelerometer's rate while tilted
constexpr double kKeepaliveS = 0.25;     // re-send held mouse touches this often (touch timeout)

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void writeInfo(const std::string& path, int width, int height, const PadView& pad) {
  nlohmann::ordered_json j;
  j["width"] = width;
  j["height"] = height;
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

// Each pixel of a (w/d x h/d) RGB picture repeated d x d times into a w x h one.
void scaleUp(const std::vector<std::uint8_t>& src, int w, int h, int d, std::vector<std::uint8_t>& dst) {
  const int sw = w / d;
  dst.resize(3 * static_cast<size_t>(w) * static_cast<size_t>(h));
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = src.data() + 3 * static_cast<size_t>(y / d) * static_cast<size_t>(sw);
    std::uint8_t* out = dst.data() + 3 * static_cast<size_t>(y) * static_cast<size_t>(w);
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = row + 3 * static_cast<size_t>(x / d);
      out[3 * x] = p[0], out[3 * x + 1] = p[1], out[3 * x + 2] = p[2];
    }
  }
}

// The renderer for the state's model at a quality and size: made again when any changes.
struct Drawer {
  std::shared_ptr<mjModel> model;  // kept alive while the renderer draws it
  std::unique_ptr<render::SceneRenderer> renderer;
  Quality quality;
  bool multisample = false;  // LoopSettings::multisample (fixed for the session)
  int full_width = 0, full_height = 0;  // the picture's size the renderer was made for (before the divisor)
  // True when it made a new renderer.
  bool ensure(const DrawState& st, const Quality& q, int width, int height) {
    if (renderer && model == st.model && q.shadows == quality.shadows && q.divisor == quality.divisor &&
        width == full_width && height == full_height)
      return false;
    renderer.reset();
    model = st.model;
    quality = q;
    render::RendererSettings rs;
    rs.width = width / q.divisor, rs.height = height / q.divisor, rs.shadows = q.shadows;
    rs.multisample = multisample;
    full_width = width, full_height = height;
    renderer = std::make_unique<render::SceneRenderer>(model.get(), rs);
    return true;
  }
};

// screenshot_dir/sticky-YYYYmmdd-HHMMSS-N.png
std::string screenshotPath(const std::string& dir, int n) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char name[64];
  std::strftime(name, sizeof name, "sticky-%Y%m%d-%H%M%S", &tm);
  return (dir.empty() ? std::string(".") : dir) + "/" + name + "-" + std::to_string(n) + ".png";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> helpLines(const std::vector<session::KeyBinding>& scene_keys) {
  std::vector<std::pair<std::string, std::string>> l;
  l.emplace_back("left drag", "one finger");
  l.emplace_back("Ctrl + click", "leave a finger down (drag it later)");
  l.emplace_back("right click", "lift a held finger");
  l.emplace_back("x", "lift all mouse fingers");
  l.emplace_back("right drag", "orbit the view");
  l.emplace_back("Shift + right / middle drag", "pan the view");
  l.emplace_back("wheel", "zoom the view");
  l.emplace_back("Ctrl + R", "reset the view to the scene's camera");
  l.emplace_back("Ctrl + P", "screenshot (PNG)");
  l.emplace_back("Ctrl + wheel / w s / 0", "tilt up / down / level");
  for (const session::KeyBinding& k : scene_keys) l.emplace_back(k.label, k.help);
  l.emplace_back("q / Esc", "quit");
  return l;
}

LoopStats runLiveLoop(session::Session& scene, touch::tuio::TuioReceiver& rx, const LoopSettings& s,
                      const std::function<void(const touch::TouchFrame&)>& on_frame,
                      const std::atomic<bool>& stop) {
  LoopStats st;
  st.dt_s = scene.dt();
  std::unique_ptr<Window> window;
  if (s.window) {
    std::string why;
    WindowSettings ws;
    ws.width = s.width, ws.height = s.height;
    ws.resizable = s.video_path.empty();  // a video keeps one size
    window = Window::open(ws, why);
    if (!window) std::fprintf(stderr, "sticky live: no window (%s): running headless\n", why.c_str());
  }
  // The picture's size: the window's (it follows a resize), else --size.
  int view_w = s.width, view_h = s.height;
  int resize_w = view_w, resize_h = view_h;  // the window's size as last seen, and since when
  double resize_since = 0;
  st.windowed = window != nullptr;
  st.shared_memory = window && window->sharedMemory();
  const bool draw = window || !s.video_path.empty();
  const std::vector<session::KeyBinding> keys = scene.keys();  // read here only: the scene is the physics thread's

  SimThread sim(scene, rx, s.max_lag_s, on_frame);
  DrawState front;
  sim.captureNow(front);
  QualitySettings qs;
  qs.min_fps = window ? s.min_fps : 0;  // headless, the video is all there is: never lower it
  qs.shadows = s.shadows;
  qs.max_latency_s = s.max_latency_ms / 1000;
  qs.step_dt_s = st.dt_s;  // read before the physics thread started
  QualityGovernor governor(qs);

  std::unique_ptr<render::OffscreenContext> gl;
  Drawer drawer;
  drawer.multisample = s.multisample;
  std::unique_ptr<render::VideoWriter> video;
  std::vector<std::uint8_t> rgb, frame;  // as rendered; at the window's size
  if (draw) {
    gl = std::make_unique<render::OffscreenContext>(64, 64);
    drawer.ensure(front, governor.quality(), view_w, view_h);
  }
  if (!s.video_path.empty()) {
    render::VideoSettings vs;
    vs.width = s.width, vs.height = s.height, vs.timestamped = true;
    video = std::make_unique<render::VideoWriter>(s.video_path, vs);
  }
  std::unique_ptr<LoopbackSender> sender;
  if (window) sender = std::make_unique<LoopbackSender>(rx.port());

  ViewOffset view;
  ViewDrag drag(front.model ? front.model->vis.global.fovy : 45);
  MouseTouches mouse;
  PadView pad;
  std::array<std::array<double, 2>, 4> info_corners{};
  bool quit = false, redraw = true;
  // The help: off (-1) or the page shown. Pages are as many columns of the help's lines
  // as fit the picture (SceneRenderer::textPages); h shows the next, after the last none.
  int help_page = -1;
  size_t help_pages = 1;  // as the last help drawn was paged
  // Renders `front` with the view and the text block into `rgb` (at the window's size
  // over the quality's divisor).
  // drawer.ensure(front, governor.quality(), ...) must have run.
  auto renderFront = [&] {
    const Quality q = drawer.quality;
    render::Overlay ov = front.overlay;
    std::vector<std::pair<std::string, std::string>> lines;
    if (help_page >= 0) {
      const auto all = helpLines(keys);
      const std::vector<size_t> starts = drawer.renderer->textPages(all, 1);  // a line kept for the footer
      help_pages = starts.size();
      help_page = std::min(help_page, static_cast<int>(help_pages) - 1);
      const size_t from = starts[static_cast<size_t>(help_page)];
      const size_t to = static_cast<size_t>(help_page) + 1 < starts.size() ? starts[static_cast<size_t>(help_page) + 1] : all.size();
      lines.assign(all.begin() + static_cast<long>(from), all.begin() + static_cast<long>(to));
      lines.emplace_back("h", help_pages == 1 ? std::string("help off")
                              : static_cast<size_t>(help_page) + 1 < help_pages
                                  ? text::number("help page %.0f", help_page + 1.0) + text::number(" of %.0f: next", static_cast<double>(help_pages))
                                  : text::number("help page %.0f", help_page + 1.0) + text::number(" of %.0f: off", static_cast<double>(help_pages)));
    } else {
      lines = front.status;
      const double fps = governor.meanCycleS() > 0 ? std::min(s.max_display_fps, 1 / governor.meanCycleS()) : 0;
      lines.emplace_back("display", text::number("%.1f fps", st.wall_s > 0 ? st.presentFps() : 0.0) +
                                        text::number(" (can %.0f)", fps));
      lines.emplace_back("latency", st.latency_ms.empty() ? std::string("-") : text::number("%.1f ms", st.latency_ms.last()));
      lines.emplace_back("quality", QualityGovernor::levelName(q.level));
      lines.emplace_back("h", "help");
    }
    scenario::setOverlayText(ov, lines);
    drawer.renderer->setCamera(applyView(front.camera, view));
    drawer.renderer->render(front.data.get(), ov);
    drawer.renderer->readRgb(rgb);
    if (pad.update(*drawer.renderer, front.region, q.divisor) && !s.info_path.empty() && pad.corners() != info_corners) {
      info_corners = pad.corners();
      writeInfo(s.info_path, view_w, view_h, pad);
    }
  };
  // The last picture at the size it was drawn for (drawer.full_*: the window may have
  // been resized since), scaled up when drawn smaller.
  auto fullSize = [&]() -> const std::vector<std::uint8_t>& {
    if (drawer.quality.divisor == 1) return rgb;
    scaleUp(rgb, drawer.full_width, drawer.full_height, drawer.quality.divisor, frame);
    return frame;
  };
  if (draw) {  // warm up (shader compilation, shadow map) before the clock starts
    drawer.ensure(front, governor.quality(), view_w, view_h);
    renderFront();
    if (window) window->present(rgb.data(), drawer.renderer->width(), drawer.renderer->height());  // not black
  }

  double tilt = 0, last_tilt_send = -1e9, last_send = -1e9;
  bool tilt_used = false;
  std::uint64_t sent_version = 0;
  double pending_input = -1;  // arrival of the oldest input in a state not yet shown (-1 none)
  double next_render = 0, last_video_t = -1e9;
  double render_ms = 0, present_ms = 0;
  int shots = 0;
  sim.start();
  const double t0 = rx.now();
  while (!stop && !quit && !sim.failed()) {
    double now = rx.now();
    if (s.duration_s > 0 && now - t0 >= s.duration_s) break;
    // 1. window events -> mouse touches, the view, tilt, hot-keys (to the physics thread)
    if (window) {
      if (window->closeRequested()) break;
      for (const InputEvent& e : window->poll()) {
        const auto uv = pad.valid() ? pad.toPad(e.x, e.y) : std::array<double, 2>{0.5, 0.5};
        const bool ctrl = (e.mods & GLFW_MOD_CONTROL) != 0;
        switch (e.kind) {
          case InputEvent::Kind::Button:
            if (e.button == GLFW_MOUSE_BUTTON_LEFT && e.down) mouse.press(uv[0], uv[1], ctrl, now);
            else if (e.button == GLFW_MOUSE_BUTTON_LEFT) mouse.release(now);
            else if (e.down) drag.press(e.button, (e.mods & GLFW_MOD_SHIFT) != 0, e.x, e.y);
            else if (drag.release(e.button, e.x, e.y) && e.button == GLFW_MOUSE_BUTTON_RIGHT) mouse.lift(uv[0], uv[1]);
            break;
          case InputEvent::Kind::Move:
            if (drag.mode() != ViewDrag::Mode::None) redraw |= drag.move(e.x, e.y, view_h, front.camera, view);
            else mouse.move(uv[0], uv[1], now);
            break;
          case InputEvent::Kind::Scroll:
            if (ctrl) tilt = std::clamp(tilt + kTiltStepRad * e.scroll, -kTiltMaxRad, kTiltMaxRad), tilt_used = true;
            else zoomView(view, e.scroll), redraw = true;
            break;
          case InputEvent::Kind::Key: {
            // A hold key's release always reaches the scene (Ctrl pressed meanwhile must
            // not leave the lift hot-key on).
            bool released_hold = false;
            if (!e.down)
              for (const session::KeyBinding& b : keys)
                if (b.key == e.key && b.hold) sim.post(b.action, false), released_hold = true;
            if (released_hold) break;
            if (ctrl) {  // the window's own keys; none reaches the scene
              if (e.key == GLFW_KEY_R && e.down) view = ViewOffset{}, redraw = true;
              if (e.key == GLFW_KEY_P && e.down && !rgb.empty()) {
                const std::string path = screenshotPath(s.screenshot_dir, ++shots);
                try {
                  writePng(path, fullSize().data(), drawer.full_width, drawer.full_height);
                  st.screenshots.push_back(path);
                  std::fprintf(stderr, "sticky live: screenshot %s\n", path.c_str());
                } catch (const std::exception& ex) {
                  std::fprintf(stderr, "sticky live: %s\n", ex.what());
                }
              }
            } else if (e.key == GLFW_KEY_H && e.down) {
              help_page = help_page < 0 ? 0 : static_cast<size_t>(help_page) + 1 < help_pages ? help_page + 1 : -1;
              redraw = true;
            }
            else if ((e.key == GLFW_KEY_Q || e.key == GLFW_KEY_ESCAPE) && e.down) quit = true;
            else if (e.key == GLFW_KEY_X && e.down) mouse.clear();
            else if (e.key == GLFW_KEY_W && e.down) tilt = std::min(kTiltMaxRad, tilt + kTiltStepRad), tilt_used = true;
            else if (e.key == GLFW_KEY_S && e.down) tilt = std::max(-kTiltMaxRad, tilt - kTiltStepRad), tilt_used = true;
            else if (e.key == GLFW_KEY_0 && e.down) tilt = 0, tilt_used = true;
            else
              for (const session::KeyBinding& b : keys)
                if (b.key == e.key && (e.down || b.hold)) sim.post(b.action, e.down);
            break;
          }
        }
      }
      // Resized: the picture follows (not while a video records: it keeps one size), at
      // even sizes of 64..8192 px (a half-size picture is then whole pixels, and within
      // the renderer's 16..8192), once the size has held still for kResizeSettleS (a
      // drag-resize would otherwise make a renderer every frame).
      if (s.video_path.empty()) {
        const int want_w = std::clamp(window->width() & ~1, 64, 8192);
        const int want_h = std::clamp(window->height() & ~1, 64, 8192);
        if (want_w != resize_w || want_h != resize_h) resize_w = want_w, resize_h = want_h, resize_since = now;
        if ((resize_w != view_w || resize_h != view_h) && now - resize_since >= kResizeSettleS) {
          view_w = resize_w, view_h = resize_h;
          redraw = true;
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
    // 2. the newest state from the physics thread
    double arrival = -1;
    if (sim.takeNewest(front, arrival)) redraw = true;
    if (arrival >= 0 && pending_input < 0) pending_input = arrival;
    // 3. draw it (never faster than max_display_fps; headless, than the video's rate)
    now = rx.now();
    const double min_gap = window ? 1.0 / s.max_display_fps : 1.0 / s.video_fps;
    if (!draw || !redraw || now < next_render) {
      sim.waitNewest(window ? 0.002 : std::clamp(next_render - now, 0.0005, 0.005));
      continue;
    }
    // A new renderer (a new model, size or quality step) is made outside the timed
    // cycle, and its first frames (llvmpipe compiles shaders on first use) are not
    // counted: the governor judges drawing, not set-up.
    if (drawer.ensure(front, governor.quality(), view_w, view_h)) governor.restartMeasure();
    const auto r0 = std::chrono::steady_clock::now();
    const double cycle_start = rx.now();
    renderFront();
    render_ms += msSince(r0);
    ++st.frames_rendered;
    if (window) {
      const auto p0 = std::chrono::steady_clock::now();
      window->present(rgb.data(), drawer.renderer->width(), drawer.renderer->height());
      present_ms += msSince(p0);
      ++st.frames_presented;
    }
    const double shown = rx.now();
    if (window && pending_input >= 0) {
      st.latency_ms.push((shown - pending_input) * 1000.0);
      st.latency_wait_ms.push((cycle_start - pending_input) * 1000.0);
      pending_input = -1;
    }
    // Headless, drawing is already paced at --fps; beside the window, frames closer
    // than 1/fps to the last one written are left out of the video.
    if (video && (!window || shown - last_video_t >= 1.0 / s.video_fps - 1e-4)) {
      video->writeAt(fullSize().data(), shown - t0);
      ++st.video_frames;
      last_video_t = shown;
    }
    const double fps_before = governor.meanCycleS() > 0 ? 1 / governor.meanCycleS() : 0;
    if (window && governor.onFrame(shown - t0, shown - cycle_start)) {
      st.quality_changes.push_back({shown - t0, governor.level(), fps_before});
      std::fprintf(stderr, "sticky live: drawing at %.1f fps: quality now %s\n", fps_before,
                   QualityGovernor::levelName(governor.level()).c_str());
    }
    redraw = false;
    next_render = cycle_start + min_gap;
    st.wall_s = rx.now() - t0;
  }
  sim.stop();  // rethrows what the physics thread failed with
  const SimStats& ss = sim.stats();
  st.wall_s = rx.now() - t0;
  st.sim_s = ss.sim_s;
  st.physics_wall_s = ss.wall_s;
  st.width = view_w, st.height = view_h;
  st.steps = ss.steps;
  st.steps_dropped = ss.steps_dropped;
  st.touch_frames = ss.touch_frames;
  st.actions = ss.actions;
  st.lateness_ms = ss.lateness_ms;
  st.capture_ms_mean = ss.capture_ms_mean;
  st.quality_level = governor.level();
  st.multisample = s.multisample;
  if (st.frames_rendered) render_ms /= static_cast<double>(st.frames_rendered);
  if (st.frames_presented) present_ms /= static_cast<double>(st.frames_presented);
  st.render_ms_mean = render_ms;
  st.present_ms_mean = present_ms;
  if (video) video->close();
  if (!s.stats_path.empty()) st.writeJson(s.stats_path, s);
  return st;
}

}  // namespace sticky::live
