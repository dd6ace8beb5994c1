#pragma once

// Shared by the libFuzzer targets: what counts as a correct answer to hostile bytes.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "gw/load_error.hpp"

namespace gw::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs read() on one input. A LoadError is the expected answer to bad input, but it must be the
// one-line message the CLI prints; any other exception escapes to libFuzzer, which reports it as
// a crash (an uncaught std::out_of_range, say, would be a bug: the CLI would print no file or
// field).
template <class Read>
void expect_load_error_or_success(Read&& read) {
  try {
    read();
  } catch (const LoadError& e) {
    const std::string_view what = e.what();
    if (what.empty() || what.find('\n') != std::string_view::npos) {
      std::fprintf(stderr, "LoadError message is not one line: %s\n", e.what());
      std::abort();
    }
  }
}

}  // namespace gw::fuzz
