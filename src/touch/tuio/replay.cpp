#include "touch/tuio/replay.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

#include "touch/input_error.h"
#include "touch/tuio/oscdump_format.h"

namespace sticky::touch::tuio {

namespace {

// Whether any message but /sticky/start carries a real time tag (a cheap first pass:
// the tag is the line's first token).
bool hasRealTimeTags(const std::string& path) {
  std::ifstream in(path);
  std::string line, error;
  while (std::getline(in, line)) {
    if (line.find("/sticky/start") != std::string::npos) continue;
    const auto p = parseOscdumpLine(line, error);
    if (p && p->tag && *p->tag > kImmediate) return true;
  }
  return false;
}

bool isFseq(const OscMessage& m) {
  return m.path.rfind("/tuio/", 0) == 0 && !m.args.empty() && m.args[0].isString() && m.args[0].s == "fseq";
}

// Reads one line (without its '\n') of at most max bytes; false at the end of the
// file. `terminated` tells whether a '\n' ended it; `too_long` whether it was cut.
bool readLine(std::streambuf& in, std::string& line, bool& terminated, bool& too_long) {
  line.clear();
  terminated = too_long = false;
  for (;;) {
    const int c = in.sbumpc();
    if (c == std::char_traits<char>::eof()) return !line.empty();
    if (c == '\n') return terminated = true;
    if (line.size() >= kMaxRecordingLine) {
      too_long = true;
      continue;  // skip the rest of the line
    }
    line += static_cast<char>(c);
  }
}

}  // namespace

void readRecording(const std::string& path,
                   const std::function<bool(double t_s, const OscMessage& m, int line)>& fn,
                   RecordingNotes* notes, double pace_hz, bool* paced) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open recording");
  const bool pace = !hasRealTimeTags(path) && pace_hz > 0;
  if (paced) *paced = pace;
  std::optional<TimeTag> start;
  double t = 0;
  std::string line;
  int lineno = 0;
  bool terminated = false, too_long = false;
  while (readLine(*in.rdbuf(), line, terminated, too_long)) {
    ++lineno;
    if (too_long)
      throw InputError(path, lineno, "", "line longer than " + std::to_string(kMaxRecordingLine) + " bytes");
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string error;
    auto parsed = parseOscdumpLine(line, error);
    if (!parsed) {
      if (!terminated) {  // the last line, cut short: replay what came before it
        if (notes)
          notes->warnings.push_back(path + ":" + std::to_string(lineno) +
                                    ": incomplete last line skipped (" + error + ")");
        return;
      }
      // error is "field: what"; the field goes in its own place.
      const auto colon = error.find(": ");
      if (colon == std::string::npos) throw InputError(path, lineno, "line", error);
      throw InputError(path, lineno, error.substr(0, colon), error.substr(colon + 2));
    }
    const bool timed = parsed->tag && *parsed->tag > kImmediate;
    if (parsed->message.path == "/sticky/start") {
      if (timed) start = *parsed->tag, t = 0;
      continue;
    }
    if (timed) {
      if (!start) start = *parsed->tag;
      const double tt = timeTagDiff(*parsed->tag, *start);
      if (tt > t && notes) notes->last_time_line = lineno;
      t = std::max(t, tt);
    }
    if (!fn(t, parsed->message, lineno)) return;
    if (pace && isFseq(parsed->message)) t += 1.0 / pace_hz;
  }
}

OscMessage settingsMarker(const TuioSettings& s) {
  OscMessage m;
  m.path = "/sticky/settings";
  auto add = [&](const char* name, OscArg v) {
    m.args.push_back(OscArg::str(name));
    m.args.push_back(v);
  };
  auto dbl = [](double x) {
    OscArg a;
    a.type = 'd';
    a.d = x;
    return a;
  };
  add("touch_timeout_s", dbl(s.touch_timeout_s));
  add("flip_u", OscArg::i32(s.flip_u));
  add("flip_v", OscArg::i32(s.flip_v));
  add("swap_uv", OscArg::i32(s.swap_uv));
  add("tilt_axis", OscArg::i32(s.tilt.axis));
  add("tilt_sign", dbl(s.tilt.sign));
  add("tilt_alpha", dbl(s.tilt.alpha));
  return m;
}

std::optional<TuioSettings> recordedSettings(const std::string& path, const TuioSettings& base) {
  std::optional<TuioSettings> out;
  readRecording(path, [&](double, const OscMessage& m, int lineno) {
    if (m.path != "/sticky/settings") return m.path.rfind("/sticky/", 0) == 0;  // markers lead
    TuioSettings s = base;
    if (m.args.size() % 2) throw InputError(path, lineno, "/sticky/settings", "expected name, value pairs");
    for (size_t k = 0; k < m.args.size(); k += 2) {
      const OscArg& name = m.args[k];
      const OscArg& v = m.args[k + 1];
      const std::string field = "/sticky/settings." + (name.isString() ? name.s : std::string("?"));
      if (!name.isString() || !v.isNumber() || !std::isfinite(v.number()))
        throw InputError(path, lineno, field, "expected a name and a finite number");
      const double x = v.number();
      auto range = [&](double lo, double hi) {
        if (x < lo || x > hi)
          throw InputError(path, lineno, field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      };
      if (name.s == "touch_timeout_s") range(0, 3600), s.touch_timeout_s = x;
      else if (name.s == "flip_u") range(0, 1), s.flip_u = x != 0;
      else if (name.s == "flip_v") range(0, 1), s.flip_v = x != 0;
      else if (name.s == "swap_uv") range(0, 1), s.swap_uv = x != 0;
      else if (name.s == "tilt_axis") range(0, 2), s.tilt.axis = static_cast<int>(x);
      else if (name.s == "tilt_sign") range(-1, 1), s.tilt.sign = x < 0 ? -1.0 : 1.0;
      else if (name.s == "tilt_alpha") range(1e-6, 1), s.tilt.alpha = x;
    }
    out = s;
    return false;
  });
  return out;
}

ReplayResult replayFile(const std::string& path, const TuioSettings& settings, double pace_hz) {
  TuioTracker tracker(settings);
  ReplayResult out;
  std::string sender = "replay";
  double t_last = 0;
  bool ended = false;
  RecordingNotes notes;
  readRecording(path, [&](double t, const OscMessage& m, int lineno) {
    t_last = t;
    if (m.path == "/sticky/sender") {
      if (m.args.size() != 1 || !m.args[0].isString())
        throw InputError(path, lineno, "argument 1 (s)", "/sticky/sender needs one string");
      sender = m.args[0].s;
      return true;
    }
    if (m.path == "/sticky/end") {
      tracker.expire(t);
      ended = true;
      return false;
    }
    if (m.path.rfind("/sticky/", 0) == 0) return true;  // other markers (keys, settings)
    tracker.handle(sender, t, m);
    return true;
  }, &notes, pace_hz, &out.paced);
  out.end_s = ended ? t_last : t_last + settings.touch_timeout_s;
  if (!ended) tracker.expire(out.end_s);
  out.end_line = notes.last_time_line;
  out.warnings = notes.warnings;
  out.frames = tracker.takeFrames();
  out.stats = tracker.stats();
  return out;
}

std::vector<TouchFrame> ReplaySource::take(double t_s) {
  std::vector<TouchFrame> out;
  while (next_ < r_.frames.size() && r_.frames[next_].t_s <= t_s) out.push_back(r_.frames[next_++]);
  return out;
}

}  // namespace sticky::touch::tuio
