#include "touch/io/yaml_read.h"

#include <algorithm>
#include <cmath>

#include "touch/input_error.h"
#include "touch/text.h"

namespace sticky::yamlread {

void fail(const Ctx& c, const YAML::Node& n, const std::string& what) {
  const int line = n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
  throw InputError(c.file, line, c.field, what);
}

YAML::Node loadFile(const std::string& path, const YamlLimits& limits) {
  checkYamlFile(path, limits);
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, 0, "", "cannot open file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path, e.mark.line + 1, "", "YAML syntax: " + text::printable(e.msg, 120));
  }
}

std::string key(const Ctx& c, const YAML::Node& k) {
  if (!k.IsScalar()) fail(c, k, "a map key must be a plain string");
  return k.Scalar();
}

void checkKeys(const Ctx& c, const YAML::Node& n, const std::vector<std::string>& allowed) {
  if (!n.IsMap()) fail(c, n, "expected a mapping");
  for (const auto& kv : n) {
    const std::string k = key(c, kv.first);
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::string shown = text::printable(k, 60);
      fail(c / shown, kv.first, "unknown key '" + shown + "' (known: " + list + ")");
    }
  }
}

double number(const Ctx& c, const YAML::Node& n) {
  if (!n.IsDefined() || !n.IsScalar()) fail(c, n, "expected a number");
  double x = 0;
  try {
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(c, n, "expected a number, got '" + text::printable(n.Scalar(), 60) + "'");
  }
  if (!std::isfinite(x)) fail(c, n, "must be finite");
  return x;
}

double numberIn(const Ctx& c, const YAML::Node& n, double lo, double hi) {
  const double x = number(c, n);
  if (x < lo || x > hi)
    fail(c, n, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + n.Scalar());
  return x;
}

long integer(const Ctx& c, const YAML::Node& n) {
  if (!n.IsDefined() || !n.IsScalar()) fail(c, n, "expected an integer");
  try {
    return n.as<long>();
  } catch (const YAML::Exception&) {
    fail(c, n, "expected an integer, got '" + text::printable(n.Scalar(), 60) + "'");
  }
}

bool boolean(const Ctx& c, const YAML::Node& n) {
  if (!n.IsDefined() || !n.IsScalar()) fail(c, n, "expected true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(c, n, "expected true or false, got '" + text::printable(n.Scalar(), 60) + "'");
  }
}

std::string string(const Ctx& c, const YAML::Node& n) {
  if (!n.IsDefined() || !n.IsScalar()) fail(c, n, "expected a string");
  return n.Scalar();
}

YAML::Node sequence(const Ctx& c, const YAML::Node& n) {
  if (!n.IsDefined() || !n.IsSequence()) fail(c, n, "expected a list");
  return n;
}

}  // namespace sticky::yamlread
