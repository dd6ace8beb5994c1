#pragma once

#include <sys/types.h>
#include <chrono>
#include <cstddef>
#include <deque>
#include <string>

namespace gw::planner {

using Clock = std::chrono::steady_clock;

// A child started through /bin/sh -c COMMAND with its stdin, stdout and stderr on pipes. Its
// stderr is collected as it arrives (the last lines are kept for messages), so a chatty child never
// blocks on a full stderr pipe while we wait for stdout. The destructor kills and reaps it.
class ChildProcess {
 public:
  // Throws std::runtime_error when the pipes or the process cannot be created.
  explicit ChildProcess(const std::string& command);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes all of `bytes` to the child's stdin by `deadline`. Returns false when the child closed
  // its stdin (it exited) or the deadline passed; `timed_out` says which.
  bool write_all(const std::string& bytes, Clock::time_point deadline, bool& timed_out);
  // Reads exactly `n` bytes of the child's stdout into `out` by `deadline`; false on end of file
  // (`timed_out` false) or the deadline (`timed_out` true).
  bool read_exact(std::size_t n, std::string& out, Clock::time_point deadline, bool& timed_out);

  // True while the process has not exited (reaps it when it has).
  bool running();
  // "exited with status 3", "was killed by signal 9 (Killed)", or "is running".
  std::string exit_description();
  // Kills the process (SIGKILL) and reaps it.
  void kill_now();
  // Closes its stdin (a well-behaved child then exits) and waits up to `grace` before killing.
  void close_and_wait(std::chrono::milliseconds grace);

  // The last few lines the child wrote on stderr, joined by " | " ("" when it wrote none).
  std::string stderr_tail();
  pid_t pid() const { return pid_; }

 private:
  void drain_stderr();
  void add_stderr(const char* data, std::size_t n);

  pid_t pid_ = -1;
  int in_ = -1, out_ = -1, err_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string partial_line_;
  std::deque<std::string> lines_;
};

}  // namespace gw::planner
