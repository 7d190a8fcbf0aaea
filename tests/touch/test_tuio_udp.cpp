// TUIO over real UDP on loopback: packets are sent with liblo (or as raw bytes from
// a chosen loopback address) to a TuioReceiver on a free port.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "touch/io/frames_jsonl.h"
#include "touch/tuio/replay.h"
#include "touch/tuio/tuio_writer.h"
#include "udp_helpers.h"

using namespace sticky;
using namespace sticky::test;
using Cur = TestSender::Cur;

// Positions cross the wire as float32: compare with the float's value.
static double f32(double x) { return static_cast<double>(static_cast<float>(x)); }

TEST_CASE("tuio: alive/set/fseq make touches appear, move and vanish", "[tuio][udp]") {
  LoopbackRx r;
  TestSender s(r.rx.port());
  s.frame(1, {{1, 0.25f, 0.75f, 0.5f, -0.5f}});
  r.waitPackets(1);
  REQUIRE(r.last().touches.size() == 1);
  const touch::Touch t1 = r.last().touches[0];
  CHECK(t1.u == f32(0.25));
  CHECK(t1.v == f32(0.75));
  CHECK(t1.du == f32(0.5));
  CHECK(t1.dv == f32(-0.5));
  CHECK(t1.id == 1);
  CHECK(t1.source == "test@127.0.0.1");

  s.frame(2, {{1, 0.3f, 0.75f}, {7, 0.6f, 0.1f}});
  r.waitPackets(2);
  REQUIRE(r.last().touches.size() == 2);
  CHECK(r.last().touches[0].uid == t1.uid);  // same finger keeps its uid
  CHECK(r.last().touches[0].u == f32(0.3));
  CHECK(r.last().touches[1].uid > t1.uid);   // arrival order
  const auto uid7 = r.last().touches[1].uid;

  s.frame(3, {{7, 0.6f, 0.2f}});
  r.waitPackets(3);
  REQUIRE(r.last().touches.size() == 1);
  CHECK(r.last().touches[0].uid == uid7);

  s.frame(4, {});
  r.waitPackets(4);
  CHECK(r.last().touches.empty());
  CHECK(r.rx.stats().frames_committed == 4);
  CHECK(r.rx.stats().dropped() == 0);
}

TEST_CASE("tuio: unbundled messages commit on fseq", "[tuio][udp]") {
  LoopbackRx r;
  TestSender s(r.rx.port());
  s.message("/tuio/2Dcur", "si", "alive", 3);
  s.message("/tuio/2Dcur", "sifffff", "set", 3, 0.5f, 0.5f, 0.0f, 0.0f, 0.0f);
  r.waitPackets(2);
  CHECK(r.frames.empty());  // nothing until the frame is committed
  s.message("/tuio/2Dcur", "si", "fseq", 1);
  r.waitPackets(3);
  REQUIRE(r.frames.size() == 1);
  CHECK(r.last().touches.size() == 1);
}

TEST_CASE("tuio: two sources with the same session ids stay apart", "[tuio][udp]") {
  LoopbackRx r;
  TestSender a(r.rx.port(), "padA@127.0.0.1"), b(r.rx.port(), "padB@127.0.0.1");
  a.frame(1, {{1, 0.1f, 0.1f}});
  b.frame(1, {{1, 0.9f, 0.9f}});
  r.waitPackets(2);
  REQUIRE(r.last().touches.size() == 2);
  CHECK(r.last().touches[0].source != r.last().touches[1].source);
  b.frame(2, {});  // B lifts: A's touch 1 must remain
  r.waitPackets(3);
  REQUIRE(r.last().touches.size() == 1);
  CHECK(r.last().touches[0].source == "padA@127.0.0.1");
  CHECK(r.last().touches[0].u == f32(0.1));
}

TEST_CASE("tuio: a frame split over packets with equal fseq is accepted", "[tuio][udp]") {
  LoopbackRx r;
  TestSender s(r.rx.port());
  s.frame(5, {{1, 0.2f, 0.2f}});
  s.frame(5, {{1, 0.2f, 0.2f}, {2, 0.4f, 0.4f}});
  r.waitPackets(2);
  CHECK(r.last().touches.size() == 2);
  CHECK(r.rx.stats().dropped_late == 0);
}

TEST_CASE("tuio: late frames are dropped, lost frames skipped, restarts accepted", "[tuio][udp]") {
  LoopbackRx r;
  TestSender s(r.rx.port());
  s.frame(10, {{1, 0.6f, 0.5f}});
  s.frame(8, {{1, 0.2f, 0.5f}});  // arrives late (reordered): dropped
  r.waitPackets(2);
  CHECK(r.last().touches.at(0).u == f32(0.6));
  CHECK(r.rx.stats().dropped_late == 1);
  s.frame(15, {{1, 0.7f, 0.5f}});  // 11..14 lost: fine
  r.waitPackets(3);
  CHECK(r.last().touches.at(0).u == f32(0.7));
  s.frame(-1, {{1, 0.75f, 0.5f}});  // redundant frame (fseq <= 0): accepted
  r.waitPackets(4);
  CHECK(r.last().touches.at(0).u == f32(0.75));
  s.frame(500, {{1, 0.8f, 0.5f}});
  s.frame(2, {{1, 0.1f, 0.5f}});  // fell back by 498 > 100: the sender restarted
  r.waitPackets(6);
  CHECK(r.last().touches.at(0).u == f32(0.1));
  CHECK(r.rx.stats().restarts == 1);
  CHECK(r.rx.stats().dropped_late == 1);
}

TEST_CASE("tuio: a vanished sender's touches time out at last traffic + timeout", "[tuio][udp]") {
  ReceiverSettings rs;
  rs.tuio.touch_timeout_s = 0.15;
  LoopbackRx r(rs);
  TestSender s(r.rx.port());
  s.frame(1, {{1, 0.5f, 0.5f}});
  r.waitPackets(1);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  r.collect();
  REQUIRE(r.frames.size() == 2);
  CHECK(r.last().touches.empty());
  // Exactly at last traffic + timeout, whenever the receiver noticed it.
  CHECK(r.frames[1].t_s - r.frames[0].t_s == Approx(0.15).margin(1e-9));
  CHECK(r.rx.stats().timeouts == 1);
}

TEST_CASE("tuio: any traffic from the sender keeps its touches alive", "[tuio][udp]") {
  ReceiverSettings rs;
  rs.tuio.touch_timeout_s = 0.15;
  LoopbackRx r(rs);
  TestSender s(r.rx.port());
  s.frame(1, {{1, 0.5f, 0.5f}});
  for (int k = 0; k < 8; ++k) {  // 0.4 s of accelerometer traffic only
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    s.message("/accxyz", "fff", 0.0f, 0.0f, -1.0f);
  }
  r.waitPackets(9);
  CHECK(r.last().touches.size() == 1);
  CHECK(r.rx.stats().timeouts == 0);
}

TEST_CASE("tuio: the allow list keeps only listed senders", "[tuio][udp]") {
  ReceiverSettings rs;
  rs.allow = {"127.0.0.2"};
  LoopbackRx r(rs);
  const std::vector<std::uint8_t> frame = sticky::touch::tuio::encodeCursorFrame("", 1, {{1, 0.5f, 0.5f}});
  sendRaw(r.rx.port(), frame, "127.0.0.1");
  r.waitPackets(1);
  CHECK(r.frames.empty());
  CHECK(r.rx.stats().dropped_sender == 1);
  sendRaw(r.rx.port(), frame, "127.0.0.2");
  r.waitPackets(2);
  REQUIRE(r.frames.size() == 1);
  CHECK(r.last().touches.size() == 1);
  CHECK(r.last().touches[0].source.rfind("127.0.0.2:", 0) == 0);  // no source name: the address
}

TEST_CASE("tuio: malformed packets and messages are dropped and counted", "[tuio][udp]") {
  ReceiverSettings rs;
  rs.max_packet_bytes = 1024;
  LoopbackRx r(rs);
  TestSender s(r.rx.port());
  const int port = r.rx.port();
  std::uint64_t sent = 0;
  // Wrong types: a string where x goes; a session id that is not an integer.
  s.message("/tuio/2Dcur", "sisffff", "set", 1, "x", 0.5f, 0.f, 0.f, 0.f), ++sent;
  s.message("/tuio/2Dcur", "sffffff", "set", 1.5f, 0.5f, 0.5f, 0.f, 0.f, 0.f), ++sent;
  // Non-finite numbers and coordinates outside [0, 1].
  s.message("/tuio/2Dcur", "sifffff", "set", 1, std::nanf(""), 0.5f, 0.f, 0.f, 0.f), ++sent;
  s.message("/tuio/2Dcur", "sifffff", "set", 1, 0.5f, INFINITY, 0.f, 0.f, 0.f), ++sent;
  s.message("/tuio/2Dcur", "sifffff", "set", 1, 1.5f, 0.5f, 0.f, 0.f, 0.f), ++sent;
  s.message("/tuio/2Dcur", "sifffff", "set", 1, 0.5f, -0.01f, 0.f, 0.f, 0.f), ++sent;
  s.message("/tuio/2Dcur", "sifff", "set", 1, 0.5f, 0.5f, 0.f), ++sent;  // too few arguments
  s.message("/tuio/2Dcur", "si", "alive", 1), ++sent;  // alive 1 with no valid set yet
  s.message("/accxyz", "ff", 0.f, 1.f), ++sent;        // two numbers, needs three
  s.message("/accxyz", "fff", 0.f, 0.f, 0.f), ++sent;  // no direction
  s.message("/tuio/2Dcur", "si", "fseq", 1), ++sent;
  const std::uint64_t bad_args = 9;
  // Unknown addresses and commands.
  s.message("/tuio/3Dobj", "si", "alive", 1), ++sent;
  s.message("/tuio/2Dcur", "si", "bogus", 1), ++sent;
  // Truncated: a valid message cut short; bad alignment; a bundle with a bad size.
  lo_message m = lo_message_new();
  lo_message_add(m, "sifffff", "set", 1, 0.5f, 0.5f, 0.f, 0.f, 0.f);
  auto bytes = oscBytes("/tuio/2Dcur", m);
  sendRaw(port, std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 8)), ++sent;
  sendRaw(port, std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 3)), ++sent;
  std::vector<std::uint8_t> bundle = {'#', 'b', 'u', 'n', 'd', 'l', 'e', 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0x10, 0};
  sendRaw(port, bundle), ++sent;
  sendRaw(port, {0xff, 0x00, 0x13, 0x37}), ++sent;
  sendRaw(port, {}), ++sent;  // empty datagram
  // Oversized: larger than max_packet_bytes.
  sendRaw(port, std::vector<std::uint8_t>(2000, 0)), ++sent;
  // Unsupported argument type (a blob).
  m = lo_message_new();
  lo_blob blob = lo_blob_new(4, "abcd");
  lo_message_add_string(m, "set");
  lo_message_add_blob(m, blob);
  sendRaw(port, oscBytes("/tuio/2Dcur", m)), ++sent;
  lo_blob_free(blob);

  r.waitPackets(sent);
  const auto st = r.rx.stats();
  CHECK(st.packets == sent);
  CHECK(st.dropped_bad_args == bad_args);
  CHECK(st.dropped_unknown == 2);
  CHECK(st.dropped_malformed == 5);
  CHECK(st.dropped_oversized == 1);
  CHECK(st.dropped_unsupported == 1);
  // None of it made a touch: alive 1 without a position shows nothing.
  for (const auto& f : r.frames) CHECK(f.touches.empty());
  // The receiver still works.
  s.frame(2, {{1, 0.5f, 0.5f}});
  r.waitPackets(sent + 1);
  CHECK(r.last().touches.size() == 1);
}

TEST_CASE("tuio: numbers may be int, float or double, extra arguments are ignored", "[tuio][udp]") {
  LoopbackRx r;
  TestSender s(r.rx.port());
  s.message("/tuio/2Dcur", "si", "alive", 4);
  s.message("/tuio/2Dcur", "sfddiiiii", "set", 4.0f, 0.25, 0.5, 0, 0, 0, 640, 480);
  s.message("/tuio/2Dcur", "sh", "fseq", int64_t{1});
  r.waitPackets(3);
  REQUIRE(r.frames.size() == 1);
  REQUIRE(r.last().touches.size() == 1);
  CHECK(r.last().touches[0].id == 4);
  CHECK(r.last().touches[0].u == 0.25);  // doubles arrive exactly
  CHECK(r.last().touches[0].v == 0.5);
}

TEST_CASE("tuio: 2Dblb gives area, width and height to the cursor with its session id", "[tuio][udp]") {
  LoopbackRx r;
  TestSender s(r.rx.port());
  s.frame(1, {{9, 0.5f, 0.5f}});
  s.message("/tuio/2Dblb", "si", "alive", 9);
  s.message("/tuio/2Dblb", "sifffffffffff", "set", 9, 0.5f, 0.5f, 0.0f, 0.05f, 0.04f, 0.002f, 0.f,
            0.f, 0.f, 0.f, 0.f);
  s.message("/tuio/2Dblb", "si", "fseq", 1);
  r.waitPackets(4);
  REQUIRE(r.last().touches.size() == 1);
  const auto& t = r.last().touches[0];
  REQUIRE(t.area);
  CHECK(*t.area == f32(0.002));
  CHECK(*t.width == f32(0.05));
  CHECK(*t.height == f32(0.04));
  CHECK(r.frames.front().touches[0].area == std::nullopt);  // before the blob frame
  REQUIRE(t.angle);
  CHECK(*t.angle == 0.0);
}

TEST_CASE("tuio: 2Dblb angle is carried, and turned with a swapped and flipped pad", "[tuio][udp]") {
  for (int swap = 0; swap < 2; ++swap) {
    ReceiverSettings rs;
    rs.tuio.swap_uv = swap == 1;
    rs.tuio.flip_u = swap == 1;
    LoopbackRx r(rs);
    TestSender s(r.rx.port());
    s.frame(1, {{9, 0.5f, 0.5f}});
    s.message("/tuio/2Dblb", "si", "alive", 9);
    s.message("/tuio/2Dblb", "sifffffffffff", "set", 9, 0.5f, 0.5f, 0.3f, 0.05f, 0.04f, 0.002f, 0.f,
              0.f, 0.f, 0.f, 0.f);
    s.message("/tuio/2Dblb", "si", "fseq", 1);
    r.waitPackets(4);
    REQUIRE(r.last().touches.size() == 1);
    const auto& t = r.last().touches[0];
    REQUIRE(t.angle);
    // Unswapped: as sent. Swapped then u flipped: the reported width is the raw height
    // axis, (-sin a, cos a) -> swap (cos a, -sin a) -> flip u (-cos a, -sin a): the
    // line at angle a again (mod pi).
    const double expect = swap ? M_PI - (-double(0.3f)) : double(0.3f);
    CHECK(*t.angle == Approx(expect).margin(1e-6));
    CHECK(*t.width == f32(swap ? 0.04 : 0.05));
  }
}

TEST_CASE("tuio: axis flip and swap", "[tuio][udp]") {
  ReceiverSettings rs;
  rs.tuio.swap_uv = true;
  rs.tuio.flip_u = true;
  LoopbackRx r(rs);
  TestSender s(r.rx.port());
  s.frame(1, {{1, 0.25f, 0.125f, 1.0f, 2.0f}});
  r.waitPackets(1);
  const auto& t = r.last().touches.at(0);
  CHECK(t.u == Approx(1.0 - 0.125));  // swapped, then mirrored
  CHECK(t.v == Approx(0.25));
  CHECK(t.du == Approx(-2.0));
  CHECK(t.dv == Approx(1.0));
}

TEST_CASE("tuio: accelerometer messages of every known address give filtered tilt", "[tuio][udp]") {
  LoopbackRx r;
  TestSender s(r.rx.port());
  s.message("/accxyz", "fff", 0.0f, 0.5f, -0.5f);  // pitch 45 degrees, in g
  r.waitPackets(1);
  REQUIRE(r.last().tilt_rad);
  CHECK(*r.last().tilt_rad == Approx(M_PI / 4));  // the first sample initialises the filter
  s.message("/msaremote/accelerometer", "iii", 0, 0, -10);  // flat, ints in m/s^2
  r.waitPackets(2);
  CHECK(*r.last().tilt_rad == Approx(0.9 * M_PI / 4));  // eq. 3.6, alpha 0.1
  s.message("/acxyz", "ddd", 0.0, 0.0, -9.81);
  r.waitPackets(3);
  CHECK(*r.last().tilt_rad == Approx(0.81 * M_PI / 4));
  CHECK(r.rx.stats().tilt_samples == 3);
}

TEST_CASE("tuio: record then replay gives identical frames", "[tuio][udp][replay]") {
  const std::string path = "test_record_replay.osc";
  ReceiverSettings rs;
  rs.record_path = path;
  rs.tuio.touch_timeout_s = 0.1;
  std::vector<std::string> live;
  {
    LoopbackRx r(rs);
    TestSender a(r.rx.port(), "a@127.0.0.1"), b(r.rx.port(), "b@127.0.0.1");
    for (int k = 0; k < 20; ++k) {
      a.frame(k + 1, {{1, 0.01f * k + 0.1f, 0.123456789f, 0.3f, -0.1f}});
      if (k % 3 == 0) b.frame(k + 1, {{1, 0.9f, 0.01f * k}, {2, 0.5f, 0.5f}});
      if (k % 4 == 0) a.message("/accxyz", "fff", 0.01f * k, 0.2f, -0.9f);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(250));  // let both time out
    r.rx.stop();
    r.collect();
    for (const auto& f : r.frames) live.push_back(touch::frameToJson(f));
    CHECK(r.rx.stats().timeouts == 3);
  }
  const auto rep = touch::tuio::replayFile(path, rs.tuio);
  std::vector<std::string> replayed;
  for (const auto& f : rep.frames) replayed.push_back(touch::frameToJson(f));
  REQUIRE(live.size() > 20);
  CHECK(replayed == live);
  std::remove(path.c_str());
}

TEST_CASE("tuio: an oscdump capture replays", "[tuio][udp][replay]") {
  // Capture with liblo's own oscdump on a fixed port range, then replay the text.
  const int port = 39000 + (static_cast<int>(::getpid()) % 1000);
  const std::string path = "test_oscdump_capture.txt";
  const std::string cmd = "oscdump -L " + std::to_string(port) + " > " + path + " 2>/dev/null & echo $! > " + path + ".pid";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  {
    TestSender s(port);
    s.frame(1, {{1, 0.25f, 0.5f}});
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    s.frame(2, {{1, 0.5f, 0.5f}, {2, 0.75f, 0.25f}});
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    s.frame(3, {});
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  REQUIRE(std::system(("kill $(cat " + path + ".pid)").c_str()) == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto rep = touch::tuio::replayFile(path, {});
  REQUIRE(rep.frames.size() == 3);
  CHECK(rep.frames[0].touches.size() == 1);
  CHECK(rep.frames[0].touches[0].u == Approx(0.25));
  CHECK(rep.frames[1].touches.size() == 2);
  CHECK(rep.frames[1].touches[1].u == Approx(0.75));
  CHECK(rep.frames[2].touches.empty());
  std::remove(path.c_str());
  std::remove((path + ".pid").c_str());
}

TEST_CASE("tuio: a flood of sources or touches cannot grow state without bound", "[tuio][udp]") {
  // Sources beyond the cap evict the least recently heard ones (issue 14: refusing
  // them locked every new client out); an alive list over max_touches is refused.
  ReceiverSettings rs;
  rs.tuio.max_sources = 3;
  rs.tuio.max_touches = 4;
  LoopbackRx r(rs);
  TestSender s(r.rx.port());
  for (int k = 0; k < 5; ++k) {
    s.src = "flood" + std::to_string(k);
    s.frame(1, {{1, 0.5f, 0.5f}});
  }
  r.waitPackets(5);
  REQUIRE(r.last().touches.size() == 3);  // flood0 and flood1 evicted
  CHECK(r.last().touches[0].source == "flood2");
  CHECK(r.rx.stats().sources == 3);
  CHECK(r.rx.stats().sources_evicted == 2);
  CHECK(r.rx.stats().touches_evicted == 2);
  s.src = "flood4";
  s.frame(2, {{1, 0.1f, 0.1f}, {2, 0.2f, 0.2f}, {3, 0.3f, 0.3f}, {4, 0.4f, 0.4f}, {5, 0.5f, 0.5f}});
  r.waitPackets(6);
  CHECK(r.last().touches.size() == 3);  // the five-touch alive list was refused: unchanged
  CHECK(r.rx.stats().dropped_bad_args >= 1);
}
