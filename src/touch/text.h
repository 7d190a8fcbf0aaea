// Text from outside (network source names, scenario strings, file contents echoed in
// errors) made safe for where it goes: JSON wants valid UTF-8, a terminal wants no
// control characters, a recording line wants no raw newline, a CSV field no bare comma.
#pragma once

#include <cstddef>
#include <string>

namespace sticky::text {

// True if `s` is well-formed UTF-8 (no overlong forms, no surrogates, <= U+10FFFF).
bool validUtf8(const std::string& s);
// `s` with every byte that is not part of a well-formed UTF-8 sequence replaced by
// U+FFFD, then cut to at most max_bytes on a character boundary.
std::string sanitizeUtf8(const std::string& s, std::size_t max_bytes = std::string::npos);
// `s` for a terminal or a one-line message: control characters (C0, DEL, C1) and
// invalid UTF-8 bytes written as \xHH, backslash as \\; at most max_bytes of input
// are shown, then "...".
std::string printable(const std::string& s, std::size_t max_bytes = 200);
// `s` as one CSV field (RFC 4180): in double quotes, each inner quote doubled, when it
// holds a comma, a quote or a line break (CR or LF); otherwise unchanged.
std::string csvField(const std::string& s);
// One number formatted by a printf format holding one double conversion ("%.2f s"),
// for status lines; at most 63 bytes.
std::string number(const char* printf_format, double v);

}  // namespace sticky::text
