#include "touch/tuio/tuio_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sticky::touch::tuio {

TuioReceiver::TuioReceiver(const ReceiverSettings& settings)
    : settings_(settings), tracker_(settings.tuio) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(settings.port));
  if (settings.port < 0 || settings.port > 65535)
    throw std::runtime_error("port " + std::to_string(settings.port) + " is not in 0..65535");
  if (inet_pton(AF_INET, settings.bind_address.c_str(), &addr.sin_addr) != 1)
    throw std::runtime_error("bind address '" + settings.bind_address + "' is not an IPv4 address");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const std::string err = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot listen on " + settings.bind_address + ":" +
                             std::to_string(settings.port) + ": " + err);
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  int rcvbuf = 1 << 20;  // bursts of 10k touches/s must not overflow the kernel queue
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  int one = 1;  // each packet carries the count of packets the kernel dropped so far
  ::setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &one, sizeof one);

  start_ = std::chrono::steady_clock::now();
  start_tag_ = timeTagNow();
  if (!settings.record_path.empty()) {
    try {
      recorder_ = std::make_unique<Recorder>(settings.record_path, start_tag_, settings.tuio,
                                             settings.max_record_bytes);
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
  thread_ = std::thread([this] { run(); });
}

TuioReceiver::~TuioReceiver() { stop(); }

double TuioReceiver::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void TuioReceiver::stop() {
  if (thread_.joinable()) {
    stop_ = true;
    thread_.join();
  }
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
    std::lock_guard<std::mutex> lock(mutex_);
    const TimeTag end = timeTagAdd(start_tag_, now());
    tracker_.expire(timeTagDiff(end, start_tag_));
    for (TouchFrame& f : tracker_.takeFrames()) frames_.push_back(std::move(f));
    if (recorder_) recorder_->close(end);
  }
}

bool TuioReceiver::allowed(const std::string& ip) const {
  return settings_.allow.empty() ||
         std::find(settings_.allow.begin(), settings_.allow.end(), ip) != settings_.allow.end();
}

void TuioReceiver::run() {
  std::vector<std::uint8_t> buf(settings_.max_packet_bytes + 1);
  pollfd pfd{fd_, POLLIN, 0};
  while (!stop_) {
    const int ready = ::poll(&pfd, 1, 10);
    if (ready > 0 && (pfd.revents & POLLIN)) {
      sockaddr_in from{};
      iovec iov{buf.data(), buf.size()};
      alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
      msghdr msg{};
      msg.msg_name = &from;
      msg.msg_namelen = sizeof from;
      msg.msg_iov = &iov;
      msg.msg_iovlen = 1;
      msg.msg_control = control;
      msg.msg_controllen = sizeof control;
      const ssize_t n = ::recvmsg(fd_, &msg, MSG_TRUNC);
      if (n >= 0) {
        long long kernel_drops = -1;  // absent until the kernel has dropped something
        for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c))
          if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
            std::uint32_t v = 0;
            std::memcpy(&v, CMSG_DATA(c), sizeof v);
            kernel_drops = v;
          }
        char ip[INET_ADDRSTRLEN] = "?";
        inet_ntop(AF_INET, &from.sin_addr, ip, sizeof ip);
        const std::string sender = std::string(ip) + ":" + std::to_string(ntohs(from.sin_port));
        const std::size_t wire = static_cast<std::size_t>(n);
        onPacket(buf.data(), std::min(wire, buf.size()), wire, ip, sender, kernel_drops);
      }
    }
    // Timeouts and the recording's flush run even when nothing arrives.
    std::lock_guard<std::mutex> lock(mutex_);
    const TimeTag tag = timeTagAdd(start_tag_, now());
    tracker_.expire(timeTagDiff(tag, start_tag_));
    for (TouchFrame& f : tracker_.takeFrames()) frames_.push_back(std::move(f));
    if (recorder_) recorder_->tick(tag);
  }
}

void TuioReceiver::onPacket(const std::uint8_t* data, std::size_t n, std::size_t wire_n,
                            const std::string& sender_ip, const std::string& sender,
                            long long kernel_drops) {
  // Time is taken once per packet: a bundle's messages share it.
  const TimeTag tag = timeTagAdd(start_tag_, now());
  const double t = timeTagDiff(tag, start_tag_);
  std::lock_guard<std::mutex> lock(mutex_);
  TuioStats& st = tracker_.stats();
  ++st.packets;
  if (kernel_drops >= 0) st.dropped_kernel = static_cast<std::uint64_t>(kernel_drops);
  if (!allowed(sender_ip)) {
    ++st.dropped_sender;
    return;
  }
  if (wire_n > settings_.max_packet_bytes) {
    ++st.dropped_oversized;
    return;
  }
  std::vector<OscMessage> msgs;
  switch (decodePacket(data, n, msgs)) {
    case DecodeStatus::malformed: ++st.dropped_malformed; return;
    case DecodeStatus::unsupported: ++st.dropped_unsupported; return;
    case DecodeStatus::ok: break;
  }
  for (const OscMessage& m : msgs) {
    if (m.path.rfind("/sticky/", 0) == 0) {  // our markers are never taken from the network
      ++st.dropped_unknown;
      continue;
    }
    if (recorder_) recorder_->write(tag, sender, m);
    tracker_.handle(sender, t, m);
  }
  for (TouchFrame& f : tracker_.takeFrames()) frames_.push_back(std::move(f));
}

std::vector<TouchFrame> TuioReceiver::take(double) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TouchFrame> out;
  out.swap(frames_);
  return out;
}

void TuioReceiver::recordMarker(const OscMessage& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (recorder_) recorder_->writeMarker(timeTagAdd(start_tag_, now()), m);
}

std::string TuioReceiver::recordingError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return recorder_ ? recorder_->error() : std::string();
}

std::uint64_t TuioReceiver::recordingDropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return recorder_ ? recorder_->messagesDropped() : 0;
}

TuioStats TuioReceiver::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tracker_.stats();
}

}  // namespace sticky::touch::tuio
