// Helpers for TUIO tests over real UDP on loopback: a receiver on a free port, a
// liblo sender, a raw-bytes sender bound to any loopback address, and waiting
// for the receiver to have handled what was sent.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <lo/lo.h>

#include "touch/tuio/tuio_receiver.h"

namespace sticky::test {

using touch::TouchFrame;
using touch::tuio::ReceiverSettings;
using touch::tuio::TuioReceiver;

// A receiver on 127.0.0.1 and a free port, with frames collected as they come.
struct LoopbackRx {
  explicit LoopbackRx(ReceiverSettings s = {}) : rx(withFreePort(s)) {}
  static ReceiverSettings withFreePort(ReceiverSettings s) {
    s.port = 0;
    return s;
  }
  // Waits until the receiver has seen `packets` packets (or 2 s pass), then one
  // more poll tick, and collects the frames.
  void waitPackets(std::uint64_t packets) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (rx.stats().packets < packets && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    collect();
  }
  void collect() {
    for (auto& f : rx.take(0)) frames.push_back(std::move(f));
  }
  const TouchFrame& last() const {
    if (frames.empty()) throw std::runtime_error("no frames");
    return frames.back();
  }
  TuioReceiver rx;
  std::vector<TouchFrame> frames;
};

// Sends TUIO through liblo's sender API, as a real tracker would.
struct TuioSender {
  explicit TuioSender(int port, std::string source = "test@127.0.0.1")
      : to(lo_address_new("127.0.0.1", std::to_string(port).c_str())), src(std::move(source)) {}
  ~TuioSender() { lo_address_free(to); }
  TuioSender(const TuioSender&) = delete;
  TuioSender& operator=(const TuioSender&) = delete;

  struct Cur { int id; float x, y, X = 0, Y = 0; };

  // One bundled 2Dcur frame: source, alive, set..., fseq.
  void frame(int fseq, const std::vector<Cur>& curs, bool with_source = true) {
    lo_bundle b = lo_bundle_new(LO_TT_IMMEDIATE);
    if (with_source) {
      lo_message m = lo_message_new();
      lo_message_add(m, "ss", "source", src.c_str());
      lo_bundle_add_message(b, "/tuio/2Dcur", m);
    }
    lo_message alive = lo_message_new();
    lo_message_add_string(alive, "alive");
    for (const Cur& c : curs) lo_message_add_int32(alive, c.id);
    lo_bundle_add_message(b, "/tuio/2Dcur", alive);
    for (const Cur& c : curs) {
      lo_message m = lo_message_new();
      lo_message_add(m, "sifffff", "set", c.id, c.x, c.y, c.X, c.Y, 0.0f);
      lo_bundle_add_message(b, "/tuio/2Dcur", m);
    }
    lo_message f = lo_message_new();
    lo_message_add(f, "si", "fseq", fseq);
    lo_bundle_add_message(b, "/tuio/2Dcur", f);
    lo_send_bundle(to, b);
    lo_bundle_free_recursive(b);
  }
  // One message on its own (not bundled). Types as liblo's lo_send.
  template <typename... A>
  void message(const char* path, const char* types, A... args) {
    lo_send(to, path, types, args...);
  }
  lo_address to;
  std::string src;
};

// Sends raw bytes from a UDP socket bound to `from_ip` (any 127.x.y.z works on Linux).
inline void sendRaw(int port, const std::vector<std::uint8_t>& bytes, const char* from_ip = "127.0.0.1") {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in from{};
  from.sin_family = AF_INET;
  inet_pton(AF_INET, from_ip, &from.sin_addr);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0) {
    ::close(fd);
    throw std::runtime_error(std::string("cannot bind to ") + from_ip);
  }
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
  ::close(fd);
}

// Serialises a liblo message (types and args as lo_message_add).
inline std::vector<std::uint8_t> oscBytes(const char* path, lo_message m) {
  size_t len = 0;
  void* data = lo_message_serialise(m, path, nullptr, &len);
  std::vector<std::uint8_t> out(static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + len);
  free(data);
  lo_message_free(m);
  return out;
}

}  // namespace sticky::test
