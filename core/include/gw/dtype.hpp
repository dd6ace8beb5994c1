#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace gw {

enum class DType { F32, F16, BF16 };

std::string_view dtype_name(DType d);  // safetensors spelling: "F32", "F16", "BF16"
std::optional<DType> parse_dtype(std::string_view s);
std::size_t dtype_size(DType d);

float half_to_float(std::uint16_t h);
std::uint16_t float_to_half(float f);  // round to nearest even
float bfloat16_to_float(std::uint16_t b);
std::uint16_t float_to_bfloat16(float f);  // round to nearest even

}  // namespace gw
