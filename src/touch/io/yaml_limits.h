// A pass over a YAML file's events before it is loaded into nodes, so that a hostile
// file is refused before it costs memory: its size, nesting depth and node count
// (with every alias counted as the nodes it stands for: "billion laughs"), and the
// shape of its maps (keys are plain strings, none twice). Scalars must be UTF-8.
#pragma once

#include <cstddef>
#include <string>

namespace sticky::yamlread {

struct YamlLimits {
  std::size_t max_bytes = 1 << 20;  // file size
  std::size_t max_depth = 32;       // nested sequences and maps
  std::size_t max_nodes = 200000;   // scalars, sequences and maps, aliases expanded
};

// Throws sticky::InputError (file, line, field) for the first limit exceeded, a
// duplicate or non-scalar map key, a scalar that is not UTF-8, or a YAML syntax error.
void checkYamlFile(const std::string& path, const YamlLimits& limits);

}  // namespace sticky::yamlread
