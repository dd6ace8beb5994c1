#pragma once

#include <ostream>
#include <streambuf>

namespace gw::app {

// Text from files and planners (scene and case names, weight metadata, a planner's name and
// stderr) reaches the terminal through std::cout, std::cerr and std::clog; while this object
// lives, those escape what a terminal would act on: C0 controls but the line break and the tab as
// \xNN, DEL, and C1 controls (U+0080 to U+009F) as \u00NN. Printing stays unbuffered and in order.
class TerminalEscaping {
 public:
  TerminalEscaping();
  ~TerminalEscaping();
  TerminalEscaping(const TerminalEscaping&) = delete;
  TerminalEscaping& operator=(const TerminalEscaping&) = delete;

 private:
  std::streambuf* raw_out_;
  std::streambuf* raw_err_;
  std::streambuf* raw_log_;
};

// stderr without the escaping, for the program's own terminal codes (the progress bar).
std::ostream& raw_stderr();

}  // namespace gw::app
