// Fuzzes recordings with newlines and control bytes in them: (1) the input as a
// whole recording file replays or fails with a sticky::InputError naming a line;
// (2) the input as an OSC string argument formats to one line that parses back to
// the same message, however many newlines it holds.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "touch/input_error.h"
#include "touch/tuio/oscdump_format.h"
#include "touch/tuio/replay.h"

using namespace sticky::touch::tuio;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  static const std::string path = "/tmp/sticky_fuzz_recording_" + std::to_string(getpid()) + ".osc";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
      const ReplayResult r = replayFile(path, {});
      for (const auto& frame : r.frames)
        if (!(frame.t_s >= 0)) std::abort();
    } catch (const sticky::InputError& e) {
      if (e.line() < 0) std::abort();
    }
  }
  // An OSC string cannot hold NUL: cut there, as the wire format does.
  OscMessage m;
  m.path = "/tuio/2Dcur";
  m.args = {OscArg::str("source"), OscArg::str(bytes.substr(0, bytes.find('\0')))};
  const std::string line = formatOscdumpLine(0x0000000100000000ull, m);
  if (line.find('\n') != std::string::npos || line.find('\r') != std::string::npos) std::abort();
  std::string err;
  const auto back = parseOscdumpLine(line, err);
  if (!back || !(back->message == m)) std::abort();
  return 0;
}
