// The scene reader with validation, on arbitrary bytes; a scene that loads is also written back
// and summarised (the provenance round trip once overflowed the stack on deep JSON).
#include "fuzz_input.hpp"
#include "gw/scene_io.hpp"
#include "gw/scene_summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gw::fuzz::expect_load_error_or_success([&] {
    const gw::Scene scene =
        gw::parse_scene_json(gw::fuzz::as_text(data, size), "fuzz.gwscene.json");
    const std::string json = gw::scene_to_json(scene, "");
    const gw::Scene again = gw::parse_scene_json(json, "round-trip.gwscene.json");
    if (again.frames.size() != scene.frames.size() || again.map.size() != scene.map.size()) {
      std::fprintf(stderr, "the written scene does not read back the same\n");
      std::abort();
    }
    (void)gw::summarize_scene(scene);
  });
  return 0;
}
