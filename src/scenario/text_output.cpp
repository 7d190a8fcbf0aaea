#include "scenario/text_output.h"

#include <fstream>
#include <iostream>
#include <stdexcept>

namespace sticky::scenario {

std::unique_ptr<std::ostream> openTextOutput(const std::string& path, const std::string& what) {
  if (path == "-") return std::make_unique<std::ostream>(std::cout.rdbuf());
  auto out = std::make_unique<std::ofstream>(path);
  if (!*out) throw std::runtime_error("cannot write " + what + " " + path);
  return out;
}

}  // namespace sticky::scenario
