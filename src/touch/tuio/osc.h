// OSC messages as the TUIO layer sees them, and the decoding of one UDP packet
// (a message or a bundle, bundles nested) into messages. Decoding of a message's
// arguments is liblo's (lo_message_deserialise); bundles are split here so that
// the sender's address and the arrival time stay with every message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sticky::touch::tuio {

// One OSC argument. Numbers keep their wire type so recordings round-trip exactly.
struct OscArg {
  char type = 'N';        // OSC type tag: i h f d s S T F N I c (others are not kept)
  std::int64_t i = 0;     // value of i, h, c
  double d = 0;           // value of f (exactly the float's value) and d
  std::string s;          // value of s, S

  bool isNumber() const { return type == 'i' || type == 'h' || type == 'f' || type == 'd'; }
  double number() const { return (type == 'i' || type == 'h') ? static_cast<double>(i) : d; }
  bool isString() const { return type == 's' || type == 'S'; }

  static OscArg str(std::string v) { OscArg a; a.type = 's'; a.s = std::move(v); return a; }
  static OscArg i32(std::int32_t v) { OscArg a; a.type = 'i'; a.i = v; return a; }
  static OscArg f32(float v) { OscArg a; a.type = 'f'; a.d = v; return a; }
  bool operator==(const OscArg& o) const { return type == o.type && i == o.i && d == o.d && s == o.s; }
};

struct OscMessage {
  std::string path;           // e.g. "/tuio/2Dcur"
  std::vector<OscArg> args;   // in order
  std::string types() const;  // the type tag string without the comma, e.g. "sifffff"
  bool operator==(const OscMessage& o) const { return path == o.path && args == o.args; }
};

enum class DecodeStatus {
  ok,
  malformed,   // not valid OSC: truncated, bad alignment, bad type tags, bad bundle sizes,
               // an address that is not '/' and printable ASCII (isOscAddress)
  unsupported, // valid OSC, but an argument type TUIO never sends (blob, midi, timetag...)
};

// True when `path` is an OSC address as OSC 1.0 defines it: '/' first, then only
// printable ASCII without space (0x21..0x7e). The decoder drops any other address as
// malformed, so a recording never holds one (a space or control byte would split its
// line, and the recording reader refuses those).
bool isOscAddress(const std::string& path);

// Decodes one packet of `size` bytes. Appends its messages to `out` in order (only
// when the status is ok: a bad packet adds nothing). Never reads outside the buffer.
DecodeStatus decodePacket(const std::uint8_t* data, std::size_t size, std::vector<OscMessage>& out);

// Encodes a message as an OSC packet (used by the fuzzer's seed corpus and tests).
std::vector<std::uint8_t> encodeMessage(const OscMessage& m);

}  // namespace sticky::touch::tuio
