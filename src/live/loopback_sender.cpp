#include "live/loopback_sender.h"

namespace sticky::live {

LoopbackSender::LoopbackSender(int port, std::string source) : to_(port), source_(std::move(source)) {}

void LoopbackSender::sendFrame(const std::vector<MouseCursor>& cursors) {
  std::vector<touch::tuio::CursorOut> out;
  out.reserve(cursors.size());
  for (const MouseCursor& c : cursors)
    out.push_back({c.id, static_cast<float>(c.u), static_cast<float>(c.v), static_cast<float>(c.du),
                   static_cast<float>(c.dv), 0.0f});
  to_.sendFrame(source_, ++fseq_, out);
}

void LoopbackSender::sendTilt(double pitch_rad, int axis, double sign) {
  to_.sendAccel(touch::tuio::accelForPitch(pitch_rad, axis, sign));
}

}  // namespace sticky::live
