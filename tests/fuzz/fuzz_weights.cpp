// The weight loader (format tag, configuration, every tensor's name, shape and dtype) on
// arbitrary bytes.
#include <Eigen/Core>

#include "fuzz_input.hpp"
#include "gw/model/model_weights.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Eigen::setNbThreads(1);
  gw::fuzz::expect_load_error_or_success([&] {
    const auto file = gw::SafeTensorsFile::parse(
        gw::FileBytes::of("fuzz.safetensors", gw::fuzz::as_text(data, size)));
    (void)gw::model::ModelWeights::from_file(file);
  });
  return 0;
}
