// The safetensors reader on arbitrary bytes; every tensor of a file that parses is read in full.
#include "fuzz_input.hpp"
#include "gw/safetensors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gw::fuzz::expect_load_error_or_success([&] {
    const auto file = gw::SafeTensorsFile::parse(
        gw::FileBytes::of("fuzz.safetensors", gw::fuzz::as_text(data, size)));
    for (const gw::TensorView& t : file.tensors()) {
      const std::vector<float> values = t.to_floats();
      if (values.size() != t.numel()) std::abort();
      (void)t.first_non_finite();
      (void)t.shape_string();
    }
  });
  return 0;
}
