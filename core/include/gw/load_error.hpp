#pragma once

#include <stdexcept>
#include <string>

namespace gw {

// Every problem found while reading user-supplied files. The message is one line of the form
// "FILE: FIELD: what was expected, what was found" so the CLI and the UI can show it as is.
class LoadError : public std::runtime_error {
 public:
  LoadError(const std::string& file, const std::string& field, const std::string& message)
      : std::runtime_error(compose(file, field, message)),
        file_(file),
        field_(field),
        message_(message) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  static std::string compose(const std::string& file, const std::string& field,
                             const std::string& message) {
    std::string out = file;
    if (!field.empty()) out += ": " + field;
    out += ": " + message;
    return out;
  }

  std::string file_;
  std::string field_;
  std::string message_;
};

}  // namespace gw
