#include "scenario/expression.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace sticky::scenario {

namespace {

class Parser {
 public:
  Parser(const std::string& s, const std::map<std::string, double>& v) : s_(s), v_(v) {}
  double parse() {
    const double x = expr();
    skip();
    if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_, 1) + "'");
    return x;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("in expression '" + s_ + "': " + what);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  std::string name() {
    std::string n;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) n += s_[i_++];
    return n;
  }
  double expr() {
    double x = term();
    for (;;) {
      if (eat('+')) x += term();
      else if (eat('-')) x -= term();
      else return x;
    }
  }
  double term() {
    double x = factor();
    for (;;) {
      if (eat('*')) {
        x *= factor();
      } else if (eat('/')) {
        const double d = factor();
        if (d == 0) fail("division by zero");
        x /= d;
      } else {
        return x;
      }
    }
  }
  double factor() {
    if (++depth_ > 64) fail("nested too deeply");
    struct Leave { int& d; ~Leave() { --d; } } leave{depth_};
    skip();
    if (eat('-')) return -factor();
    if (eat('(')) {
      const double x = expr();
      if (!eat(')')) fail("missing ')'");
      return x;
    }
    if (eat('$')) {
      const std::string n = name();
      auto it = v_.find(n);
      if (n.empty() || it == v_.end()) fail("unknown value '$" + n + "' (declare it under random:)");
      return it->second;
    }
    if (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) {
      const std::string f = name();
      if (!eat('(')) fail("expected '(' after " + f);
      const double x = expr();
      if (!eat(')')) fail("missing ')'");
      if (f == "cos") return std::cos(x);
      if (f == "sin") return std::sin(x);
      if (f == "sqrt") {
        if (x < 0) fail("sqrt of a negative number");
        return std::sqrt(x);
      }
      if (f == "abs") return std::fabs(x);
      if (f == "deg") return x * M_PI / 180.0;
      fail("unknown function '" + f + "'");
    }
    const char* start = s_.c_str() + i_;
    char* end = nullptr;
    const double x = std::strtod(start, &end);
    if (end == start) fail("expected a number");
    i_ += static_cast<size_t>(end - start);
    return x;
  }

  const std::string& s_;
  const std::map<std::string, double>& v_;
  size_t i_ = 0;
  int depth_ = 0;
};

}  // namespace

double evaluate(const std::string& text, const std::map<std::string, double>& values) {
  const double x = Parser(text, values).parse();
  if (!std::isfinite(x)) throw std::invalid_argument("expression '" + text + "' is not finite");
  return x;
}

}  // namespace sticky::scenario
