// The one error type for bad input files and arguments: it names the file, line and
// field, and the command line turns it into exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace sticky {

class InputError : public std::runtime_error {
 public:
  // line: 1-based, 0 when unknown; field: dotted path ("touches[2].keys[0].t"), may be empty.
  InputError(std::string file, int line, std::string field, const std::string& what)
      : std::runtime_error(format(file, line, field, what)),
        file_(std::move(file)), line_(line), field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& field,
                            const std::string& what) {
    std::string s = file.empty() ? std::string("<input>") : file;
    if (line > 0) s += ":" + std::to_string(line);
    if (!field.empty()) s += ": " + field;
    return s + ": " + what;
  }
  std::string file_;
  int line_;
  std::string field_;
};

}  // namespace sticky
