// Sends the mouse's touches (and the stand-in tilt) as TUIO 1.1 to the live session's
// own receiver over loopback UDP, from a pseudo-sender whose source is "mouse". So
// mouse touches take exactly the path of a real device's: the receiver gives them
// unique uids among every source's, merges them into the same frames, and records
// them in the same oscdump recording (`--record`), and a replay reproduces them.
// Sending a datagram on loopback never blocks on the network.
#pragma once

#include <string>
#include <vector>

#include "live/mouse_touches.h"
#include "touch/tuio/tuio_writer.h"

namespace sticky::live {

class LoopbackSender {
 public:
  // To 127.0.0.1:port (the receiver's bound port). Throws std::runtime_error if
  // the socket cannot be made.
  explicit LoopbackSender(int port, std::string source = "mouse");

  // One bundled 2Dcur frame: source, alive, set per cursor, fseq (incremented).
  void sendFrame(const std::vector<MouseCursor>& cursors);
  // An accelerometer sample (/acxyz) whose pitch is pitch_rad for the receiver's
  // tilt settings (touch::pitchFromAccel with this axis and sign).
  void sendTilt(double pitch_rad, int axis, double sign);

 private:
  touch::tuio::TuioSender to_;
  std::string source_;
  int fseq_ = 0;
};

}  // namespace sticky::live
