// Hot-keys in a recording: a live window writes each hot-key action it applies as a
// /sticky/key s ACTION i DOWN marker into the recording (TuioReceiver::recordMarker;
// never taken from the network, so a packet cannot inject one); a replay reads them
// back with the same times as the touch frames (from /sticky/start, as
// touch::tuio::replayFile does).
#pragma once

#include <string>
#include <vector>

namespace sticky::live {

struct KeyEvent {
  double t_s = 0;      // seconds from the session's start
  std::string action;  // Session action name (session/session.h)
  bool down = true;
};

// The /sticky/key markers of an oscdump recording, in order. Throws sticky::InputError
// (file, line, field) on a malformed line or marker.
std::vector<KeyEvent> readKeyEvents(const std::string& path);

}  // namespace sticky::live
