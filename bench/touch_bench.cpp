// Touch suite: packet-to-frame latency of the live TUIO path. A sender thread sends
// TUIO bundles (source, alive, set, fseq) over loopback (touch/tuio/tuio_writer.h); the main thread
// polls the receiver as a simulation loop would and notes when each frame appears.
// Latency = frame visible to the simulation thread - packet handed to the socket.
// Flood cases: the sender floods (>= 10 000 touch updates/s) while a 50 Hz TeleopApp
// loop takes the frames and steps with the latest; rows give the loop's tick lateness
// (tick start - its due time) p50/p99/max, the flood achieved and what was dropped.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>

#include "bench/bench.h"
#include "teleop/teleop_app.h"
#include "touch/region.h"
#include "touch/tuio/tuio_receiver.h"
#include "touch/tuio/tuio_writer.h"

namespace sticky::bench {

namespace {

using Clock = std::chrono::steady_clock;

using touch::tuio::CursorOut;

struct LatencyResult {
  std::vector<double> us;  // per frame seen
  std::uint64_t sent = 0, seen = 0;
};

// Sends `frames` frames at `rate_hz`, each moving one touch to u = k / frames.
// `touches` touches per frame (the first one carries the index).
LatencyResult measure(int frames, double rate_hz, int touches) {
  touch::tuio::ReceiverSettings rs;
  rs.port = 0;
  touch::tuio::TuioReceiver rx(rs);
  std::vector<Clock::time_point> sent_at(static_cast<size_t>(frames));
  std::atomic<int> sent{0};
  std::thread sender([&] {
    touch::tuio::TuioSender to(rx.port());
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);
    const auto t0 = Clock::now();
    for (int k = 0; k < frames; ++k) {
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(period * k));
      std::vector<CursorOut> cs;
      for (int i = 0; i < touches; ++i) {
        const float u = i == 0 ? static_cast<float>(k + 1) / static_cast<float>(frames + 1)
                               : 0.1f + 0.001f * static_cast<float>(k % 100);
        cs.push_back({i + 1, u, 0.5f});
      }
      const std::vector<std::uint8_t> packet = touch::tuio::encodeCursorFrame("bench@127.0.0.1", k + 1, cs);
      sent_at[static_cast<size_t>(k)] = Clock::now();
      sent = k + 1;  // before the send: the frame may be seen before sendto returns
      to.sendBytes(packet);
    }
  });
  LatencyResult r;
  int last_index = -1;
  const auto deadline = Clock::now() + std::chrono::duration<double>(frames / rate_hz + 2.0);
  while (Clock::now() < deadline && last_index < frames - 1) {
    for (const touch::TouchFrame& f : rx.take(0)) {
      const auto now = Clock::now();
      for (const touch::Touch& t : f.touches) {
        if (t.id != 1) continue;
        const int k = static_cast<int>(std::lround(t.u * (frames + 1))) - 1;
        if (k > last_index && k < sent.load()) {
          r.us.push_back(std::chrono::duration<double, std::micro>(now - sent_at[static_cast<size_t>(k)]).count());
          last_index = k;
          ++r.seen;
        }
      }
    }
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  }
  sender.join();
  r.sent = static_cast<std::uint64_t>(sent.load());
  return r;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

struct FloodResult {
  std::vector<double> lateness_us;  // per 50 Hz tick
  double updates_per_s = 0;         // touch updates sent per second over the sending span
  double packets_per_s = 0;
  std::uint64_t sent = 0;           // packets
  touch::tuio::TuioStats stats;
  int max_frames_per_tick = 0;
};

// `bundles_hz` bundles per second of `cursors` cursors each for `seconds`, into a
// receiver; the 50 Hz loop steps a TeleopApp (robot and table) with the latest frame.
// Cursors 1..5 circle near the start pose's fingertips, the rest sit on a grid.
FloodResult flood(double bundles_hz, int cursors, double seconds) {
  teleop::TeleopSettings ts;
  ts.scene.floor = false;
  teleop::TeleopApp app(ts);
  std::vector<std::array<double, 2>> home;
  for (size_t f = 0; f < teleop::kFingers; ++f)
    home.push_back(touch::worldToPad(app.region().region, app.ik().tip[f].x() + 0.005, app.ik().tip[f].y()));
  touch::tuio::ReceiverSettings rs;
  rs.port = 0;
  touch::tuio::TuioReceiver rx(rs);
  const int bundles = static_cast<int>(bundles_hz * seconds);
  std::atomic<bool> done{false};
  FloodResult r;
  std::thread sender([&] {
    touch::tuio::TuioSender to(rx.port());
    const auto t0 = Clock::now();
    for (int k = 0; k < bundles; ++k) {
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(k / bundles_hz)));
      const double a = 2 * M_PI * k / 100.0;
      std::vector<CursorOut> cs;
      for (int i = 1; i <= cursors; ++i) {
        float x = 0.1f + 0.08f * static_cast<float>((i - 1) % 11), y = 0.1f + 0.2f * static_cast<float>(((i - 1) / 11) % 5);
        if (i <= 5) {
          x = static_cast<float>(home[static_cast<size_t>(i - 1)][0] + 0.01 * std::cos(a));
          y = static_cast<float>(home[static_cast<size_t>(i - 1)][1] + 0.01 * std::sin(a));
        }
        cs.push_back({i, x, y});
      }
      to.sendFrame("flood@127.0.0.1", k + 1, cs);
    }
    const double span = std::chrono::duration<double>(Clock::now() - t0).count();
    r.updates_per_s = bundles * cursors / span;
    r.packets_per_s = bundles / span;
    done = true;
  });
  const double dt = ts.ik.dt_s;
  const auto start = Clock::now();
  for (int tick = 0;; ++tick) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tick * dt));
    std::this_thread::sleep_until(due);
    r.lateness_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - due).count());
    const bool finished = done.load();
    const std::vector<touch::TouchFrame> frames = rx.take(0);
    r.max_frames_per_tick = std::max(r.max_frames_per_tick, static_cast<int>(frames.size()));
    app.step(frames.empty() ? nullptr : &frames.back());
    if (finished && frames.empty()) break;
  }
  sender.join();
  rx.stop();
  r.sent = static_cast<std::uint64_t>(bundles);
  r.stats = rx.stats();
  return r;
}

}  // namespace

std::vector<Row> runTouchBench(const SuiteOptions& opt) {
  std::vector<Row> rows;
  struct Case { const char* name; int frames; double rate; int touches; };
  const std::vector<Case> cases = opt.quick
      ? std::vector<Case>{{"latency_60hz_1touch", 300, 60, 1}}
      : std::vector<Case>{{"latency_60hz_1touch", 1200, 60, 1},
                          {"latency_60hz_5touch", 1200, 60, 5},
                          {"latency_1khz_10touch", 5000, 1000, 10}};
  for (const Case& c : cases) {
    const LatencyResult r = measure(c.frames, c.rate, c.touches);
    for (const double p : {0.5, 0.99}) {
      Row row;
      row.suite = "touch";
      row.case_name = std::string(c.name) + (p == 0.5 ? "_p50" : "_p99");
      row.impl = "sticky";
      row.size = c.touches;
      row.iterations = static_cast<int>(r.seen);
      row.time_us = percentile(r.us, p);
      row.sim_s = 0;
      row.error = r.sent ? 1.0 - static_cast<double>(r.seen) / static_cast<double>(r.sent) : 1.0;
      row.error_unit = "frames lost (fraction)";
      row.settings = "rate_hz=" + std::to_string(static_cast<int>(c.rate)) + " frames=" + std::to_string(c.frames) +
                     " poll=50us";
      rows.push_back(row);
    }
  }
  struct FloodCase { const char* name; double hz; int cursors; double seconds; };
  const std::vector<FloodCase> floods = opt.quick
      ? std::vector<FloodCase>{{"flood_200x50", 200, 50, 2}}
      : std::vector<FloodCase>{{"flood_200x50", 200, 50, 5}, {"flood_1000x10", 1000, 10, 5}};
  for (const FloodCase& c : floods) {
    const FloodResult r = flood(c.hz, c.cursors, c.seconds);
    const std::uint64_t lost = r.sent - std::min(r.sent, r.stats.frames_committed);
    char settings[512];
    std::snprintf(settings, sizeof settings,
                  "consumer=TeleopApp@50Hz bundles_hz=%d cursors=%d seconds=%g touch_updates_per_s=%.0f "
                  "packets_per_s=%.0f sent=%llu committed=%llu dropped=%llu kernel_drops=%llu max_frames_per_tick=%d",
                  static_cast<int>(c.hz), c.cursors, c.seconds, r.updates_per_s, r.packets_per_s,
                  static_cast<unsigned long long>(r.sent), static_cast<unsigned long long>(r.stats.frames_committed),
                  static_cast<unsigned long long>(r.stats.dropped()),
                  static_cast<unsigned long long>(r.stats.dropped_kernel), r.max_frames_per_tick);
    for (const char* stat : {"p50", "p99", "max"}) {
      Row row;
      row.suite = "touch";
      row.case_name = std::string(c.name) + "_tick_lateness_" + stat;
      row.impl = "sticky";
      row.size = c.cursors;
      row.iterations = static_cast<int>(r.lateness_us.size());
      row.time_us = std::string(stat) == "max"
          ? *std::max_element(r.lateness_us.begin(), r.lateness_us.end())
          : percentile(r.lateness_us, std::string(stat) == "p50" ? 0.5 : 0.99);
      row.sim_s = 0;
      row.error = r.sent ? static_cast<double>(lost) / static_cast<double>(r.sent) : 1.0;
      row.error_unit = "bundles not committed (fraction)";
      row.settings = settings;
      rows.push_back(row);
    }
  }
  return rows;
}

}  // namespace sticky::bench
