// The text format of liblo's `oscdump` (one OSC message a line, preceded by its
// time tag), which liblo's `oscsendfile` sends back out. sticky writes numbers with
// enough digits to round-trip exactly (oscdump itself prints floats with %f).
//
// A line: `SSSSSSSS.FFFFFFFF /path TYPES ARG ARG ...`, the time tag as NTP seconds
// and fraction in hex; strings in double quotes (\" and \\ escaped, and so that no
// string can break its line: newline as \n, carriage return as \r, other control
// bytes but tab as \xHH); T F N I as #T #F #N #I; chars as 'c'. A first token that
// is neither a time tag nor a path is a "time tag" error.
// Every line sticky writes is sendable by liblo's `oscsendfile`, which splits lines
// at spaces and needs a type string on every line: a space inside a string is
// written as \x20 (the reader still accepts quoted spaces, as oscdump prints them).
// sticky adds three kinds of marker messages that TUIO clients ignore:
//   /sticky/start sss "sticky" VERSION COMMIT   session start: times are measured
//                                               from its tag (older files: s "sticky 0.1")
//   /sticky/sender s ADDRESS   the sender ("ip:port") of the following messages
//   /sticky/end i MESSAGES     session end (touches time out up to here, no further);
//                              the count of messages recorded (older files: no argument)
//   /sticky/settings s NAME d|i VALUE ...  the receiver settings of the session (replay.h)
//   /sticky/key s ACTION i DOWN  a hot-key the live window applied (live/key_log.h)
// Markers are written by sticky itself; a /sticky/ message arriving from the network
// is dropped and never recorded.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "touch/tuio/osc.h"

namespace sticky::touch::tuio {

// NTP time tag: seconds since 1900 in the high 32 bits, fraction in the low 32.
using TimeTag = std::uint64_t;
constexpr TimeTag kImmediate = 1;  // OSC's "immediately" tag

TimeTag timeTagNow();                          // from the system clock
TimeTag timeTagAdd(TimeTag base, double seconds);  // base + seconds (>= 0)
double timeTagDiff(TimeTag later, TimeTag earlier);  // seconds, exact to 2^-32 s

std::string formatOscdumpLine(TimeTag tag, const OscMessage& m);

struct ParsedLine {
  std::optional<TimeTag> tag;  // absent when the line has none
  OscMessage message;
};

// Parses one line; on failure returns nullopt and sets `error` to what is wrong
// (the field is named: "time tag", "path", "types", "argument 3 (f)").
std::optional<ParsedLine> parseOscdumpLine(const std::string& line, std::string& error);

}  // namespace sticky::touch::tuio
