#include "run_summary_cache.hpp"

#include <optional>
#include <string>

namespace gw::viewer {

const closedloop::RunSummary* cached_run_summary(const Scene& scene) {
  static const Scene* seen = nullptr;
  static std::string provenance;
  static std::optional<closedloop::RunSummary> summary;
  if (seen != &scene || provenance != scene.provenance) {
    seen = &scene;
    provenance = scene.provenance;
    summary = closedloop::run_summary(scene);
  }
  return summary ? &*summary : nullptr;
}

}  // namespace gw::viewer
