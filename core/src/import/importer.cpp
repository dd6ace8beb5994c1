#include "gw/import/importer.hpp"

#include <filesystem>
#include <map>

#include "gw/load_error.hpp"
#include "gw/scene_io.hpp"

namespace gw::import {

int SceneImporter::import_all(const std::vector<std::string>& files, const ImportOptions& o,
                              const std::string& out_dir, std::ostream& log) const {
  std::map<std::string, std::string> written;  // output -> input, in this run
  for (const std::string& f : files) {
    ImportReport report;
    const Scene scene = import_file(f, o, report);
    const std::string out =
        (std::filesystem::path(out_dir) / (scene.name + ".gwscene.json")).string();
    if (const auto it = written.find(out); it != written.end()) {
      throw LoadError(f, "name",
                      "scene name '" + scene.name + "' is also the name of " + it->second +
                          "'s scene in this run; import them into separate folders");
    }
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(out, ec)) && !o.force) {
      throw LoadError(out, "", "already exists (pass --force to replace it)");
    }
    written[out] = f;
    save_scene(scene, out);
    for (const auto& line : report.lines) log << line << "\n";
    log << "  wrote " << out << "\n";
  }
  return 0;
}

}  // namespace gw::import
