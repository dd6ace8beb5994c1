// The CommonRoad importer on arbitrary bytes; a scene it makes must pass the scene reader (an
// importer either writes a scene that `gwdebug info` accepts, or fails with one line).
#include "fuzz_input.hpp"
#include "gw/import/commonroad_import.hpp"
#include "gw/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gw::fuzz::expect_load_error_or_success([&] {
    gw::import::ImportReport report;
    const gw::Scene scene = gw::import::import_commonroad_xml(
        gw::fuzz::as_text(data, size), "fuzz.xml", gw::import::CommonRoadOptions{}, report);
    const std::string json = gw::scene_to_json(scene, "");
    try {
      (void)gw::parse_scene_json(json, "imported.gwscene.json");
    } catch (const gw::LoadError& e) {
      std::fprintf(stderr, "the imported scene does not load: %s\n", e.what());
      std::abort();
    }
  });
  return 0;
}
