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
#include "touch/tuio/tuio_writer.h"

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

// Sends TUIO as a real tracker would: frames encoded by the project's writer
// (touch/tuio/tuio_writer.h, liblo's encoding), other messages encoded by liblo, all
// from one UDP socket (one sender address).
struct TestSender {
  explicit TestSender(int port, std::string source = "test@127.0.0.1") : to(port), src(std::move(source)) {}

  using Cur = touch::tuio::CursorOut;

  // One bundled 2Dcur frame: source (unless with_source is false), alive, set..., fseq.
  void frame(int fseq, const std::vector<Cur>& curs, bool with_source = true) {
    to.sendFrame(with_source ? src : std::string(), fseq, curs);
  }
  // One message on its own (not bundled). Types as liblo's lo_message_add.
  template <typename... A>
  void message(const char* path, const char* types, A... args) {
    lo_message m = lo_message_new();
    lo_message_add(m, types, args...);
    size_t len = 0;
    void* data = lo_message_serialise(m, path, nullptr, &len);
    to.sendBytes(std::vector<std::uint8_t>(static_cast<std::uint8_t*>(data), static_cast<std::uint8_t*>(data) + len));
    free(data);
    lo_message_free(m);
  }
  touch::tuio::TuioSender to;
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
