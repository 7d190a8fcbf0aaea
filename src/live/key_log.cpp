#include "live/key_log.h"

#include <algorithm>
#include <fstream>
#include <optional>

#include "touch/input_error.h"
#include "touch/tuio/oscdump_format.h"

namespace sticky::live {

using namespace touch::tuio;

std::vector<KeyEvent> readKeyEvents(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw sticky::InputError(path, 0, "", "cannot open recording");
  std::vector<KeyEvent> out;
  std::optional<TimeTag> start;
  double t = 0;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string error;
    auto parsed = parseOscdumpLine(line, error);
    if (!parsed) throw sticky::InputError(path, lineno, error.substr(0, error.find(':')), error);
    const OscMessage& m = parsed->message;
    // Times exactly as replayFile takes them.
    if (parsed->tag && *parsed->tag > kImmediate) {
      if (!start) start = *parsed->tag;
      t = std::max(t, timeTagDiff(*parsed->tag, *start));
    }
    if (m.path == "/sticky/start") {
      if (parsed->tag && *parsed->tag > kImmediate) start = *parsed->tag, t = 0;
      continue;
    }
    if (m.path == "/sticky/end") break;
    if (m.path != "/sticky/key") continue;
    if (m.args.size() != 2 || !m.args[0].isString() || m.args[1].type != 'i')
      throw sticky::InputError(path, lineno, "types", "/sticky/key needs a string and an int32");
    KeyEvent e;
    e.t_s = t;
    e.action = m.args[0].s;
    e.down = m.args[1].i != 0;
    out.push_back(e);
  }
  return out;
}

}  // namespace sticky::live
