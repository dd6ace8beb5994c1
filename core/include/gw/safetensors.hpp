#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gw/dtype.hpp"
#include "gw/input_file.hpp"

namespace gw {

// One tensor inside a memory-mapped safetensors file. `data` points into the mapping and is not
// necessarily aligned, so values are read with memcpy-based accessors.
struct TensorView {
  std::string name;
  DType dtype = DType::F32;
  std::vector<std::int64_t> shape;
  const std::uint8_t* data = nullptr;
  std::size_t nbytes = 0;

  std::size_t numel() const;
  float at(std::size_t flat_index) const;
  void copy_to(std::span<float> out) const;  // converts F16/BF16 to float; out.size() == numel()
  std::vector<float> to_floats() const;
  // Flat index of the first NaN or infinity, if any.
  std::optional<std::size_t> first_non_finite() const;
  std::string shape_string() const;  // "[2, 3]"
};

// A validated safetensors file: 8-byte little-endian header length, JSON header, raw data.
// Validation rejects truncation, offsets out of range or overlapping, sizes that disagree with
// shape × dtype, unsupported dtypes and malformed headers, each with a LoadError naming the tensor.
class SafeTensorsFile {
 public:
  static SafeTensorsFile open(const std::string& path);
  // The same from bytes already in memory (`path` names them in messages).
  static SafeTensorsFile parse(std::shared_ptr<const FileBytes> bytes);

  const std::string& path() const { return path_; }
  const std::vector<TensorView>& tensors() const { return tensors_; }
  const TensorView* find(std::string_view name) const;
  const std::map<std::string, std::string>& metadata() const { return metadata_; }

 private:
  std::shared_ptr<const FileBytes> file_;
  std::string path_;
  std::vector<TensorView> tensors_;
  std::map<std::string, std::string> metadata_;
  std::map<std::string, std::size_t, std::less<>> positions_;  // name -> index in tensors_
};

// Collects tensors and writes them in the safetensors layout (header padded to 8 bytes).
// The file is written to a temporary beside the target and renamed, so a failed write never
// leaves a half-written file in place of a good one.
class SafeTensorsWriter {
 public:
  void add(const std::string& name, DType dtype, std::vector<std::int64_t> shape,
           std::span<const float> values);
  void set_metadata(const std::string& key, const std::string& value);
  void write(const std::string& path) const;  // through write_file_atomically
  std::string bytes() const;                  // the file's bytes
  bool empty() const { return entries_.empty(); }

 private:
  struct Entry {
    std::string name;
    DType dtype;
    std::vector<std::int64_t> shape;
    std::vector<std::uint8_t> bytes;
  };
  std::vector<Entry> entries_;
  std::map<std::string, std::string> metadata_;
};

}  // namespace gw
