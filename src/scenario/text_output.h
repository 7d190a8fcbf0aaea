// Opening a text output named on the command line: a file, or standard output for
// "-" (so a trace can be piped, e.g. into jq).
#pragma once

#include <memory>
#include <ostream>
#include <string>

namespace sticky::scenario {

// The stream for `path` ("-": standard output). Throws std::runtime_error naming
// `what` and the path when the file cannot be opened.
std::unique_ptr<std::ostream> openTextOutput(const std::string& path, const std::string& what);

}  // namespace sticky::scenario
