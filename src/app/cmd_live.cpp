// `sticky live`: a live session from TUIO touches on UDP: the monitor, or the cloth
// or teleop application in a window (mouse and TUIO input, hot-keys), headless
// without a display, optionally recorded to a video.
#include <arpa/inet.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <sstream>
#include <thread>

#include "app/cli_checks.h"
#include "app/commands.h"
#include "app/input_options.h"
#include "app/live_options.h"
#include "app/monitor.h"
#include "live/live_loop.h"
#include "render/video_writer.h"
#include "session/run.h"
#include "touch/input_error.h"
#include "touch/text.h"
#include "touch/tuio/tuio_receiver.h"

namespace sticky::app {

namespace {

std::atomic<bool> g_interrupted{false};
void onSignal(int) { g_interrupted = true; }

struct LiveOptions {
  InputOptions input;
  SceneOptions scene;
  bool no_window = false;
  std::string stats_path, info_path;
  touch::tuio::ReceiverSettings receiver;
  std::string allow_csv;
  double duration_s = 0;  // 0 = until interrupted
  double min_fps = 20;    // the window steps its quality down below this drawing rate
  double max_latency_ms = 60;  // and above this predicted touch-to-picture latency
  bool multisample = false;  // --multisample: the window draws with MuJoCo's 4x multisampling
  std::string screenshot_dir = ".";
};

int runApp(LiveOptions& o);

// --allow: comma-separated IPv4 addresses ("localhost" is 127.0.0.1). Anything else
// would match no sender and silently drop all input, so it is a usage error.
std::vector<std::string> parseAllowList(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream ss(csv);
  for (std::string a; std::getline(ss, a, ',');) {
    if (a.empty()) continue;
    if (a == "localhost") a = "127.0.0.1";
    in_addr addr{};
    if (inet_pton(AF_INET, a.c_str(), &addr) != 1)
      throw InputError("", 0, "--allow", "'" + text::printable(a, 60) +
                                             "' is not an IPv4 address (the receiver listens on IPv4 only)");
    out.push_back(a);
  }
  return out;
}

// Says so when the socket is reachable from other hosts and nobody is kept out.
void warnExposure(const touch::tuio::ReceiverSettings& r) {
  if (r.bind_address.rfind("127.", 0) == 0 || !r.allow.empty()) return;
  std::fprintf(stderr,
               "sticky live: warning: listening on %s accepts touches from any host that can reach it; "
               "--allow ADDR,... limits the senders\n",
               r.bind_address.c_str());
}

// After the session: a write error of the recording or the frames file is exit 2.
int finishOutputs(touch::tuio::TuioReceiver& rx, Monitor& monitor) {
  monitor.finish();
  if (rx.recordingDropped())
    std::fprintf(stderr, "sticky live: warning: %llu messages not recorded: the recording reached its size budget (--max-output-mb)\n",
                 static_cast<unsigned long long>(rx.recordingDropped()));
  const std::string err = rx.recordingError();
  if (!err.empty()) throw std::runtime_error(err);
  return 0;
}

int runLive(LiveOptions& o) {
  o.receiver.allow = parseAllowList(o.allow_csv);
  o.receiver.tuio = o.input.tuio;
  o.receiver.max_record_bytes = o.input.maxOutputBytes();
  warnExposure(o.receiver);
  if (o.input.app_name != "monitor") return runApp(o);
  if (!o.input.video_path.empty()) {
    std::fprintf(stderr, "sticky live: --video needs --app cloth or teleop\n");
    return 2;
  }
  Monitor monitor(o.input.frames_path, !o.input.quiet, o.input.maxOutputBytes());
  touch::tuio::TuioReceiver rx(o.receiver);
  std::fprintf(stderr, "sticky live: listening for TUIO on %s:%d%s\n", o.receiver.bind_address.c_str(),
               rx.port(), o.duration_s > 0 ? "" : " (Ctrl-C to stop)");
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  // The loop runs at 1 kHz: it only moves frames out of the receiver's queue.
  while (!g_interrupted && (o.duration_s <= 0 || rx.now() < o.duration_s)) {
    for (const auto& f : rx.take(rx.now())) monitor.onFrame(f);
    monitor.flush();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  rx.stop();
  for (const auto& f : rx.take(rx.now())) monitor.onFrame(f);
  monitor.flush();
  std::fprintf(stderr, "sticky live: %s\n", rx.stats().summary().c_str());
  return finishOutputs(rx, monitor);
}

// The cloth or teleop application: the scene from --scene, a window when a display
// exists, the mouse sent to our own receiver over loopback (so an allow list also
// admits 127.0.0.1), the fixed-rate loop.
int runApp(LiveOptions& o) {
  const scenario::ScenarioDef def = loadLiveScene(o.scene, o.input.app_name);
  if (!o.input.video_path.empty()) render::checkVideoPath(o.input.video_path);
  std::unique_ptr<session::Session> scene = session::makeSession(def);  // def.app is o.input.app_name
  if (!o.receiver.allow.empty() && !o.no_window) o.receiver.allow.push_back("127.0.0.1");
  Monitor monitor(o.input.frames_path, false, o.input.maxOutputBytes());
  touch::tuio::TuioReceiver rx(o.receiver);
  std::fprintf(stderr, "sticky live: %s, listening for TUIO on %s:%d%s\n", o.input.app_name.c_str(),
               o.receiver.bind_address.c_str(), rx.port(), o.duration_s > 0 ? "" : " (Ctrl-C, q or Esc to stop)");
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  live::LoopSettings ls;
  ls.width = o.scene.width, ls.height = o.scene.height;
  ls.duration_s = o.duration_s;
  ls.window = !o.no_window;
  ls.video_path = o.input.video_path;
  ls.video_fps = o.scene.fps;
  ls.shadows = !o.scene.no_shadows;
  ls.stats_path = o.stats_path;
  ls.info_path = o.info_path;
  ls.tilt = o.input.tuio.tilt;
  ls.min_fps = o.min_fps;
  ls.multisample = o.multisample;
  ls.max_latency_ms = o.max_latency_ms;
  ls.screenshot_dir = o.screenshot_dir;
  const live::LoopStats st = live::runLiveLoop(
      *scene, rx, ls, [&](const touch::TouchFrame& f) { monitor.onFrame(f); monitor.flush(); }, g_interrupted);
  rx.stop();
  for (const auto& f : rx.take(rx.now())) monitor.onFrame(f);
  monitor.flush();
  std::fprintf(stderr, "sticky live: %s\nsticky live: %s\n", st.summary().c_str(), rx.stats().summary().c_str());
  return finishOutputs(rx, monitor);
}

}  // namespace

Runner addLive(CLI::App& app) {
  auto o = std::make_shared<LiveOptions>();
  addInputOptions(app, o->input);
  addSceneOptions(app, o->scene);
  app.add_flag("--no-window", o->no_window, "run headless even when a display exists");
  app.add_option("--stats", o->stats_path, "write frame rate and input-to-photon latency to FILE.json at the end")
      ->check(outputFileCheck(false));
  app.add_option("--info", o->info_path, "write the window size and the pad corners' pixels to FILE.json")
      ->check(outputFileCheck(false));
  app.add_option("--min-fps", o->min_fps,
                 "step the window's quality down (shadows off, then half size) while it draws slower than this; "
                 "0: never step it down (by either rule)")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--max-latency-ms", o->max_latency_ms,
                 "also step the quality down while the touch-to-picture latency it allows at worst (2 frames + "
                 "a physics step) is above this; 0: judge the frame rate only")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_flag("--multisample", o->multisample,
               "draw the window with MuJoCo's 4x multisampling (smoother edges; on a software renderer about 3.6x "
               "the time of a frame without shadows, so more latency)");
  app.add_option("--screenshot-dir", o->screenshot_dir, "folder for the window's Ctrl+P screenshots (PNG)")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  app.add_option("--bind", o->receiver.bind_address,
                 "IPv4 address to listen on (0.0.0.0: every interface; then use --allow)")
      ->capture_default_str();
  app.add_option("--port", o->receiver.port, "UDP port")->check(CLI::Range(0, 65535))->capture_default_str();
  app.add_option("--allow", o->allow_csv,
                 "accept packets only from these sender IPv4 addresses (comma-separated; localhost = 127.0.0.1)");
  app.add_option("--duration", o->duration_s, "stop after S seconds (default: run until Ctrl-C)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--record", o->receiver.record_path, "record every received OSC message (TUIO, the mouse as TUIO source \"mouse\", hot-keys as /sticky/key) to FILE.osc (oscdump text)")
      ->check(outputFileCheck(false));
  app.add_option("--max-packet", o->receiver.max_packet_bytes, "drop UDP packets larger than N bytes")
      ->check(CLI::Range(64, 65536))
      ->capture_default_str();
  return [o] { return runLive(*o); };
}

}  // namespace sticky::app
