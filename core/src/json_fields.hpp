#pragma once

// Typed access to JSON fields that reports the field's path on any mismatch.

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "gw/load_error.hpp"

namespace gw::json_fields {

using json = nlohmann::json;

inline std::string type_of(const json& v) {
  if (v.is_number()) return "a number";
  return std::string("a ") + v.type_name();
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw LoadError(file_, field, message);
  }

  const json& member(const json& obj, const char* key, const std::string& path) const {
    if (!obj.is_object()) fail(path, "expected an object, found " + type_of(obj));
    auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "missing");
    return *it;
  }
  const json* optional_member(const json& obj, const char* key) const {
    auto it = obj.find(key);
    return it == obj.end() || it->is_null() ? nullptr : &*it;
  }

  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number, found " + type_of(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "expected a finite number");
    return d;
  }
  std::int64_t integer(const json& v, const std::string& path) const {
    if (!v.is_number_integer()) fail(path, "expected an integer, found " + type_of(v));
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > INT64_MAX) fail(path, "out of range");
    return v.get<std::int64_t>();
  }
  std::string string(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string, found " + type_of(v));
    return v.get<std::string>();
  }
  const json& array(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, "expected an array, found " + type_of(v));
    return v;
  }
  // An array of exactly n numbers, e.g. a pose [x, y, yaw].
  template <std::size_t N>
  std::array<double, N> numbers(const json& v, const std::string& path, const char* what) const {
    if (!v.is_array() || v.size() != N) {
      fail(path, std::string("expected ") + what + " (an array of " + std::to_string(N) +
                     " numbers), found " +
                     (v.is_array() ? "an array of " + std::to_string(v.size()) : type_of(v)));
    }
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = number(v[i], index(path, i));
    return out;
  }

  static std::string join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace gw::json_fields
