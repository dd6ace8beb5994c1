#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gw {

// Largest input files read: JSON documents (scenes, bookmarks, state) and binary ones (safetensors
// scenes tensors and weights, PNG goldens, CommonRoad XML). Checked on the file's size before a
// byte is read.
inline constexpr std::uint64_t kMaxJsonFileBytes = 256ull << 20;
inline constexpr std::uint64_t kMaxBinaryFileBytes = 4ull << 30;

// Refuses, with LoadError(path, "", ...), anything but a regular file (a FIFO or a device would
// block or never end), a missing one, a symbolic-link loop, or one larger than max_bytes. Checked
// before the file is opened for reading.
void require_regular_file(const std::string& path, std::uint64_t max_bytes);

// The whole of a file, read into memory once. A private copy, not a mapping: another process that
// truncates or rewrites the file while the debugger runs (re-importing into the same folder) cannot
// take the bytes away underneath it (a shrunk mapping is SIGBUS). Throws LoadError.
class FileBytes {
 public:
  static std::shared_ptr<const FileBytes> read(const std::string& path, std::uint64_t max_bytes);
  // Bytes made in memory, named `path` in messages.
  static std::shared_ptr<const FileBytes> of(const std::string& path, std::string_view bytes);

  const std::uint8_t* data() const { return bytes_.data(); }
  std::size_t size() const { return bytes_.size(); }
  std::string_view text() const {
    return {reinterpret_cast<const char*>(bytes_.data()), bytes_.size()};
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace gw
