#include "live/key_log.h"

#include "touch/input_error.h"
#include "touch/tuio/replay.h"

namespace sticky::live {

using namespace touch::tuio;

std::vector<KeyEvent> readKeyEvents(const std::string& path) {
  std::vector<KeyEvent> out;
  // The same session clock as replayFile: key events line up with the replayed frames.
  readRecording(path, [&](double t, const OscMessage& m, int lineno) {
    if (m.path == "/sticky/end") return false;
    if (m.path != "/sticky/key") return true;
    if (m.args.size() != 2 || !m.args[0].isString() || m.args[1].type != 'i')
      throw sticky::InputError(path, lineno, "types", "/sticky/key needs a string and an int32");
    KeyEvent e;
    e.t_s = t;
    e.action = m.args[0].s;
    e.down = m.args[1].i != 0;
    out.push_back(e);
    return true;
  });
  return out;
}

}  // namespace sticky::live
