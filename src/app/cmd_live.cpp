// `sticky live`: a live session from TUIO touches on UDP.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <sstream>
#include <thread>

#include "app/commands.h"
#include "app/input_options.h"
#include "app/monitor.h"
#include "touch/tuio/tuio_receiver.h"

namespace sticky::app {

namespace {

std::atomic<bool> g_interrupted{false};
void onSignal(int) { g_interrupted = true; }

struct LiveOptions {
  InputOptions input;
  touch::tuio::ReceiverSettings receiver;
  std::string allow_csv;
  double duration_s = 0;  // 0 = until interrupted
};

int runLive(LiveOptions& o) {
  if (o.input.app_name != "monitor") {
    std::fprintf(stderr, "sticky live: --app %s is not available yet (use --app monitor)\n",
                 o.input.app_name.c_str());
    return 2;
  }
  if (!o.input.video_path.empty()) {
    std::fprintf(stderr, "sticky live: --video is not available yet\n");
    return 2;
  }
  o.receiver.allow.clear();
  std::stringstream ss(o.allow_csv);
  for (std::string a; std::getline(ss, a, ',');)
    if (!a.empty()) o.receiver.allow.push_back(a);
  o.receiver.tuio = o.input.tuio;

  Monitor monitor(o.input.frames_path, !o.input.quiet);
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
  return 0;
}

}  // namespace

Runner addLive(CLI::App& app) {
  auto o = std::make_shared<LiveOptions>();
  addInputOptions(app, o->input);
  app.add_option("--bind", o->receiver.bind_address, "IPv4 address to listen on")->capture_default_str();
  app.add_option("--port", o->receiver.port, "UDP port")->check(CLI::Range(0, 65535))->capture_default_str();
  app.add_option("--allow", o->allow_csv, "accept packets only from these sender IPs (comma-separated)");
  app.add_option("--duration", o->duration_s, "stop after S seconds (default: run until Ctrl-C)")
      ->check(CLI::Range(0.0, 1e7));
  app.add_option("--record", o->receiver.record_path, "record every received OSC message to FILE.osc (oscdump text)");
  app.add_option("--max-packet", o->receiver.max_packet_bytes, "drop UDP packets larger than N bytes")
      ->check(CLI::Range(64, 65536))
      ->capture_default_str();
  return [o] { return runLive(*o); };
}

}  // namespace sticky::app
