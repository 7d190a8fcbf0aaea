#include "touch/tuio/tuio_writer.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <lo/lo.h>

namespace sticky::touch::tuio {

namespace {

std::vector<std::uint8_t> bytesOf(void* data, size_t len) {
  std::vector<std::uint8_t> out(static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + len);
  std::free(data);
  return out;
}

}  // namespace

std::vector<std::uint8_t> encodeCursorFrame(const std::string& source, std::int32_t fseq,
                                            const std::vector<CursorOut>& cursors) {
  const lo_timetag immediate{0U, 1U};  // LO_TT_IMMEDIATE, whose C compound literal clang refuses in C++
  lo_bundle b = lo_bundle_new(immediate);
  if (!source.empty()) {
    lo_message m = lo_message_new();
    lo_message_add(m, "ss", "source", source.c_str());
    lo_bundle_add_message(b, "/tuio/2Dcur", m);
  }
  lo_message alive = lo_message_new();
  lo_message_add_string(alive, "alive");
  for (const CursorOut& c : cursors) lo_message_add_int32(alive, c.id);
  lo_bundle_add_message(b, "/tuio/2Dcur", alive);
  for (const CursorOut& c : cursors) {
    lo_message m = lo_message_new();
    lo_message_add(m, "sifffff", "set", c.id, c.x, c.y, c.vx, c.vy, c.accel);
    lo_bundle_add_message(b, "/tuio/2Dcur", m);
  }
  lo_message f = lo_message_new();
  lo_message_add(f, "si", "fseq", fseq);
  lo_bundle_add_message(b, "/tuio/2Dcur", f);
  size_t len = 0;
  void* data = lo_bundle_serialise(b, nullptr, &len);
  lo_bundle_free_recursive(b);
  return bytesOf(data, len);
}

std::array<float, 3> accelForPitch(double pitch_rad, int axis, double sign) {
  std::array<float, 3> a{0, 0, 0};
  const size_t i = axis < 0 || axis > 2 ? 1 : static_cast<size_t>(axis);
  a[i] = static_cast<float>(sign * std::sin(pitch_rad));
  a[(i + 2) % 3] = static_cast<float>(std::cos(pitch_rad));
  return a;
}

std::vector<std::uint8_t> encodeAccel(const std::array<float, 3>& a) {
  lo_message m = lo_message_new();
  lo_message_add(m, "fff", a[0], a[1], a[2]);
  size_t len = 0;
  void* data = lo_message_serialise(m, "/acxyz", nullptr, &len);
  lo_message_free(m);
  return bytesOf(data, len);
}

TuioSender::TuioSender(int port, const std::string& host) {
  static_assert(sizeof(sockaddr_in) <= sizeof(to_), "sockaddr_in fits");
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  if (port <= 0 || port > 65535 || inet_pton(AF_INET, host.c_str(), &to.sin_addr) != 1)
    throw std::runtime_error("TUIO sender: not an IPv4 address and port: " + host + ":" + std::to_string(port));
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw std::runtime_error("TUIO sender: cannot make a UDP socket");
  std::memcpy(to_.data(), &to, sizeof to);
}

TuioSender::~TuioSender() {
  if (fd_ >= 0) ::close(fd_);
}

void TuioSender::sendBytes(const std::vector<std::uint8_t>& packet) {
  const ssize_t n = ::sendto(fd_, packet.data(), packet.size(), 0, reinterpret_cast<const sockaddr*>(to_.data()),
                             sizeof(sockaddr_in));
  if (n == static_cast<ssize_t>(packet.size())) ++sent_;
}

}  // namespace sticky::touch::tuio
