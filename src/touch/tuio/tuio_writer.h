// The sending side of TUIO 1.1, beside its reader (tuio_tracker.h): one 2Dcur frame as a
// bundle, an accelerometer sample, and a UDP sender for them. The live window's mouse
// sender, the touch bench and the tests all send through it, so what they send is what
// an iPad tracker sends and what the receiver reads.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace sticky::touch::tuio {

// One cursor of a 2Dcur `set` message: session id, position (pad units, 0..1, v down),
// velocity (pad units/s) and motion acceleration, as TUIO 1.1 orders them.
struct CursorOut {
  std::int32_t id = 0;
  float x = 0, y = 0;
  float vx = 0, vy = 0;
  float accel = 0;
};

// One 2Dcur frame as an OSC bundle with an immediate time tag, the packet bytes: a
// `source` message (left out when source is empty), `alive` with every id in order,
// one `set` per cursor, then `fseq`. Encoded by liblo.
std::vector<std::uint8_t> encodeCursorFrame(const std::string& source, std::int32_t fseq,
                                            const std::vector<CursorOut>& cursors);

// The accelerometer sample (`/acxyz`, three floats) whose pitch, read with
// pitchFromAccel(axis, sign) (tilt.h), is pitch_rad: a gravity of 1 split between the
// axis (sign * sin) and the axis two after it (cos).
std::array<float, 3> accelForPitch(double pitch_rad, int axis, double sign);
std::vector<std::uint8_t> encodeAccel(const std::array<float, 3>& a);

// Sends packets as UDP datagrams to host:port (IPv4 dotted address). A datagram on
// loopback never blocks on the network. Throws std::runtime_error when the socket
// cannot be made or the address is not IPv4.
class TuioSender {
 public:
  explicit TuioSender(int port, const std::string& host = "127.0.0.1");
  ~TuioSender();
  TuioSender(const TuioSender&) = delete;
  TuioSender& operator=(const TuioSender&) = delete;

  void sendBytes(const std::vector<std::uint8_t>& packet);
  void sendFrame(const std::string& source, std::int32_t fseq, const std::vector<CursorOut>& cursors) {
    sendBytes(encodeCursorFrame(source, fseq, cursors));
  }
  void sendAccel(const std::array<float, 3>& a) { sendBytes(encodeAccel(a)); }
  std::uint64_t sent() const { return sent_; }  // datagrams handed to the kernel

 private:
  int fd_ = -1;
  alignas(8) std::array<std::uint8_t, 16> to_{};  // a sockaddr_in (kept out of this header)
  std::uint64_t sent_ = 0;
};

}  // namespace sticky::touch::tuio
