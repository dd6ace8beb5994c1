#include "gw/planner/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

extern char** environ;

namespace gw::planner {

namespace {

constexpr std::size_t kTailLines = 6;
constexpr std::size_t kMaxLineBytes = 400;

// While the reply is awaited, how often we look whether the child is still alive: a crashed
// planner whose background child still holds its stdout never closes the pipe.
constexpr int kLivenessPollMs = 50;

// The process groups of the children alive now, so that every way out of the debugger ends them:
// the destructors on a normal exit, exit() through atexit, and SIGINT, SIGTERM and SIGHUP through a
// handler (async-signal-safe: atomics and kill only).
constexpr std::size_t kMaxGroups = 256;
std::atomic<pid_t> g_groups[kMaxGroups];

void kill_registered_groups() {
  for (auto& g : g_groups) {
    const pid_t p = g.load();
    if (p > 0) ::kill(-p, SIGKILL);
  }
}

extern "C" void end_children_and_reraise(int sig) {
  kill_registered_groups();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// Writing to a child that has exited must be an error we report, not SIGPIPE ending the debugger.
// A termination signal the program leaves at its default ends the children first.
void install_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    ::signal(SIGPIPE, SIG_IGN);
    std::atexit(kill_registered_groups);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) {
        struct sigaction sa {};
        sa.sa_handler = end_children_and_reraise;
        sigemptyset(&sa.sa_mask);
        ::sigaction(sig, &sa, nullptr);
      }
    }
  });
}

void register_group(pid_t p) {
  for (auto& g : g_groups) {
    pid_t empty = 0;
    if (g.compare_exchange_strong(empty, p)) return;
  }
}

void unregister_group(pid_t p) {
  for (auto& g : g_groups) {
    pid_t mine = p;
    if (g.compare_exchange_strong(mine, 0)) return;
  }
}

void make_pipe(int fds[2]) {
  if (::pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
}

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<long long>(0, left.count()));
}

}  // namespace

ChildProcess::ChildProcess(const std::string& command) {
  install_handlers_once();
  int in[2], out[2], err[2];
  make_pipe(in);
  make_pipe(out);
  make_pipe(err);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  // Its own process group, so that killing it also stops what the shell started.
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  const int rc =
      ::posix_spawn(&pid_, "/bin/sh", &actions, &attr, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(in[0]);
  ::close(out[1]);
  ::close(err[1]);
  in_ = in[1];
  out_ = out[0];
  err_ = err[0];
  if (rc != 0) {
    pid_ = -1;
    reaped_ = true;
    ::close(in_);
    ::close(out_);
    ::close(err_);
    in_ = out_ = err_ = -1;
    throw std::runtime_error(std::string("cannot start /bin/sh: ") + std::strerror(rc));
  }
  register_group(pid_);
  for (int fd : {in_, out_, err_}) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  // A reply with every trace tensor is ~100 kB at N = 64, more than the default 64 kB pipe: the
  // planner would block mid-write until we read. 1 MiB is the unprivileged maximum.
  for (int fd : {in_, out_}) ::fcntl(fd, F_SETPIPE_SZ, 1 << 20);
}

ChildProcess::~ChildProcess() {
  kill_now();
  // What the shell started in the background may outlive the shell itself: end the whole group
  // (its id stays reserved while any member lives, so this reaches no one else).
  if (pid_ > 0) {
    ::kill(-pid_, SIGKILL);
    unregister_group(pid_);
  }
  for (int fd : {in_, out_, err_}) {
    if (fd >= 0) ::close(fd);
  }
}

void ChildProcess::add_stderr(const char* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (data[i] == '\n') {
      if (!partial_line_.empty()) lines_.push_back(std::move(partial_line_));
      partial_line_.clear();
      if (lines_.size() > kTailLines) lines_.pop_front();
    } else if (partial_line_.size() < kMaxLineBytes) {
      partial_line_ += data[i];
    }
  }
}

void ChildProcess::drain_stderr() {
  if (err_ < 0) return;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(err_, buf, sizeof buf);
    if (n > 0) {
      add_stderr(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {
      ::close(err_);
      err_ = -1;
    }
    return;  // EAGAIN or an error: nothing more now
  }
}

bool ChildProcess::write_all(const std::string& bytes, Clock::time_point deadline,
                             bool& timed_out) {
  timed_out = false;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(in_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;  // EPIPE: the child is gone
    pollfd fds[2] = {{in_, POLLOUT, 0}, {err_, POLLIN, 0}};
    const int left = remaining_ms(deadline);
    if (left == 0) {
      timed_out = true;
      return false;
    }
    ::poll(fds, err_ >= 0 ? 2 : 1, left);
    if (fds[1].revents) drain_stderr();
  }
  return true;
}

bool ChildProcess::read_exact(std::size_t n, std::string& out, Clock::time_point deadline,
                              bool& timed_out) {
  timed_out = false;
  out.resize(n);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::read(out_, out.data() + done, n - done);
    if (got > 0) {
      done += static_cast<std::size_t>(got);
      continue;
    }
    if (got == 0) {
      drain_stderr();
      return false;
    }
    if (errno != EAGAIN && errno != EINTR) return false;
    pollfd fds[2] = {{out_, POLLIN, 0}, {err_, POLLIN, 0}};
    const int left = remaining_ms(deadline);
    if (left == 0) {
      timed_out = true;
      drain_stderr();
      return false;
    }
    const int ready = ::poll(fds, err_ >= 0 ? 2 : 1, std::min(left, kLivenessPollMs));
    if (fds[1].revents) drain_stderr();
    // Nothing to read and the child is gone: what it wrote is all there is, whoever else still
    // holds the pipe.
    if (ready == 0 && !running()) {
      const ssize_t last = ::read(out_, out.data() + done, n - done);
      if (last > 0) {
        done += static_cast<std::size_t>(last);
        continue;
      }
      drain_stderr();
      return false;
    }
  }
  return true;
}

bool ChildProcess::running() {
  if (reaped_) return false;
  const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) reaped_ = true;
  return !reaped_;
}

std::string ChildProcess::exit_description() {
  if (running()) return "is running";
  if (WIFEXITED(status_)) return "exited with status " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) {
    const int sig = WTERMSIG(status_);
    return "was killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "stopped";
}

void ChildProcess::kill_now() {
  if (reaped_ || pid_ <= 0) return;
  ::kill(-pid_, SIGKILL);
  ::kill(pid_, SIGKILL);
  while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
  }
  reaped_ = true;
  drain_stderr();
}

void ChildProcess::close_and_wait(std::chrono::milliseconds grace) {
  if (in_ >= 0) {
    ::close(in_);
    in_ = -1;
  }
  const auto deadline = Clock::now() + grace;
  while (running() && Clock::now() < deadline) {
    pollfd fd{err_, POLLIN, 0};
    ::poll(&fd, err_ >= 0 ? 1 : 0, 10);
    drain_stderr();
  }
  kill_now();
}

std::string ChildProcess::stderr_tail() {
  drain_stderr();
  std::string out;
  for (const std::string& l : lines_) out += (out.empty() ? "" : " | ") + l;
  if (!partial_line_.empty()) out += (out.empty() ? "" : " | ") + partial_line_;
  return out;
}

}  // namespace gw::planner
