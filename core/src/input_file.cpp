#include "gw/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "gw/load_error.hpp"

namespace gw {

namespace {

std::string describe_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string mib(std::uint64_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

void check_stat(const std::string& path, const struct stat& st, std::uint64_t max_bytes) {
  if (!S_ISREG(st.st_mode)) {
    throw LoadError(path, "", "expected a regular file, found " + describe_kind(st.st_mode));
  }
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > max_bytes) {
    throw LoadError(path, "",
                    "file is " + std::to_string(size) + " bytes, more than the " + mib(max_bytes) +
                        " this kind of input may have");
  }
}

}  // namespace

void require_regular_file(const std::string& path, std::uint64_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ELOOP) throw LoadError(path, "", "cannot open: a loop of symbolic links");
    throw LoadError(path, "", std::string("cannot open: ") + std::strerror(err));
  }
  check_stat(path, st, max_bytes);
}

std::shared_ptr<const FileBytes> FileBytes::read(const std::string& path, std::uint64_t max_bytes) {
  require_regular_file(path, max_bytes);
  // O_NONBLOCK: should the path turn into a FIFO between the check and the open, do not wait.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw LoadError(path, "", std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw LoadError(path, "", std::string("cannot read: ") + std::strerror(err));
  }
  try {
    check_stat(path, st, max_bytes);
  } catch (...) {
    ::close(fd);
    throw;
  }
  auto file = std::make_shared<FileBytes>();
  file->path_ = path;
  file->bytes_.resize(static_cast<std::size_t>(st.st_size));
  std::size_t got = 0;
  while (got < file->bytes_.size()) {
    const ssize_t n = ::read(fd, file->bytes_.data() + got, file->bytes_.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw LoadError(path, "", std::string("cannot read: ") + std::strerror(err));
    }
    if (n == 0) break;  // shrank while being read: what is there is all there is
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  file->bytes_.resize(got);
  return file;
}

std::shared_ptr<const FileBytes> FileBytes::of(const std::string& path, std::string_view bytes) {
  auto file = std::make_shared<FileBytes>();
  file->path_ = path;
  file->bytes_.assign(bytes.begin(), bytes.end());
  return file;
}

}  // namespace gw
