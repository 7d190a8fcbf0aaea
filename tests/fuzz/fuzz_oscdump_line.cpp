// Fuzzes the recording line parser: any text must parse or fail cleanly, and a
// parsed line must format and parse back to the same message.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "touch/tuio/oscdump_format.h"

using namespace sticky::touch::tuio;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  if (line.find('\n') != std::string::npos) return 0;
  std::string err;
  const auto p = parseOscdumpLine(line, err);
  if (!p) return 0;
  const std::string again = formatOscdumpLine(p->tag.value_or(0), p->message);
  const auto q = parseOscdumpLine(again, err);
  if (!q) std::abort();
  // NaN never compares equal; compare the text instead.
  if (formatOscdumpLine(q->tag.value_or(0), q->message) != again) std::abort();
  return 0;
}
