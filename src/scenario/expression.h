// Numbers in scenario files: a plain number, or a small expression over the
// scenario's random values: `$x0 + 0.2 * cos($angle)`. Grammar:
//   expr   = term (('+' | '-') term)*
//   term   = factor (('*' | '/') factor)*
//   factor = NUMBER | '$' NAME | '(' expr ')' | '-' factor | FUNC '(' expr ')'
//   FUNC   = cos | sin | sqrt | abs | deg (degrees to radians)
#pragma once

#include <map>
#include <string>

namespace sticky::scenario {

// Evaluates `text`; throws std::invalid_argument saying what is wrong (an unknown
// name, a syntax error, a non-finite result).
double evaluate(const std::string& text, const std::map<std::string, double>& values);

}  // namespace sticky::scenario
