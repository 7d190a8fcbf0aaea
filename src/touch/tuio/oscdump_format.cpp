#include "touch/tuio/oscdump_format.h"

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cctype>
#include <cerrno>

#include "touch/text.h"

namespace sticky::touch::tuio {

namespace {
constexpr std::uint64_t kUnixToNtp = 2208988800ULL;  // seconds from 1900 to 1970
}

TimeTag timeTagNow() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  const std::uint64_t sec = static_cast<std::uint64_t>(ns / 1000000000) + kUnixToNtp;
  const std::uint64_t frac =
      (static_cast<std::uint64_t>(ns % 1000000000) << 32) / 1000000000ULL;
  return (sec << 32) | frac;
}

TimeTag timeTagAdd(TimeTag base, double seconds) {
  if (!(seconds > 0)) return base;
  return base + static_cast<std::uint64_t>(std::llround(seconds * 4294967296.0));
}

double timeTagDiff(TimeTag later, TimeTag earlier) {
  if (later >= earlier) return static_cast<double>(later - earlier) / 4294967296.0;
  return -static_cast<double>(earlier - later) / 4294967296.0;
}

std::string formatOscdumpLine(TimeTag tag, const OscMessage& m) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%08" PRIx32 ".%08" PRIx32 " ", static_cast<std::uint32_t>(tag >> 32),
                static_cast<std::uint32_t>(tag & 0xffffffffu));
  std::string s = buf;
  s += m.path;
  if (!m.args.empty()) s += ' ' + m.types();
  for (const OscArg& a : m.args) {
    s += ' ';
    switch (a.type) {
      case 'i':
      case 'h': s += std::to_string(a.i); break;
      case 'f': std::snprintf(buf, sizeof buf, "%.9g", a.d); s += buf; break;
      case 'd': std::snprintf(buf, sizeof buf, "%.17g", a.d); s += buf; break;
      case 'c':  // printable as itself; space, control and high bytes as '\xHH'
        if (a.i >= 0x21 && a.i <= 0x7e) {
          s += '\''; s += static_cast<char>(a.i); s += '\'';
        } else {
          std::snprintf(buf, sizeof buf, "'\\x%02X'", static_cast<unsigned>(a.i & 0xff));
          s += buf;
        }
        break;
      case 's':
      case 'S':
        s += '"';
        // liblo's oscsendfile splits lines at every space, quotes or not: a space
        // inside a string is written as '_' so the line stays sendable.
        for (char c : a.s) {
          const auto u = static_cast<unsigned char>(c);
          if (c == '\n') {
            s += "\\n";
          } else if (c == '\r') {
            s += "\\r";
          } else if (u < 0x20 && c != '\t') {  // no control character breaks the line
            std::snprintf(buf, sizeof buf, "\\x%02X", u);
            s += buf;
          } else {
            if (c == '"' || c == '\\') s += '\\';
            // A space as \x20: liblo's oscsendfile splits lines at spaces.
            if (c == ' ') s += "\\x20";
            else s += c;
          }
        }
        s += '"';
        break;
      default: s += '#'; s += a.type; break;
    }
  }
  return s;
}

namespace {

bool isHex8(const std::string& t) {
  if (t.size() != 8) return false;
  for (char c : t)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// Next space-separated token from `line` at `pos`; strings keep their quotes.
bool nextToken(const std::string& line, size_t& pos, std::string& tok, bool& quoted) {
  while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t')) ++pos;
  if (pos >= line.size()) return false;
  tok.clear();
  quoted = false;
  if (line[pos] == '"') {
    quoted = true;
    ++pos;
    while (pos < line.size() && line[pos] != '"') {
      if (line[pos] != '\\' || pos + 1 >= line.size()) {
        tok += line[pos++];
        continue;
      }
      // Escapes: \n \r \xHH as written by formatOscdumpLine; \c is c.
      const char e = line[pos + 1];
      if (e == 'n') {
        tok += '\n', pos += 2;
      } else if (e == 'r') {
        tok += '\r', pos += 2;
      } else if (e == 'x' && pos + 3 < line.size() && std::isxdigit(static_cast<unsigned char>(line[pos + 2])) &&
                 std::isxdigit(static_cast<unsigned char>(line[pos + 3]))) {
        tok += static_cast<char>(std::strtoul(line.substr(pos + 2, 2).c_str(), nullptr, 16));
        pos += 4;
      } else {
        tok += e, pos += 2;
      }
    }
    if (pos >= line.size()) return false;  // unterminated string
    ++pos;
    return true;
  }
  while (pos < line.size() && line[pos] != ' ' && line[pos] != '\t') tok += line[pos++];
  return true;
}

}  // namespace

std::optional<ParsedLine> parseOscdumpLine(const std::string& raw, std::string& error) {
  std::string line = raw;
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.pop_back();
  ParsedLine out;
  size_t pos = 0;
  std::string tok;
  bool quoted = false;
  if (!nextToken(line, pos, tok, quoted)) {
    error = "line: empty";
    return std::nullopt;
  }
  if (tok.size() == 17 && tok[8] == '.' && isHex8(tok.substr(0, 8)) && isHex8(tok.substr(9))) {
    const std::uint64_t sec = std::strtoull(tok.substr(0, 8).c_str(), nullptr, 16);
    const std::uint64_t frac = std::strtoull(tok.substr(9).c_str(), nullptr, 16);
    out.tag = (sec << 32) | frac;
    if (!nextToken(line, pos, tok, quoted)) {
      error = "path: missing";
      return std::nullopt;
    }
  } else if (!quoted && !tok.empty() && tok[0] != '/') {
    error = "time tag: expected SSSSSSSS.FFFFFFFF in hex, got '" + text::printable(tok, 40) + "'";
    return std::nullopt;
  }
  if (quoted || tok.empty() || tok[0] != '/') {
    error = "path: must start with '/'";
    return std::nullopt;
  }
  // No byte that could split or end a line (a space, a control byte, DEL). Other
  // bytes are read as they are: sticky never records them (the decoder drops an
  // address that is not printable ASCII), older files and other tools may have them.
  for (char ch : tok)
    if (static_cast<unsigned char>(ch) < 0x21 || static_cast<unsigned char>(ch) == 0x7f) {
      error = "path: a space or control byte in it: " + text::printable(tok, 40);
      return std::nullopt;
    }
  out.message.path = tok;
  std::string types;
  const size_t before_types = pos;
  if (nextToken(line, pos, tok, quoted)) {
    if (quoted) {
      error = "types: missing";
      return std::nullopt;
    }
    types = tok;
  } else {
    pos = before_types;
  }
  for (size_t k = 0; k < types.size(); ++k) {
    const char t = types[k];
    const std::string field = "argument " + std::to_string(k + 1) + " (" + text::printable(std::string(1, t)) + ")";
    if (!nextToken(line, pos, tok, quoted)) {
      error = field + ": missing";
      return std::nullopt;
    }
    OscArg a;
    a.type = t;
    char* end = nullptr;
    errno = 0;
    switch (t) {
      case 'i':
      case 'h': {
        const long long v = std::strtoll(tok.c_str(), &end, 10);
        if (quoted || end == tok.c_str() || *end != '\0' || errno == ERANGE ||
            (t == 'i' && (v < INT32_MIN || v > INT32_MAX))) {
          error = field + ": not an integer: " + text::printable(tok, 40);
          return std::nullopt;
        }
        a.i = v;
        break;
      }
      case 'f':
      case 'd': {
        const double v = t == 'f' ? static_cast<double>(std::strtof(tok.c_str(), &end))
                                  : std::strtod(tok.c_str(), &end);
        if (quoted || end == tok.c_str() || *end != '\0') {
          error = field + ": not a number: " + text::printable(tok, 40);
          return std::nullopt;
        }
        a.d = v;
        break;
      }
      case 's':
      case 'S':
        if (!quoted) {
          error = field + ": string must be quoted";
          return std::nullopt;
        }
        a.s = tok;
        break;
      case 'c':
        if (!quoted && tok.size() == 3 && tok[0] == '\'' && tok[2] == '\'') {
          a.i = static_cast<unsigned char>(tok[1]);
        } else if (!quoted && tok.size() == 6 && tok.compare(0, 3, "'\\x") == 0 && tok[5] == '\'' &&
                   std::isxdigit(static_cast<unsigned char>(tok[3])) &&
                   std::isxdigit(static_cast<unsigned char>(tok[4]))) {
          a.i = static_cast<std::int64_t>(std::strtoul(tok.substr(3, 2).c_str(), nullptr, 16));
        } else {
          error = field + ": char must look like 'c' or '\\xHH'";
          return std::nullopt;
        }
        break;
      case 'T':
      case 'F':
      case 'N':
      case 'I':
        if (tok != std::string("#") + t) {
          error = field + ": expected #" + std::string(1, t);
          return std::nullopt;
        }
        break;
      default:
        error = "types: unsupported type '" + text::printable(std::string(1, t)) + "'";
        return std::nullopt;
    }
    out.message.args.push_back(std::move(a));
  }
  if (nextToken(line, pos, tok, quoted)) {
    error = "arguments: extra text after the last one: " + text::printable(tok, 40);
    return std::nullopt;
  }
  return out;
}

}  // namespace sticky::touch::tuio
