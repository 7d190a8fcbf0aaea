// Touch files: OSC decoding, oscdump text, frames as JSON lines, tracks from YAML.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "touch/input_error.h"
#include "touch/io/frames_jsonl.h"
#include "touch/io/track_yaml.h"
#include "touch/tuio/osc.h"
#include "touch/tuio/oscdump_format.h"
#include "touch/tuio/replay.h"
#include "touch/tuio/tuio_tracker.h"

using namespace sticky;
using namespace sticky::touch;
using namespace sticky::touch::tuio;

static OscMessage sample() {
  OscMessage m;
  m.path = "/tuio/2Dcur";
  m.args = {OscArg::str("set"), OscArg::i32(-7), OscArg::f32(0.123456789f), OscArg::f32(1e-7f)};
  OscArg d;
  d.type = 'd';
  d.d = 0.1;
  m.args.push_back(d);
  OscArg t;
  t.type = 'T';
  m.args.push_back(t);
  // No spaces: they are written as '_' (see the oscsendfile case below).
  m.args.push_back(OscArg::str("with_\"quotes\"_and_\\"));
  return m;
}

TEST_CASE("osc: encode then decode gives the same message", "[touch][osc]") {
  const OscMessage m = sample();
  const auto bytes = encodeMessage(m);
  std::vector<OscMessage> out;
  REQUIRE(decodePacket(bytes.data(), bytes.size(), out) == DecodeStatus::ok);
  REQUIRE(out.size() == 1);
  CHECK(out[0] == m);
}

TEST_CASE("osc: nested bundles keep message order, bad sizes are malformed", "[touch][osc]") {
  const auto a = encodeMessage(sample());
  auto be32 = [](std::vector<std::uint8_t>& v, std::uint32_t n) {
    for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(n >> s));
  };
  std::vector<std::uint8_t> inner = {'#', 'b', 'u', 'n', 'd', 'l', 'e', 0, 0, 0, 0, 0, 0, 0, 0, 1};
  be32(inner, static_cast<std::uint32_t>(a.size()));
  inner.insert(inner.end(), a.begin(), a.end());
  std::vector<std::uint8_t> outer = {'#', 'b', 'u', 'n', 'd', 'l', 'e', 0, 0, 0, 0, 0, 0, 0, 0, 1};
  be32(outer, static_cast<std::uint32_t>(a.size()));
  outer.insert(outer.end(), a.begin(), a.end());
  be32(outer, static_cast<std::uint32_t>(inner.size()));
  outer.insert(outer.end(), inner.begin(), inner.end());
  std::vector<OscMessage> out;
  REQUIRE(decodePacket(outer.data(), outer.size(), out) == DecodeStatus::ok);
  CHECK(out.size() == 2);
  // Element size running past the end of the packet.
  outer[16 + 3] = static_cast<std::uint8_t>(outer[16 + 3] + 4);
  out.clear();
  CHECK(decodePacket(outer.data(), outer.size(), out) == DecodeStatus::malformed);
  CHECK(out.empty());  // a bad packet adds nothing, not even its good first half
}

TEST_CASE("oscdump: a line round-trips exactly, floats included", "[touch][oscdump]") {
  const OscMessage m = sample();
  const TimeTag tag = (TimeTag(0xeec9e367) << 32) | 0x903137afu;
  const std::string line = formatOscdumpLine(tag, m);
  std::string err;
  const auto p = parseOscdumpLine(line, err);
  REQUIRE(p);
  CHECK(*p->tag == tag);
  CHECK(p->message == m);
}

TEST_CASE("oscdump: every line written is sendable by oscsendfile (no spaces in strings, types on every line)",
          "[touch][oscdump]") {
  // oscsendfile splits a line at every space and takes the second token as the types.
  OscMessage m{"/tuio/2Dcur", {OscArg::str("source"), OscArg::str("my tracker@host")}};
  const TimeTag tag = TimeTag(0xeec9e367) << 32;
  const std::string line = formatOscdumpLine(tag, m);
  CHECK(line == "eec9e367.00000000 /tuio/2Dcur ss \"source\" \"my\\x20tracker@host\"");
  const OscMessage empty{"/sticky/x", {}};
  CHECK(formatOscdumpLine(tag, empty) == "eec9e367.00000000 /sticky/x");  // no trailing space
}

namespace {
// Three TUIO frames as oscdump prints bundles a sender stamped "immediately" (or,
// with `timed`, 0.5 s apart): one touch moving right, then all up.
std::string writeCapture(const std::string& path, bool timed) {
  std::ofstream out(path);
  for (int k = 0; k < 3; ++k) {
    static const char* kTimed[] = {"eec9e367.00000000", "eec9e367.80000000", "eec9e368.00000000"};
    const std::string tt = timed ? kTimed[k] : "00000000.00000001";
    if (k < 2) {
      out << tt << " /tuio/2Dcur si \"alive\" 1\n";
      out << tt << " /tuio/2Dcur sifffff \"set\" 1 " << 0.25 + 0.25 * k << " 0.5 0 0 0\n";
    } else {
      out << tt << " /tuio/2Dcur s \"alive\"\n";
    }
    out << tt << " /tuio/2Dcur si \"fseq\" " << k + 1 << "\n";
  }
  return path;
}
}  // namespace

TEST_CASE("replay: a capture stamped \"immediately\" is paced, one TUIO frame per 1/HZ", "[touch][oscdump]") {
  const std::string path = writeCapture("test_immediate.osc", false);
  auto r = replayFile(path, {});
  CHECK(r.paced);
  REQUIRE(r.frames.size() == 3);
  CHECK(r.frames[0].t_s == 0.0);
  CHECK(r.frames[1].t_s == Approx(1.0 / kDefaultPaceHz));
  CHECK(r.frames[2].t_s == Approx(2.0 / kDefaultPaceHz));
  CHECK(r.frames[2].touches.empty());
  r = replayFile(path, {}, 10.0);
  REQUIRE(r.frames.size() == 3);
  CHECK(r.frames[2].t_s == Approx(0.2));
  // A capture with real time tags keeps its own times.
  writeCapture(path, true);
  r = replayFile(path, {});
  CHECK_FALSE(r.paced);
  REQUIRE(r.frames.size() == 3);
  CHECK(r.frames[1].t_s == Approx(0.5));
  CHECK(r.frames[2].t_s == Approx(1.0));
  std::remove(path.c_str());
}

TEST_CASE("oscdump: the text oscdump itself prints is read", "[touch][oscdump]") {
  std::string err;
  auto p = parseOscdumpLine("eec9e367.903137af /tuio/2Dcur sifffff \"set\" 1 0.500000 0.250000 0.000000 0.000000 0.000000", err);
  REQUIRE(p);
  CHECK(p->message.args.size() == 7);
  CHECK(p->message.args[2].d == 0.5);
  p = parseOscdumpLine("00000000.00000000 /tuio/2Dcur si \"alive\" 1", err);
  REQUIRE(p);
  CHECK(*p->tag == 0);
  p = parseOscdumpLine("/x dhT 1.5 12345678901 #T", err);  // no time tag
  REQUIRE(p);
  CHECK_FALSE(p->tag);
  CHECK(p->message.args[1].i == 12345678901LL);
}

TEST_CASE("oscdump: bad lines name what is wrong", "[touch][oscdump]") {
  std::string err;
  CHECK_FALSE(parseOscdumpLine("eec9e367.903137af tuio si \"a\" 1", err));
  CHECK_THAT(err, Catch::Contains("path"));
  CHECK_FALSE(parseOscdumpLine("eec9e367.903137af /a si \"a\"", err));
  CHECK_THAT(err, Catch::Contains("argument 2 (i): missing"));
  CHECK_FALSE(parseOscdumpLine("eec9e367.903137af /a i 1.5", err));
  CHECK_THAT(err, Catch::Contains("argument 1 (i)"));
  CHECK_FALSE(parseOscdumpLine("eec9e367.903137af /a s unquoted", err));
  CHECK_THAT(err, Catch::Contains("quoted"));
  CHECK_FALSE(parseOscdumpLine("eec9e367.903137af /a i 1 2", err));
  CHECK_THAT(err, Catch::Contains("extra"));
  CHECK_FALSE(parseOscdumpLine("eec9e367.903137af /a b 00", err));
  CHECK_THAT(err, Catch::Contains("unsupported"));
  CHECK_FALSE(parseOscdumpLine("eec9e367.903137af /a s \"open", err));
}

TEST_CASE("frames: JSON lines round-trip, with optional fields", "[touch][frames]") {
  TouchFrame f;
  f.t_s = 1.25;
  Touch t;
  t.uid = 3;
  t.id = 17;
  t.source = "ipad@10.0.0.2";
  t.u = 0.1;
  t.v = 0.30000000000000004;
  t.du = -1;
  t.area = 0.002;
  t.width = 0.05;
  f.touches.push_back(t);
  f.tilt_rad = -0.125;
  const TouchFrame g = frameFromJson(frameToJson(f));
  CHECK(g.t_s == f.t_s);
  CHECK(g.sameState(f));
  f.tilt_rad.reset();
  f.touches[0].area.reset();
  const std::string line = frameToJson(f);
  CHECK_THAT(line, Catch::Contains("\"area\":null"));
  CHECK_THAT(line, Catch::Contains("\"tilt\":null"));
  CHECK(frameFromJson(line).sameState(f));
  CHECK_THROWS_AS(frameFromJson("{\"t\": 1}", "f.jsonl", 4), InputError);
}

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  std::ofstream(name) << text;
  return name;
}
}  // namespace

TEST_CASE("track yaml: a valid file loads", "[touch][track][yaml]") {
  const auto path = writeTemp("test_track_ok.yaml",
                              "rate_hz: 30\n"
                              "touches:\n"
                              "  - id: 4\n"
                              "    area: 0.001\n"
                              "    keys:\n"
                              "      - [0.0, 0.5, 0.5]\n"
                              "      - [1.0, 0.75, 0.5]\n"
                              "tilt:\n"
                              "  - [0.0, 0.0]\n"
                              "  - [1.0, 0.3]\n");
  const TrackDef def = loadTrackFile(path);
  CHECK(def.rate_hz == 30);
  REQUIRE(def.touches.size() == 1);
  CHECK(def.touches[0].id == 4);
  CHECK(def.touches[0].keys[1].u == 0.75);
  CHECK(def.tilt.size() == 2);
  std::remove(path.c_str());
}

TEST_CASE("track yaml: errors name the file, line and field", "[touch][track][yaml]") {
  struct Bad { const char* text; int line; const char* field; };
  const Bad cases[] = {
      {"touches:\n  - keys:\n      - [0.0, 1.5, 0.5]\n", 3, "touches[0].keys[0].u"},
      {"touches:\n  - keys:\n      - [0.0, 0.5]\n", 3, "touches[0].keys[0]"},
      {"touches:\n  - keys:\n      - [1.0, 0.5, 0.5]\n      - [0.5, 0.5, 0.5]\n", 4, "touches[0].keys[1].t"},
      {"rate_hz: fast\n", 1, "rate_hz"},
      {"touchez: []\n", 1, "touchez"},
      {"touches:\n  - id: 1\n    kees: []\n", 3, "touches[0].kees"},
      {"touches:\n  - id: 1\n    keys: [[0, 0.5, 0.5]]\n  - id: 1\n    keys: [[0, 0.5, 0.5]]\n", 4, "touches[1].id"},
      {"tilt:\n  - [0.0, 9.0]\n", 2, "tilt[0].pitch"},
      {"touches: [\n", 2, ""},
  };
  for (const Bad& b : cases) {
    const auto path = writeTemp("test_track_bad.yaml", b.text);
    try {
      loadTrackFile(path);
      FAIL("accepted: " << b.text);
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(e.file() == path);
      CHECK(e.line() == b.line);
      CHECK(e.field() == b.field);
    }
    std::remove(path.c_str());
  }
}

TEST_CASE("tracker: arrival times going backwards never make frame time run backwards", "[touch][tuio]") {
  TuioTracker tr;
  auto msg = [](std::vector<OscArg> args) {
    OscMessage m;
    m.path = "/tuio/2Dcur";
    m.args = std::move(args);
    return m;
  };
  const double times[] = {1.0, 0.5, 0.75, 2.0, -3.0, 1.5};  // shuffled, some in the past
  double last_t = -1;
  int n = 0;
  for (double t : times) {
    ++n;
    tr.handle("127.0.0.1:1", t, msg({OscArg::str("alive"), OscArg::i32(1)}));
    tr.handle("127.0.0.1:1", t, msg({OscArg::str("set"), OscArg::i32(1), OscArg::f32(0.1f * n), OscArg::f32(0.5f),
                                      OscArg::f32(0), OscArg::f32(0), OscArg::f32(0)}));
    tr.handle("127.0.0.1:1", t, msg({OscArg::str("fseq"), OscArg::i32(n)}));
    for (const auto& f : tr.takeFrames()) {
      CHECK(f.t_s >= last_t);
      last_t = f.t_s;
    }
  }
  CHECK(last_t == 2.0);  // held at the latest time seen
  REQUIRE(tr.current().touches.size() == 1);
  CHECK(tr.current().touches[0].u == Approx(0.6));  // every frame still applied in order
}
