// Hostile input to the touch layer without sockets (issue 14): the TUIO state
// machine, recordings and the frames writer fed what a hostile or broken sender
// sends. Each case names the issue item it guards; each failed on main ff98d13.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <climits>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "touch/input_error.h"
#include "touch/io/frames_jsonl.h"
#include "touch/text.h"
#include "touch/tuio/osc.h"
#include "touch/tuio/oscdump_format.h"
#include "touch/tuio/recorder.h"
#include "touch/tuio/replay.h"
#include "touch/tuio/tuio_tracker.h"

using namespace sticky;
using namespace sticky::touch::tuio;

namespace {

OscMessage msg(const std::string& path, std::vector<OscArg> args) { return OscMessage{path, std::move(args)}; }
OscArg dbl(double x) {
  OscArg a;
  a.type = 'd';
  a.d = x;
  return a;
}

// One 2Dcur frame from `sender` with source `source`: touch `id` at (u, v), fseq f.
void frame(TuioTracker& t, const std::string& sender, double at, const std::string& source, int id, double u,
           double v, std::int32_t f, double du = 0) {
  t.handle(sender, at, msg("/tuio/2Dcur", {OscArg::str("source"), OscArg::str(source)}));
  t.handle(sender, at, msg("/tuio/2Dcur", {OscArg::str("alive"), OscArg::i32(id)}));
  t.handle(sender, at, msg("/tuio/2Dcur", {OscArg::str("set"), OscArg::i32(id), OscArg::f32(float(u)),
                                           OscArg::f32(float(v)), dbl(du), OscArg::f32(0), OscArg::f32(0)}));
  t.handle(sender, at, msg("/tuio/2Dcur", {OscArg::str("fseq"), OscArg::i32(f)}));
}

// Per process: ctest runs cases two at a time, and other checkouts may run theirs.
std::string tempPath(const std::string& name) { return "/tmp/sticky_hostile_" + std::to_string(getpid()) + "_" + name; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("hostile 1: a source name that is not UTF-8 is repaired, and frames still write", "[touch][hostile]") {
  // On main the JSON writer threw on such a name and the session exited 2.
  TuioTracker t;
  frame(t, "1.2.3.4:5", 0.0, std::string("pad\xff\xfe", 5), 1, 0.5, 0.5, 1);
  REQUIRE(t.current().touches.size() == 1);
  const std::string& src = t.current().touches[0].source;
  CHECK(text::validUtf8(src));
  CHECK(src == "pad\xEF\xBF\xBD\xEF\xBF\xBD");
  touch::TouchFrame raw = t.current();
  raw.touches[0].source = "\xc3\x28 bad";  // straight into the writer, bypassing the tracker
  std::string line;
  REQUIRE_NOTHROW(line = touch::frameToJson(raw));
  CHECK(text::validUtf8(line));
}

TEST_CASE("hostile 2: sources forgotten after the timeout; a 65th client is not locked out", "[touch][hostile]") {
  // On main sources were never forgotten: after 64 (sender, source) pairs every new
  // client was dropped as bad_args for the rest of the session.
  TuioSettings s;
  s.touch_timeout_s = 1.0;
  TuioTracker t(s);
  double now = 0;
  for (int k = 0; k < 200; ++k, now += 0.1)  // an iPad app restarting: new port each time
    frame(t, "10.0.0.2:" + std::to_string(4000 + k), now, "ipad", 1, 0.5, 0.5, 1);
  CHECK(t.stats().sources <= s.max_sources);
  frame(t, "10.0.0.3:9", now, "fresh", 1, 0.25, 0.25, 1);
  bool fresh = false;
  for (const auto& touch : t.current().touches) fresh = fresh || touch.source == "fresh";
  CHECK(fresh);
  t.expire(now + 5);
  CHECK(t.current().touches.empty());
  CHECK(t.stats().senders == 0);
  CHECK(t.stats().sources == 0);
  CHECK(t.stats().dropped_bad_args == 0);
}

TEST_CASE("hostile 2: a full source table evicts the oldest idle source first", "[touch][hostile]") {
  TuioSettings s;
  s.max_sources = 4;
  s.touch_timeout_s = 0;  // never: only the cap limits state
  TuioTracker t(s);
  frame(t, "a:1", 0, "real", 1, 0.5, 0.5, 1);  // the real device: has a touch
  for (int k = 0; k < 50; ++k)  // idle junk sources: alive lists with no touches
    t.handle("b:" + std::to_string(k), 1 + k, msg("/tuio/2Dcur", {OscArg::str("alive")}));
  REQUIRE(t.current().touches.size() == 1);
  CHECK(t.current().touches[0].source == "real");
  CHECK(t.stats().sources == 4);
  CHECK(t.stats().sources_evicted == 47);
  CHECK(t.stats().touches_evicted == 0);
}

TEST_CASE("hostile 5: 20 000 senders keep the sender table at its cap, counted", "[touch][hostile]") {
  // On main the sender map grew without bound (290 MB) and every message scanned it.
  TuioSettings s;
  s.touch_timeout_s = 0;
  TuioTracker t(s);
  for (int k = 0; k < 20000; ++k)
    t.handle("10.1." + std::to_string(k / 250) + "." + std::to_string(k % 250) + ":1", k * 1e-4,
             msg("/tuio/2Dcur", {OscArg::str("alive")}));
  CHECK(t.stats().senders == s.max_senders);
  CHECK(t.stats().senders_evicted == 20000 - s.max_senders);
  frame(t, "127.0.0.1:5", 3, "fresh", 1, 0.5, 0.5, 1);
  CHECK(t.current().touches.size() == 1);
}

TEST_CASE("hostile 17: fseq order is still checked after it wraps past 2^31 - 1", "[touch][hostile]") {
  // On main every frame with fseq <= 0 was "redundant": after the wrap nothing was late.
  TuioTracker t;
  frame(t, "a:1", 0.0, "s", 1, 0.1, 0.5, INT32_MAX - 1);
  frame(t, "a:1", 0.1, "s", 1, 0.2, 0.5, INT32_MIN + 1);  // 3 frames later, wrapped
  CHECK(t.current().touches.at(0).u == Approx(0.2));
  frame(t, "a:1", 0.2, "s", 1, 0.3, 0.5, INT32_MAX);  // 2 frames before the last: late
  CHECK(t.current().touches.at(0).u == Approx(0.2));
  CHECK(t.stats().dropped_late == 1);
  CHECK(t.stats().restarts == 0);
}

TEST_CASE("hostile 17: a velocity of 1e300 is a bad argument, not a frame", "[touch][hostile]") {
  TuioTracker t;
  frame(t, "a:1", 0.0, "s", 1, 0.5, 0.5, 1, 1e300);
  CHECK(t.current().touches.empty());
  CHECK(t.stats().dropped_bad_args == 1);
}

TEST_CASE("hostile 6: a newline inside an OSC string stays on its line and reads back", "[touch][hostile]") {
  // On main it was written raw and the recording became unreadable.
  const OscMessage m = msg("/tuio/2Dcur", {OscArg::str("source"), OscArg::str("a\nb\r\"c\\\x01")});
  const std::string line = formatOscdumpLine(0x0000000100000000ull, m);
  CHECK(line.find('\n') == std::string::npos);
  CHECK(line.find('\r') == std::string::npos);
  std::string error;
  const auto back = parseOscdumpLine(line, error);
  REQUIRE(back);
  CHECK(back->message == m);
}

TEST_CASE("hostile 6: an address with a space or control byte is malformed; a char of any byte reads back",
          "[touch][hostile]") {
  // Found by fuzz_oscdump_line (this wave): an address holding CRs was accepted, written
  // raw, and read back shorter; a char ' ' or '\n' split its line.
  for (const std::string& path : {std::string("/tuio/2Dcur\n"), std::string("/a b"), std::string("/\xe8\r\r"),
                                 std::string("/x\x7f")}) {  // each has a byte that splits or ends a line
    CAPTURE(path);
    CHECK_FALSE(isOscAddress(path));
    const auto packet = encodeMessage(msg(path, {OscArg::i32(1)}));
    std::vector<OscMessage> out;
    CHECK(decodePacket(packet.data(), packet.size(), out) == DecodeStatus::malformed);
    CHECK(out.empty());
    std::string error;
    CHECK_FALSE(parseOscdumpLine("00000001.00000000 " + path + " i 1", error));
  }
  CHECK(isOscAddress("/tuio/2Dcur"));
  // A high byte (an old file's UTF-8 address) does not break a line: the network drops
  // it, a recording reads it as it is (and ignores the unknown address).
  CHECK_FALSE(isOscAddress("/\xe2\x98\x83"));
  std::string err;
  CHECK(parseOscdumpLine("00000001.00000000 /\xe2\x98\x83 s \"x\"", err));
  for (int c : {0x20, 0x0a, 0x0d, 0x00, 0x27, 0x5c, 0x7f, 0xff, 0x41}) {
    CAPTURE(c);
    OscArg a;
    a.type = 'c';
    a.i = c;
    const OscMessage m = msg("/tuio/2Dcur", {a});
    std::vector<OscMessage> decoded;
    const auto bytes = encodeMessage(m);
    REQUIRE(decodePacket(bytes.data(), bytes.size(), decoded) == DecodeStatus::ok);
    const std::string line = formatOscdumpLine(0x0000000100000000ull, decoded.at(0));
    CHECK(line.find_first_of("\n\r") == std::string::npos);
    CHECK(line.find(' ', line.find(" c ") + 3) == std::string::npos);  // oscsendfile splits at spaces
    std::string error;
    const auto back = parseOscdumpLine(line, error);
    REQUIRE(back);
    CHECK(back->message == decoded.at(0));
  }
}

TEST_CASE("hostile 6: a recording cut mid-line by SIGKILL replays its complete lines, with a warning",
          "[touch][hostile]") {
  // On main the whole file was rejected.
  const std::string path = tempPath("cut.osc");
  {
    std::ofstream out(path, std::ios::binary);
    out << "00000001.00000000 /sticky/start s \"sticky 0.1\"\n"
        << "00000001.00000000 /tuio/2Dcur ss \"source\" \"s\"\n"
        << "00000001.00000000 /tuio/2Dcur si \"alive\" 1\n"
        << "00000001.00000000 /tuio/2Dcur sifffff \"set\" 1 0.5 0.5 0 0 0\n"
        << "00000001.00000000 /tuio/2Dcur si \"fseq\" 1\n"
        << "00000001.80000000 /tuio/2Dcur sifffff \"set\" 1 0.";  // no newline: cut
  }
  const ReplayResult r = replayFile(path, {});
  REQUIRE(r.frames.size() == 2);  // down, then timed out
  CHECK(r.frames[0].touches.size() == 1);
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].find(":6: incomplete last line") != std::string::npos);
  std::remove(path.c_str());
}

TEST_CASE("hostile 6: a malformed line that is not the last is still an error naming its line", "[touch][hostile]") {
  const std::string path = tempPath("bad_mid.osc");
  {
    std::ofstream out(path);
    out << "00000001.00000000 /tuio/2Dcur si \"fseq\" 1.5\n00000001.00000000 /tuio/2Dcur si \"fseq\" 1\n";
  }
  try {
    replayFile(path, {});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 1);
    CHECK(e.field() == "argument 2 (i)");
  }
  std::remove(path.c_str());
}

TEST_CASE("hostile 13: a bad time tag is reported as a time tag, with no raw bytes", "[touch][hostile]") {
  // On main "0000000G.00000000 /x" was reported as a bad path.
  std::string error;
  CHECK_FALSE(parseOscdumpLine("0000000G.00000000 /tuio/2Dcur", error));
  CHECK(error.rfind("time tag:", 0) == 0);
  CHECK_FALSE(parseOscdumpLine("\x1b]0;owned\x07 /tuio/2Dcur", error));
  CHECK(error.find('\x1b') == std::string::npos);
  CHECK(error.find("\\x1B") != std::string::npos);
}

TEST_CASE("hostile 7: the replay knows the line of its latest time tag", "[touch][hostile]") {
  const std::string path = tempPath("future.osc");
  {
    std::ofstream out(path);
    out << "00000001.00000000 /sticky/start s \"x\"\n"
        << "00000001.00000000 /tuio/2Dcur si \"fseq\" 1\n"
        << "F0000000.00000000 /tuio/2Dcur si \"fseq\" 2\n"
        << "00000002.00000000 /tuio/2Dcur si \"fseq\" 3\n";
  }
  const ReplayResult r = replayFile(path, {});
  CHECK(r.end_s > 1e9);
  CHECK(r.end_line == 3);
  std::remove(path.c_str());
}

TEST_CASE("hostile 11: the recording and the frames file stop at their size budget, counted", "[touch][hostile]") {
  const std::string rec = tempPath("cap.osc"), frames = tempPath("cap.jsonl");
  {
    Recorder r(rec, 0x100000000ull, {}, 4096);
    for (int k = 0; k < 1000; ++k) r.write(0x100000000ull, "a:1", msg("/tuio/2Dcur", {OscArg::str("fseq"), OscArg::i32(k)}));
    CHECK(r.messagesDropped() > 900);
    r.close(0x200000000ull);
    CHECK(r.error().empty());
  }
  CHECK(slurp(rec).size() <= 4096 + 64);
  CHECK(slurp(rec).find("/sticky/end") != std::string::npos);  // still closed properly
  touch::FramesWriter w(frames, 1000);
  touch::TouchFrame f;
  f.touches.resize(1);
  for (int k = 0; k < 100; ++k) w.write(f);
  w.close();
  CHECK(w.error().empty());
  CHECK(w.dropped() > 80);
  CHECK(slurp(frames).size() <= 1000);
  std::remove(rec.c_str());
  std::remove(frames.c_str());
}

TEST_CASE("hostile 16: writing the recording or frames to a full device is an error", "[touch][hostile]") {
  // On main both exited 0 with nothing written.
  Recorder r("/dev/full", 0x100000000ull);
  for (int k = 0; k < 5000; ++k) r.write(0x100000000ull, "a:1", msg("/tuio/2Dcur", {OscArg::str("fseq"), OscArg::i32(k)}));
  r.close(0x200000000ull);
  CHECK(r.error().find("No space left") != std::string::npos);
  touch::FramesWriter w("/dev/full");
  w.write(touch::TouchFrame{});
  w.close();
  CHECK(w.error().find("No space left") != std::string::npos);
}

TEST_CASE("hostile: recordings keep the receiver settings, and read them back", "[touch][hostile]") {
  // On main a replay needed every receiver flag restated to give the live frames.
  const std::string path = tempPath("settings.osc");
  TuioSettings s;
  s.touch_timeout_s = 0.75;
  s.flip_u = true;
  s.swap_uv = true;
  s.tilt.axis = 2;
  s.tilt.sign = -1;
  s.tilt.alpha = 0.25;
  {
    Recorder r(path, 0x100000000ull, s);
    r.close(0x200000000ull);
  }
  const auto back = recordedSettings(path, TuioSettings{});
  REQUIRE(back);
  CHECK(back->touch_timeout_s == 0.75);
  CHECK(back->flip_u);
  CHECK_FALSE(back->flip_v);
  CHECK(back->swap_uv);
  CHECK(back->tilt.axis == 2);
  CHECK(back->tilt.sign == -1);
  CHECK(back->tilt.alpha == 0.25);
  std::remove(path.c_str());
}

TEST_CASE("text: printable escapes terminal controls, sanitize repairs UTF-8", "[touch][hostile]") {
  CHECK(text::printable("a\x1b[2Jb") == "a\\x1B[2Jb");
  CHECK(text::printable("\xc2\x9b" "31m") == "\\xC2\\x9B31m");  // C1 CSI
  CHECK(text::printable("caf\xc3\xa9") == "caf\xc3\xa9");
  CHECK(text::validUtf8("caf\xc3\xa9"));
  CHECK_FALSE(text::validUtf8("\xed\xa0\x80"));  // a surrogate
  CHECK_FALSE(text::validUtf8("\xc0\xaf"));      // overlong '/'
  CHECK(text::sanitizeUtf8("ab\xe2\x82", 100) == "ab\xEF\xBF\xBD\xEF\xBF\xBD");
  CHECK(text::sanitizeUtf8("\xc3\xa9\xc3\xa9", 3) == "\xc3\xa9");  // cut on a character boundary
}

TEST_CASE("text: csvField quotes exactly the fields CSV needs quoted (RFC 4180)", "[touch][hostile]") {
  CHECK(text::csvField("cloth/tear.yaml") == "cloth/tear.yaml");
  CHECK(text::csvField("") == "");
  CHECK(text::csvField("a,b") == "\"a,b\"");
  CHECK(text::csvField("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(text::csvField("two\nlines") == "\"two\nlines\"");
  CHECK(text::csvField("cr\rhere") == "\"cr\rhere\"");
}
