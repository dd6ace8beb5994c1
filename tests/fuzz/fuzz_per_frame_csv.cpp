// The per-frame results reader (eval --per-frame, eval merge's units, the failure finder) on
// arbitrary bytes.
#include "fuzz_input.hpp"
#include "gw/eval/per_frame_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gw::fuzz::expect_load_error_or_success([&] {
    const auto rows =
        gw::eval::read_per_frame_csv(std::string(gw::fuzz::as_text(data, size)), "fuzz.csv");
    (void)gw::eval::per_frame_csv(rows);  // what was read writes back
  });
  return 0;
}
