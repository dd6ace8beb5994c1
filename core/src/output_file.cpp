#include "gw/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <vector>

#include "gw/load_error.hpp"

namespace gw {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTempTag = ".gwdebug-tmp-";

std::string temp_prefix(const fs::path& target) {
  std::string prefix(1, '.');  // GCC 12 warns falsely on "." + std::string
  prefix += target.filename().string();
  prefix += kTempTag;
  return prefix;
}

// Temporaries of this target left by a killed run.
void remove_stale_temporaries(const fs::path& target) {
  std::error_code ec;
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = temp_prefix(target);
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !it->is_regular_file(ec)) continue;
    const auto age = now - it->last_write_time(ec);
    if (!ec && age > std::chrono::hours(1)) fs::remove(it->path(), ec);
  }
}

void write_all(int fd, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw errno;
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
  const fs::path target(path);
  remove_stale_temporaries(target);
  std::string tmp = (target.parent_path() / (temp_prefix(target) + "XXXXXX")).string();
  std::vector<char> name(tmp.begin(), tmp.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());  // O_CREAT | O_EXCL: never an existing file or link
  if (fd < 0) {
    throw LoadError(path, "",
                    std::string("cannot create a file beside it: ") + std::strerror(errno));
  }
  tmp = name.data();
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);  // mkstemp's 0600 would hide scenes from the user's other tools
  try {
    write_all(fd, bytes);
  } catch (int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw LoadError(path, "", std::string("write failed: ") + std::strerror(err));
  }
  if (::close(fd) != 0 || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw LoadError(path, "", std::string("cannot replace the file: ") + std::strerror(err));
  }
}

std::string move_aside(const std::string& path) {
  for (int n = 1; n < 1000; ++n) {
    const std::string aside = path + ".corrupt-" + std::to_string(n);
    std::error_code ec;
    if (fs::exists(fs::symlink_status(aside, ec))) continue;
    fs::rename(path, aside, ec);
    if (ec) throw LoadError(path, "", "cannot move the unreadable file aside: " + ec.message());
    return aside;
  }
  throw LoadError(path, "", "cannot move the unreadable file aside: too many .corrupt-N copies");
}

}  // namespace gw
