#include "touch/tuio/osc.h"

#include <cstring>
#include <memory>

#include <lo/lo.h>

namespace sticky::touch::tuio {

std::string OscMessage::types() const {
  std::string t;
  t.reserve(args.size());
  for (const OscArg& a : args) t += a.type;
  return t;
}

namespace {

constexpr int kMaxBundleDepth = 8;

template <typename T>
T read(const void* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

std::uint32_t readBE32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

}  // namespace

bool isOscAddress(const std::string& path) {
  if (path.empty() || path[0] != '/') return false;
  for (char c : path)
    if (static_cast<unsigned char>(c) < 0x21 || static_cast<unsigned char>(c) > 0x7e) return false;
  return true;
}

namespace {

// One message: path via lo_get_path, arguments via lo_message_deserialise, which
// validates the whole message (it needs a mutable buffer, so the bytes are copied).
DecodeStatus decodeMessage(const std::uint8_t* data, std::size_t size, std::vector<OscMessage>& out) {
  if (size < 4 || size % 4 != 0 || data[0] != '/') return DecodeStatus::malformed;
  std::vector<std::uint8_t> buf(data, data + size);
  int result = 0;
  lo_message raw = lo_message_deserialise(buf.data(), buf.size(), &result);
  if (!raw || result != 0) {
    if (raw) lo_message_free(raw);
    return DecodeStatus::malformed;
  }
  std::unique_ptr<std::remove_pointer_t<lo_message>, void (*)(lo_message)> m(raw, lo_message_free);
  // The path is the NUL-terminated string at the start; deserialise has checked it.
  const char* path = reinterpret_cast<const char*>(buf.data());
  OscMessage msg;
  msg.path.assign(path, strnlen(path, buf.size()));
  if (!isOscAddress(msg.path)) return DecodeStatus::malformed;
  const char* types = lo_message_get_types(m.get());
  const int argc = lo_message_get_argc(m.get());
  lo_arg** argv = lo_message_get_argv(m.get());
  msg.args.reserve(static_cast<size_t>(argc));
  for (int k = 0; k < argc; ++k) {
    OscArg a;
    a.type = types[k];
    switch (types[k]) {
      // lo_arg is an 8-byte-aligned union but arguments sit at 4-byte offsets in
      // the message: read them by memcpy, never through the union's members.
      case 'i': a.i = read<std::int32_t>(argv[k]); break;
      case 'h': a.i = read<std::int64_t>(argv[k]); break;
      case 'c': a.i = static_cast<unsigned char>(read<char>(argv[k])); break;
      case 'f': a.d = read<float>(argv[k]); break;
      case 'd': a.d = read<double>(argv[k]); break;
      case 's':
      case 'S': a.s = reinterpret_cast<const char*>(argv[k]); break;
      case 'T':
      case 'F':
      case 'N':
      case 'I': break;
      default: return DecodeStatus::unsupported;
    }
    msg.args.push_back(std::move(a));
  }
  out.push_back(std::move(msg));
  return DecodeStatus::ok;
}

DecodeStatus decodeElement(const std::uint8_t* data, std::size_t size, int depth,
                           std::vector<OscMessage>& out) {
  static const char kBundle[8] = {'#', 'b', 'u', 'n', 'd', 'l', 'e', '\0'};
  if (size >= 8 && std::memcmp(data, kBundle, 8) == 0) {
    if (depth >= kMaxBundleDepth || size < 16) return DecodeStatus::malformed;
    std::size_t pos = 16;  // "#bundle\0" and the 8-byte time tag
    while (pos < size) {
      if (size - pos < 4) return DecodeStatus::malformed;
      const std::uint32_t n = readBE32(data + pos);
      pos += 4;
      if (n == 0 || n % 4 != 0 || n > size - pos) return DecodeStatus::malformed;
      const DecodeStatus s = decodeElement(data + pos, n, depth + 1, out);
      if (s != DecodeStatus::ok) return s;
      pos += n;
    }
    return DecodeStatus::ok;
  }
  return decodeMessage(data, size, out);
}

}  // namespace

DecodeStatus decodePacket(const std::uint8_t* data, std::size_t size, std::vector<OscMessage>& out) {
  std::vector<OscMessage> msgs;
  const DecodeStatus s = decodeElement(data, size, 0, msgs);
  if (s == DecodeStatus::ok)
    for (OscMessage& m : msgs) out.push_back(std::move(m));
  return s;
}

std::vector<std::uint8_t> encodeMessage(const OscMessage& msg) {
  lo_message m = lo_message_new();
  for (const OscArg& a : msg.args) {
    switch (a.type) {
      case 'i': lo_message_add_int32(m, static_cast<std::int32_t>(a.i)); break;
      case 'h': lo_message_add_int64(m, a.i); break;
      case 'c': lo_message_add_char(m, static_cast<char>(a.i)); break;
      case 'f': lo_message_add_float(m, static_cast<float>(a.d)); break;
      case 'd': lo_message_add_double(m, a.d); break;
      case 's': lo_message_add_string(m, a.s.c_str()); break;
      case 'S': lo_message_add_symbol(m, a.s.c_str()); break;
      case 'T': lo_message_add_true(m); break;
      case 'F': lo_message_add_false(m); break;
      case 'N': lo_message_add_nil(m); break;
      case 'I': lo_message_add_infinitum(m); break;
      default: break;
    }
  }
  size_t len = 0;
  void* bytes = lo_message_serialise(m, msg.path.c_str(), nullptr, &len);
  std::vector<std::uint8_t> out(static_cast<const std::uint8_t*>(bytes),
                                static_cast<const std::uint8_t*>(bytes) + len);
  free(bytes);
  lo_message_free(m);
  return out;
}

}  // namespace sticky::touch::tuio
