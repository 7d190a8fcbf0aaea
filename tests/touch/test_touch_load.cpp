// TUIO under load (issue 7): 10 000 touch updates per second over real UDP on
// loopback (a liblo sender thread: 200 bundles/s of 50 cursors or 1000 of 10, plus
// malformed and late packets) into a TuioReceiver, while a 50 Hz TeleopApp loop takes the frames and
// steps with the latest, as a live session does. Asserts the accounting (every packet
// sent is decoded into one frame or counted as dropped), frame order, bounded backlog
// per tick, touch counts within the caps, finite robot state, and tick lateness only
// with a generous bound; the timing itself is measured by `sticky bench touch` (flood
// rows).
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include <lo/lo.h>

#include "teleop/mujoco_fixture.h"
#include "teleop/teleop_app.h"
#include "touch/region.h"
#include "udp_helpers.h"

using namespace sticky;
using Clock = std::chrono::steady_clock;

namespace {

// One flood: `cursors` per bundle, `rate_hz` bundles per second, `bundles` in all.
// The last cursor's u carries the bundle index.
struct Flood {
  int cursors;
  double rate_hz;
  int bundles;
};
constexpr int kGarbageEvery = 25;   // a malformed packet after every 25th bundle
constexpr int kLateEvery = 40;      // a late bundle (fseq 10 back) after every 40th bundle

// Pad positions of the flood's cursors for bundle k: ids 1..5 (registered as thumb..
// little, uid order) circle slowly 0.01 pad units around `home`; ids 6..49 sit on a
// grid; the last id moves along u with k, so each bundle changes the state (one frame
// each) and its frame says which bundle it was.
using Cursor = test::TestSender::Cur;
std::vector<Cursor> cursors(const Flood& fl, int k, const std::vector<std::array<double, 2>>& home) {
  std::vector<Cursor> c;
  const double a = 2 * M_PI * k / 100.0;
  for (int i = 1; i <= fl.cursors; ++i) {
    float x, y;
    if (i <= 5) {
      x = static_cast<float>(home[static_cast<size_t>(i - 1)][0] + 0.01 * std::cos(a));
      y = static_cast<float>(home[static_cast<size_t>(i - 1)][1] + 0.01 * std::sin(a));
    } else if (i < fl.cursors) {
      x = 0.1f + 0.08f * static_cast<float>((i - 6) % 11);
      y = 0.1f + 0.2f * static_cast<float>((i - 6) / 11);
    } else {
      x = static_cast<float>(k + 1) / static_cast<float>(fl.bundles + 2);
      y = 0.95f;
    }
    c.push_back({i, x, y});
  }
  return c;
}

int bundleIndex(const Flood& fl, const touch::TouchFrame& f) {  // from the counter cursor; -1 if absent
  for (const touch::Touch& t : f.touches)
    if (t.id == fl.cursors) return static_cast<int>(std::lround(t.u * (fl.bundles + 2))) - 1;
  return -1;
}

}  // namespace

TEST_CASE("tuio flood: 10 000 touch updates/s on loopback, a 50 Hz TeleopApp loop keeps up and loses nothing silently",
          "[tuio][udp][load]") {
  // 3 s of either 200 bundles/s of 50 cursors (~3 KB packets) or 1000 bundles/s of 10.
  Flood fl{50, 200.0, 600};
  SECTION("200 bundles/s x 50 cursors") {}
  SECTION("1000 bundles/s x 10 cursors") { fl = Flood{10, 1000.0, 3000}; }
  teleop::test::WarningGuard guard;
  teleop::TeleopSettings ts;
  ts.scene.floor = false;
  teleop::TeleopApp app(ts);  // built first: compiling the scene takes ~1 s
  std::vector<std::array<double, 2>> home;
  for (size_t f = 0; f < teleop::kFingers; ++f)
    home.push_back(touch::worldToPad(app.region().region, app.ik().tip[f].x() + 0.005, app.ik().tip[f].y()));

  touch::tuio::ReceiverSettings rs;
  rs.port = 0;
  touch::tuio::TuioReceiver rx(rs);
  REQUIRE(fl.cursors <= static_cast<int>(rs.tuio.max_touches));

  std::atomic<int> bundles_sent{0};
  std::atomic<bool> sender_done{false};
  int garbage = 0, late = 0;
  double send_span_s = 0;
  std::thread sender([&] {
    test::TestSender tx(rx.port(), "flood@127.0.0.1");
    const auto t0 = Clock::now();
    for (int k = 0; k < fl.bundles; ++k) {
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(k / fl.rate_hz)));
      tx.frame(k + 1, cursors(fl, k, home));
      bundles_sent = k + 1;
      if ((k + 1) % kGarbageEvery == 0) {
        test::sendRaw(rx.port(), {0xff, 0x00, 0x13, 0x37});
        ++garbage;
      }
      if ((k + 1) % kLateEvery == 0) {  // a reordered old frame: must be dropped, counted
        tx.frame(k + 1 - 10, cursors(fl, k - 10, home));
        ++late;
      }
    }
    send_span_s = std::chrono::duration<double>(Clock::now() - t0).count();
    // A last bundle after a pause: the kernel reports drops with the next packet read.
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    tx.frame(fl.bundles + 1, cursors(fl, fl.bundles, home));
    sender_done = true;
  });

  // The 50 Hz loop: take every frame up to now, step with the latest.
  const double dt = ts.ik.dt_s;
  std::vector<double> lateness_s;
  int frames_taken = 0, last_index = -1, max_per_tick = 0;
  bool consecutive = true, ordered = true, capped = true, finite = true;
  double last_t = -1;
  auto consume = [&](const std::vector<touch::TouchFrame>& frames) {
    for (const touch::TouchFrame& f : frames) {
      const int k = bundleIndex(fl, f);
      ordered = ordered && k > last_index && f.t_s >= last_t;
      consecutive = consecutive && k == last_index + 1;
      capped = capped && f.touches.size() == static_cast<size_t>(fl.cursors);
      last_index = k;
      last_t = f.t_s;
    }
    frames_taken += static_cast<int>(frames.size());
  };
  const auto start = Clock::now();
  auto prev_take = start;
  for (int tick = 0;; ++tick) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tick * dt));
    std::this_thread::sleep_until(due);
    const auto now = Clock::now();
    lateness_s.push_back(std::chrono::duration<double>(now - due).count());
    const bool done = sender_done.load();  // before taking: then nothing is sent after
    const std::vector<touch::TouchFrame> frames = rx.take(0);
    // Backlog: at most what the sender produced since the last take, plus 100 ms of
    // input the receiver thread may have been behind.
    const double since = std::chrono::duration<double>(now - prev_take).count();
    prev_take = now;
    max_per_tick = std::max(max_per_tick, static_cast<int>(frames.size()));
    CHECK(static_cast<double>(frames.size()) <= fl.rate_hz * (since + 0.1) + 2);
    consume(frames);
    app.step(frames.empty() ? nullptr : &frames.back());
    int active = 0;
    for (bool a : app.ik().active) active += a ? 1 : 0;
    capped = capped && active <= teleop::kFingers;
    for (int i = 0; i < app.model()->nq; ++i) finite = finite && std::isfinite(app.data()->qpos[i]);
    if (done) {  // everything sent has been read (or its drop reported): stop
      const touch::tuio::TuioStats now_st = rx.stats();
      const std::uint64_t total = static_cast<std::uint64_t>(fl.bundles + 1 + garbage + late);
      if (frames.empty() && now_st.packets + now_st.dropped_kernel >= total) break;
    }
    if (tick * dt > fl.bundles / fl.rate_hz + 3.0) break;  // the checks below say what is missing
  }
  sender.join();
  rx.stop();
  consume(rx.take(0));
  const touch::tuio::TuioStats st = rx.stats();
  const std::uint64_t sent = static_cast<std::uint64_t>(fl.bundles + 1 + garbage + late);
  double mean = 0, worst = 0;
  for (double l : lateness_s) mean += l / static_cast<double>(lateness_s.size()), worst = std::max(worst, l);
  const double updates_per_s = fl.bundles * fl.cursors / send_span_s;
  std::printf("tuio flood %d x %d: %.0f touch updates/s, %zu ticks, lateness mean %.2f ms max %.2f ms, most frames in "
              "one tick %d, loop %.2f s; %s\n",
              static_cast<int>(fl.rate_hz), fl.cursors, updates_per_s, lateness_s.size(), mean * 1e3, worst * 1e3, max_per_tick,
              std::chrono::duration<double>(Clock::now() - start).count(), st.summary().c_str());
  INFO(st.summary());
  INFO("sent " << sent << " packets, " << updates_per_s << " touch updates/s; ticks " << lateness_s.size()
               << ", lateness mean " << mean * 1e3 << " ms, max " << worst * 1e3 << " ms; most frames in one tick "
               << max_per_tick);

  // The flood was one: >= 9 000 touch updates per second over the sending span (the
  // sender catches up after a late wake-up, so only a stalled sender misses this).
  CHECK(updates_per_s > 9000);
  // Nothing silently lost: every packet sent was read or counted as dropped by the
  // kernel, and each read packet is one committed frame or one counted drop.
  CHECK(st.packets + st.dropped_kernel == sent);
  CHECK(st.frames_committed + st.dropped_late + st.dropped_malformed + st.dropped_kernel == sent);
  CHECK(st.dropped_malformed == static_cast<std::uint64_t>(garbage));
  CHECK(st.dropped_late <= static_cast<std::uint64_t>(late));
  CHECK(st.dropped_bad_args + st.dropped_unknown + st.dropped_unsupported + st.dropped_oversized == 0);
  // Every committed frame changed the state and reached the loop, in order.
  CHECK(st.frames_emitted == st.frames_committed);
  CHECK(static_cast<std::uint64_t>(frames_taken) == st.frames_emitted);
  CHECK(ordered);
  if (st.dropped_kernel == 0) {
    CHECK(st.dropped_late == static_cast<std::uint64_t>(late));
    CHECK(consecutive);  // no bundle missing
    CHECK(last_index == fl.bundles);
  }
  CHECK(capped);  // all cursors in every frame (<= max_touches), at most 5 fingers driven
  CHECK(finite);
  teleop::test::WarningGuard::checkData(app.data());
  // Lateness: generous bounds that still catch a loop held up by the input (a tick that
  // steps once per queued frame, 20 frames a tick at 1000 bundles/s, falls behind for
  // good). The
  // timing targets are the bench's; 0.25 s leaves room for a machine with 5 runnable
  // threads per core (seen: 155 ms at a load of 11 on 2 cores).
  CHECK(worst < 0.25);
  CHECK(mean < 0.025);
}
