// The bookmarks reader on arbitrary bytes.
#include "fuzz_input.hpp"
#include "gw/debug/bookmarks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gw::fuzz::expect_load_error_or_success([&] {
    (void)gw::debug::parse_bookmarks(gw::fuzz::as_text(data, size), "fuzz.bookmarks.json");
  });
  return 0;
}
