#include "gw/safetensors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "gw/json_input.hpp"
#include "gw/load_error.hpp"
#include "gw/output_file.hpp"

namespace gw {

namespace {

constexpr std::uint64_t kMaxHeaderBytes = 100u * 1024u * 1024u;

std::uint16_t read_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

float read_f32(const std::uint8_t* p) {
  std::uint32_t bits = static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
                       (static_cast<std::uint32_t>(p[2]) << 16) |
                       (static_cast<std::uint32_t>(p[3]) << 24);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::string tensor_field(const std::string& name) {
  return "tensor '" + name + "'";
}

}  // namespace

std::size_t TensorView::numel() const {
  std::size_t n = 1;
  for (auto d : shape) n *= static_cast<std::size_t>(d);
  return n;
}

float TensorView::at(std::size_t i) const {
  switch (dtype) {
    case DType::F32:
      return read_f32(data + 4 * i);
    case DType::F16:
      return half_to_float(read_u16(data + 2 * i));
    case DType::BF16:
      return bfloat16_to_float(read_u16(data + 2 * i));
  }
  return 0.0f;
}

void TensorView::copy_to(std::span<float> out) const {
  const std::size_t n = std::min(out.size(), numel());
  if (dtype == DType::F32) {
    std::memcpy(out.data(), data, n * sizeof(float));  // little-endian host
    return;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = at(i);
}

std::vector<float> TensorView::to_floats() const {
  std::vector<float> v(numel());
  copy_to(v);
  return v;
}

std::optional<std::size_t> TensorView::first_non_finite() const {
  const std::size_t n = numel();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(at(i))) return i;
  }
  return std::nullopt;
}

std::string TensorView::shape_string() const {
  std::string s = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i) s += ", ";
    s += std::to_string(shape[i]);
  }
  return s + "]";
}

namespace {

// The JSON header after the 8-byte little-endian length; sets header_len.
nlohmann::json read_header(const std::string& path, const std::uint8_t* base, std::size_t size,
                           std::uint64_t& header_len) {
  if (size < 8) {
    throw LoadError(
        path, "header",
        "file is " + std::to_string(size) + " bytes, too short for the 8-byte header length");
  }
  header_len = 0;
  for (int i = 7; i >= 0; --i) header_len = (header_len << 8) | base[i];
  if (header_len > kMaxHeaderBytes || header_len > size - 8) {
    throw LoadError(path, "header",
                    "header length " + std::to_string(header_len) + " exceeds the file size (" +
                        std::to_string(size) + " bytes): truncated or not a safetensors file");
  }
  const char* header_begin = reinterpret_cast<const char*>(base + 8);
  nlohmann::json header =
      parse_json_input(std::string_view(header_begin, header_len), path, "header");
  if (!header.is_object()) throw LoadError(path, "header", "expected a JSON object");
  return header;
}

std::map<std::string, std::string> read_metadata(const std::string& path, const nlohmann::json& m) {
  if (!m.is_object()) throw LoadError(path, "__metadata__", "expected an object of strings");
  std::map<std::string, std::string> out;
  for (auto it = m.begin(); it != m.end(); ++it) {
    if (!it->is_string()) {
      throw LoadError(path, "__metadata__." + it.key(), "expected a string value");
    }
    out[it.key()] = it->get<std::string>();
  }
  return out;
}

std::vector<std::int64_t> read_shape(const std::string& path, const std::string& field,
                                     const nlohmann::json& e, std::uint64_t& numel) {
  if (!e.contains("shape") || !e["shape"].is_array()) {
    throw LoadError(path, field + ".shape", "missing or not an array");
  }
  std::vector<std::int64_t> shape;
  numel = 1;
  for (const auto& d : e["shape"]) {
    if (!d.is_number_integer() || d.get<std::int64_t>() < 0) {
      throw LoadError(path, field + ".shape", "expected non-negative integers");
    }
    const auto dim = d.get<std::uint64_t>();
    if (dim != 0 && numel > std::numeric_limits<std::uint32_t>::max() / dim) {
      throw LoadError(path, field + ".shape", "too many elements");
    }
    numel *= dim;
    shape.push_back(static_cast<std::int64_t>(dim));
  }
  return shape;
}

// One tensor's header entry, checked against the data section; sets its byte range there.
TensorView read_tensor_entry(const std::string& path, const std::string& name,
                             const nlohmann::json& e, const std::uint8_t* data_begin,
                             std::size_t data_size, std::uint64_t& begin, std::uint64_t& end) {
  const std::string field = tensor_field(name);
  if (!e.is_object()) throw LoadError(path, field, "expected an object");
  if (!e.contains("dtype") || !e["dtype"].is_string()) {
    throw LoadError(path, field + ".dtype", "missing or not a string");
  }
  auto dtype = parse_dtype(e["dtype"].get<std::string>());
  if (!dtype) {
    throw LoadError(path, field + ".dtype",
                    "expected F32, F16 or BF16, found " + e["dtype"].get<std::string>());
  }
  TensorView view;
  view.name = name;
  view.dtype = *dtype;
  std::uint64_t numel = 1;
  view.shape = read_shape(path, field, e, numel);
  if (!e.contains("data_offsets") || !e["data_offsets"].is_array() ||
      e["data_offsets"].size() != 2 || !e["data_offsets"][0].is_number_unsigned() ||
      !e["data_offsets"][1].is_number_unsigned()) {
    throw LoadError(path, field + ".data_offsets", "expected [begin, end] as unsigned integers");
  }
  begin = e["data_offsets"][0].get<std::uint64_t>();
  end = e["data_offsets"][1].get<std::uint64_t>();
  if (begin > end) {
    throw LoadError(path, field + ".data_offsets",
                    "begin " + std::to_string(begin) + " is after end " + std::to_string(end));
  }
  if (end > data_size) {
    throw LoadError(path, field + ".data_offsets",
                    "end " + std::to_string(end) + " is past the data section (" +
                        std::to_string(data_size) + " bytes): truncated file?");
  }
  const std::uint64_t expected = numel * dtype_size(*dtype);
  if (end - begin != expected) {
    throw LoadError(path, field,
                    "holds " + std::to_string(end - begin) + " bytes but shape " +
                        view.shape_string() + " of " + std::string(dtype_name(*dtype)) + " needs " +
                        std::to_string(expected));
  }
  view.data = data_begin + begin;
  view.nbytes = static_cast<std::size_t>(expected);
  return view;
}

struct ByteRange {
  std::uint64_t begin, end;
  std::size_t index;
};

void check_no_overlap(const std::string& path, std::vector<ByteRange> ranges,
                      const std::vector<TensorView>& tensors) {
  std::sort(ranges.begin(), ranges.end(),
            [](const ByteRange& a, const ByteRange& b) { return a.begin < b.begin; });
  for (std::size_t i = 1; i < ranges.size(); ++i) {
    if (ranges[i].begin < ranges[i - 1].end) {
      throw LoadError(path, tensor_field(tensors[ranges[i].index].name) + ".data_offsets",
                      "overlaps tensor '" + tensors[ranges[i - 1].index].name + "'");
    }
  }
}

}  // namespace

SafeTensorsFile SafeTensorsFile::open(const std::string& path) {
  return reading_file(path, [&] { return parse(FileBytes::read(path, kMaxBinaryFileBytes)); });
}

SafeTensorsFile SafeTensorsFile::parse(std::shared_ptr<const FileBytes> bytes) {
  SafeTensorsFile st;
  st.file_ = std::move(bytes);
  st.path_ = st.file_->path();
  const std::string& path = st.path_;
  const std::uint8_t* base = st.file_->data();
  const std::size_t size = st.file_->size();
  std::uint64_t header_len = 0;
  const nlohmann::json header = read_header(path, base, size, header_len);
  const std::uint8_t* data_begin = base + 8 + header_len;
  const std::size_t data_size = size - 8 - header_len;
  std::vector<ByteRange> ranges;
  for (auto it = header.begin(); it != header.end(); ++it) {
    if (it.key() == "__metadata__") {
      st.metadata_ = read_metadata(path, *it);
      continue;
    }
    ByteRange r{0, 0, st.tensors_.size()};
    st.tensors_.push_back(
        read_tensor_entry(path, it.key(), *it, data_begin, data_size, r.begin, r.end));
    ranges.push_back(r);
  }
  check_no_overlap(path, std::move(ranges), st.tensors_);
  for (std::size_t i = 0; i < st.tensors_.size(); ++i) st.positions_[st.tensors_[i].name] = i;
  return st;
}

const TensorView* SafeTensorsFile::find(std::string_view name) const {
  auto it = positions_.find(name);
  return it == positions_.end() ? nullptr : &tensors_[it->second];
}

void SafeTensorsWriter::add(const std::string& name, DType dtype, std::vector<std::int64_t> shape,
                            std::span<const float> values) {
  Entry e{name, dtype, std::move(shape), {}};
  e.bytes.resize(values.size() * dtype_size(dtype));
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint8_t* p = e.bytes.data() + i * dtype_size(dtype);
    if (dtype == DType::F32) {
      std::memcpy(p, &values[i], 4);
    } else {
      const std::uint16_t h =
          dtype == DType::F16 ? float_to_half(values[i]) : float_to_bfloat16(values[i]);
      p[0] = static_cast<std::uint8_t>(h & 0xff);
      p[1] = static_cast<std::uint8_t>(h >> 8);
    }
  }
  entries_.push_back(std::move(e));
}

void SafeTensorsWriter::set_metadata(const std::string& key, const std::string& value) {
  metadata_[key] = value;
}

void SafeTensorsWriter::write(const std::string& path) const {
  write_file_atomically(path, bytes());
}

std::string SafeTensorsWriter::bytes() const {
  nlohmann::ordered_json header = nlohmann::ordered_json::object();
  if (!metadata_.empty()) header["__metadata__"] = metadata_;
  std::uint64_t offset = 0;
  for (const auto& e : entries_) {
    header[e.name] = {{"dtype", dtype_name(e.dtype)},
                      {"shape", e.shape},
                      {"data_offsets", {offset, offset + e.bytes.size()}}};
    offset += e.bytes.size();
  }
  std::string text = header.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  while (text.size() % 8 != 0) text.push_back(' ');
  std::string out(8, '\0');
  const std::uint64_t n = text.size();
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((n >> (8 * i)) & 0xff);
  out += text;
  out.reserve(out.size() + offset);
  for (const auto& e : entries_)
    out.append(reinterpret_cast<const char*>(e.bytes.data()), e.bytes.size());
  return out;
}

}  // namespace gw
