#include "gw/model/model_summary.hpp"

namespace gw::model {

std::string model_summary(const ModelWeights& w) {
  const auto get = [&](const char* key) {
    const auto it = w.metadata.find(key);
    return it == w.metadata.end() ? std::string() : it->second;
  };
  if (const std::string s = get("summary"); !s.empty()) return s;
  std::string out =
      get("variant").empty() ? "weights without a training summary" : "variant " + get("variant");
  if (const std::string seed = get("training_seed"); !seed.empty()) out += ", seed " + seed;
  if (const std::string corpus = get("corpus"); !corpus.empty()) out += ", trained on " + corpus;
  return out + " (gwdebug info prints the rest)";
}

}  // namespace gw::model
