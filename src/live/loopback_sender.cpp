#include "live/loopback_sender.h"

#include <cmath>
#include <stdexcept>

#include <lo/lo.h>

namespace sticky::live {

LoopbackSender::LoopbackSender(int port, std::string source) : source_(std::move(source)) {
  to_ = lo_address_new("127.0.0.1", std::to_string(port).c_str());
  if (!to_) throw std::runtime_error("cannot address the TUIO receiver on 127.0.0.1:" + std::to_string(port));
}

LoopbackSender::~LoopbackSender() { lo_address_free(static_cast<lo_address>(to_)); }

void LoopbackSender::sendFrame(const std::vector<MouseCursor>& cursors) {
  lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
  lo_message src = lo_message_new();
  lo_message_add(src, "ss", "source", source_.c_str());
  lo_bundle_add_message(b, "/tuio/2Dcur", src);
  lo_message alive = lo_message_new();
  lo_message_add_string(alive, "alive");
  for (const MouseCursor& c : cursors) lo_message_add_int32(alive, c.id);
  lo_bundle_add_message(b, "/tuio/2Dcur", alive);
  for (const MouseCursor& c : cursors) {
    lo_message m = lo_message_new();
    lo_message_add(m, "sifffff", "set", c.id, static_cast<float>(c.u), static_cast<float>(c.v),
                   static_cast<float>(c.du), static_cast<float>(c.dv), 0.0f);
    lo_bundle_add_message(b, "/tuio/2Dcur", m);
  }
  lo_message f = lo_message_new();
  lo_message_add(f, "si", "fseq", ++fseq_);
  lo_bundle_add_message(b, "/tuio/2Dcur", f);
  lo_send_bundle(static_cast<lo_address>(to_), b);
  lo_bundle_free_recursive(b);
}

void LoopbackSender::sendTilt(double pitch_rad, int axis, double sign) {
  // pitchFromAccel = atan2(sign·a[axis], |other two|) = pitch_rad.
  float a[3] = {0, 0, 0};
  const int i = axis < 0 || axis > 2 ? 1 : axis;
  a[i] = static_cast<float>(sign * std::sin(pitch_rad));
  a[(i + 2) % 3] = static_cast<float>(std::cos(pitch_rad));
  lo_send(static_cast<lo_address>(to_), "/acxyz", "fff", a[0], a[1], a[2]);
}

}  // namespace sticky::live
