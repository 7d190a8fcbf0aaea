// The TUIO receiver under hostile traffic over real UDP on loopback (issue 14):
// source names that are not UTF-8, hold newlines or run to kilobytes; 1000 sources
// coming and going; 20 000 senders. The session survives, its state stays at its
// caps (counted in the stats), its memory stays bounded, its recording replays to
// the same frames, and a fresh client still connects afterwards.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "touch/io/frames_jsonl.h"
#include "touch/tuio/replay.h"
#include "udp_helpers.h"

using namespace sticky;
using namespace sticky::test;
using Cur = TestSender::Cur;

namespace {

// Resident memory of this process, MB (/proc/self/status VmRSS).
double rssMb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb / 1024.0;
    }
    in.ignore(1 << 12, '\n');
  }
  return 0;
}

}  // namespace

TEST_CASE("tuio hostile: the session survives, stays bounded, replays, and admits a fresh client",
          "[tuio][udp][hostile]") {
  const std::string rec = "/tmp/sticky_hostile_udp_" + std::to_string(getpid()) + ".osc";
  ReceiverSettings rs;
  rs.tuio.touch_timeout_s = 0.2;
  rs.record_path = rec;
  LoopbackRx r(rs);
  const double rss0 = rssMb();
  std::uint64_t sent = 0;

  // Names a hostile or broken tracker sends as its TUIO source.
  TestSender s(r.rx.port());
  const std::vector<std::string> names = {std::string("bad\xff\xc0utf8", 10), "new\nline\r\n", std::string(8000, 'L'),
                                          "\x1b]0;title\x07\x1b[2J", "quote\"back\\slash"};
  for (size_t k = 0; k < names.size(); ++k) {
    s.src = names[k];
    s.frame(static_cast<int>(k + 1), {{1, 0.5f, 0.5f}});
    ++sent;
  }
  r.waitPackets(sent);
  REQUIRE_FALSE(r.frames.empty());
  for (const auto& f : r.frames)
    for (const auto& t : f.touches) {
      CHECK(t.source.size() <= rs.tuio.max_source_name_bytes);
      REQUIRE_NOTHROW(touch::frameToJson(f));
    }

  // 1000 sources coming and going from one sender: each puts a finger down and lifts it.
  for (int k = 0; k < 1000; ++k) {
    s.src = "src" + std::to_string(k);
    s.frame(1, {{1, 0.3f, 0.3f}});
    s.frame(2, {});
    sent += 2;
    if (k % 100 == 99) r.waitPackets(sent);
  }
  r.waitPackets(sent);
  CHECK(r.rx.stats().sources <= rs.tuio.max_sources);
  CHECK(r.rx.stats().sources_evicted >= 1000 - rs.tuio.max_sources);

  // 20 000 senders, one packet each, from 127.a.b.c addresses.
  const auto alive = oscBytes("/tuio/2Dcur", [] {
    lo_message m = lo_message_new();
    lo_message_add_string(m, "alive");
    return m;
  }());
  for (int k = 0; k < 20000; ++k) {
    const std::string ip = "127.1." + std::to_string(k / 200) + "." + std::to_string(1 + k % 200);
    sendRaw(r.rx.port(), alive, ip.c_str());
    ++sent;
  }
  r.waitPackets(sent - 2000);  // the kernel may drop some under the burst; counted
  const auto st = r.rx.stats();
  CHECK(st.senders <= rs.tuio.max_senders);
  CHECK(st.senders_evicted + st.senders_expired + st.dropped_kernel >= 20000 - rs.tuio.max_senders);
  CHECK(rssMb() - rss0 < 64);  // on main the sender map alone grew by ~290 MB for 20k senders

  // Everything idle times out; then a fresh client connects and is seen.
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  r.collect();
  CHECK(r.rx.stats().senders <= 1);
  TestSender fresh(r.rx.port(), "fresh-ipad");
  const size_t before = r.frames.size();
  fresh.frame(1, {{7, 0.25f, 0.75f}});
  r.waitPackets(r.rx.stats().packets + 1);
  // Its touch appears (and, 0.2 s later, may already have timed out again).
  REQUIRE(r.frames.size() > before);
  REQUIRE(r.frames[before].touches.size() == 1);
  CHECK(r.frames[before].touches[0].source == "fresh-ipad");
  CHECK(r.frames[before].touches[0].u == Approx(0.25));

  // The recording (newlines and bad bytes included) replays to the live frames.
  r.rx.stop();
  r.collect();
  const auto rep = touch::tuio::replayFile(rec, rs.tuio);
  CHECK(rep.warnings.empty());
  REQUIRE(rep.frames.size() == r.frames.size());
  for (size_t i = 0; i < rep.frames.size(); ++i) {
    CHECK(rep.frames[i].t_s == r.frames[i].t_s);
    CHECK(rep.frames[i].sameState(r.frames[i]));
  }
  std::remove(rec.c_str());
}

TEST_CASE("tuio hostile 9: /sticky/ markers from the network are dropped and never recorded", "[tuio][udp][hostile]") {
  // On main a /sticky/key packet was recorded and applied on replay though live
  // ignored it; a /sticky/end or /sticky/sender packet would cut or re-attribute
  // the replay.
  const std::string rec = "/tmp/sticky_hostile_markers_" + std::to_string(getpid()) + ".osc";
  ReceiverSettings rs;
  rs.record_path = rec;
  LoopbackRx r(rs);
  TestSender s(r.rx.port());
  s.message("/sticky/key", "si", "lift", 1);
  s.message("/sticky/end", "");
  s.message("/sticky/sender", "s", "1.2.3.4:5");
  s.frame(1, {{1, 0.5f, 0.5f}});
  r.waitPackets(4);
  touch::tuio::OscMessage key{"/sticky/key", {touch::tuio::OscArg::str("mode_create"), touch::tuio::OscArg::i32(1)}};
  r.rx.recordMarker(key);  // the session's own hot-key goes in
  r.rx.stop();
  CHECK(r.rx.stats().dropped_unknown == 3);
  std::ifstream in(rec);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text.find("\"lift\"") == std::string::npos);
  CHECK(text.find("\"1.2.3.4:5\"") == std::string::npos);
  CHECK(text.find("\"mode_create\"") != std::string::npos);
  const auto rep = touch::tuio::replayFile(rec, rs.tuio);
  REQUIRE_FALSE(rep.frames.empty());
  CHECK(rep.frames[0].touches.size() == 1);
  std::remove(rec.c_str());
}
