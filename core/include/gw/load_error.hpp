#pragma once

#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gw {

// Input quoted in a message, made safe to print: control characters (terminal escapes, NUL, line
// breaks) as \xNN, C1 controls as \u00NN, and at most `max` characters (a 50 MB name would be a 50
// MB error line).
std::string printable(std::string_view text, std::size_t max = 200);

// Every problem found while reading user-supplied files. The message is one line of the form
// "FILE: FIELD: what was expected, what was found" so the CLI and the UI can show it as is; each
// part goes through printable() (the message with a larger cap).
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
    // One line a terminal shows whole: the parts capped, each with how much was left out.
    std::string out = printable(file, 160);
    if (!field.empty()) out += ": " + printable(field, 80);
    out += ": " + printable(message, 280);
    return out;
  }

  std::string file_;
  std::string field_;
  std::string message_;
};

// Runs read(), which reads `file`; running out of memory there becomes a LoadError naming the
// file (a bare "std::bad_alloc" says nothing about which input was too big).
template <class Read>
auto reading_file(const std::string& file, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    throw LoadError(file, "", "not enough memory to read it");
  }
}

}  // namespace gw
