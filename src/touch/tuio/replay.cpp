#include "touch/tuio/replay.h"

#include <fstream>

#include "touch/input_error.h"
#include "touch/tuio/oscdump_format.h"

namespace sticky::touch::tuio {

ReplayResult replayFile(const std::string& path, const TuioSettings& settings) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open recording");
  TuioTracker tracker(settings);
  ReplayResult out;
  std::optional<TimeTag> start;
  std::string sender = "replay";
  double t = 0;
  bool ended = false;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string error;
    auto parsed = parseOscdumpLine(line, error);
    if (!parsed) throw InputError(path, lineno, error.substr(0, error.find(':')), error);
    const OscMessage& m = parsed->message;
    if (parsed->tag && *parsed->tag > kImmediate) {
      if (!start) start = *parsed->tag;
      t = std::max(t, timeTagDiff(*parsed->tag, *start));
    }
    if (m.path == "/sticky/start") {
      if (parsed->tag && *parsed->tag > kImmediate) start = *parsed->tag, t = 0;
      continue;
    }
    if (m.path == "/sticky/sender") {
      if (m.args.size() != 1 || !m.args[0].isString())
        throw InputError(path, lineno, "argument 1 (s)", "/sticky/sender needs one string");
      sender = m.args[0].s;
      continue;
    }
    if (m.path == "/sticky/end") {
      tracker.expire(t);
      ended = true;
      break;
    }
    tracker.handle(sender, t, m);
  }
  out.end_s = ended ? t : t + settings.touch_timeout_s;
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
