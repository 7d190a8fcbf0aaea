#include "touch/tuio/replay.h"

#include <algorithm>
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

}  // namespace

void readRecording(const std::string& path,
                   const std::function<bool(double t_s, const OscMessage& m, int line)>& fn, double pace_hz,
                   bool* paced) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open recording");
  const bool pace = !hasRealTimeTags(path) && pace_hz > 0;
  if (paced) *paced = pace;
  std::optional<TimeTag> start;
  double t = 0;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string error;
    auto parsed = parseOscdumpLine(line, error);
    if (!parsed) throw InputError(path, lineno, error.substr(0, error.find(':')), error);
    const bool timed = parsed->tag && *parsed->tag > kImmediate;
    if (parsed->message.path == "/sticky/start") {
      if (timed) start = *parsed->tag, t = 0;
      continue;
    }
    if (timed) {
      if (!start) start = *parsed->tag;
      t = std::max(t, timeTagDiff(*parsed->tag, *start));
    }
    if (!fn(t, parsed->message, lineno)) return;
    if (pace && isFseq(parsed->message)) t += 1.0 / pace_hz;
  }
}

ReplayResult replayFile(const std::string& path, const TuioSettings& settings, double pace_hz) {
  TuioTracker tracker(settings);
  ReplayResult out;
  std::string sender = "replay";
  double t_last = 0;
  bool ended = false;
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
    tracker.handle(sender, t, m);
    return true;
  }, pace_hz, &out.paced);
  out.end_s = ended ? t_last : t_last + settings.touch_timeout_s;
  if (!ended) tracker.expire(out.end_s);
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
