// Strict reading of YAML nodes: every error is an InputError naming the file, the
// line (1-based, from yaml-cpp's marks) and the dotted field. Unknown keys are errors.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "touch/io/yaml_limits.h"

namespace sticky::yamlread {

// Where a node is: its file and its dotted field path.
struct Ctx {
  std::string file;
  std::string field;
  Ctx operator/(const std::string& key) const { return {file, field.empty() ? key : field + "." + key}; }
  Ctx operator[](size_t i) const { return {file, field + "[" + std::to_string(i) + "]"}; }
};

[[noreturn]] void fail(const Ctx& c, const YAML::Node& n, const std::string& what);
// Loads a YAML file after checkYamlFile (yaml_limits.h): a file over its limits,
// with duplicate keys or bad encoding is refused before it is built into nodes;
// parse errors become InputErrors with the parser's line.
YAML::Node loadFile(const std::string& path, const YamlLimits& limits = {});
// A map key as a string (the pre-pass guarantees keys are scalars).
std::string key(const Ctx& c, const YAML::Node& k);

// Throws if `n` is a map with a key not in `allowed` (or is not a map).
void checkKeys(const Ctx& c, const YAML::Node& n, const std::vector<std::string>& allowed);
double number(const Ctx& c, const YAML::Node& n);           // finite number
double numberIn(const Ctx& c, const YAML::Node& n, double lo, double hi);
long integer(const Ctx& c, const YAML::Node& n);
bool boolean(const Ctx& c, const YAML::Node& n);
std::string string(const Ctx& c, const YAML::Node& n);
YAML::Node sequence(const Ctx& c, const YAML::Node& n);  // throws unless a sequence; nodes are handles

}  // namespace sticky::yamlread
