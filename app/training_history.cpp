#include "training_history.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "gw/json_input.hpp"

namespace gw::app {

std::string training_history_table(const std::map<std::string, std::string>& metadata) {
  const auto it = metadata.find("history");
  if (it == metadata.end()) return "";
  nlohmann::json h;
  try {
    h = parse_json_input(it->second, "history");
  } catch (const std::exception& e) {
    return "history    unreadable (" + std::string(e.what()) + ")\n";
  }
  if (!h.is_array() || h.empty() || !h.front().is_object())
    return "history    unreadable (expected a list of epochs)\n";
  // The columns: every numeric key of the epochs, in name order.
  std::vector<std::string> columns;
  for (const auto& epoch : h) {
    if (!epoch.is_object()) continue;
    for (const auto& [key, value] : epoch.items()) {
      if (key == "stage" || key == "epoch" || !value.is_number()) continue;
      if (std::find(columns.begin(), columns.end(), key) == columns.end()) columns.push_back(key);
    }
  }
  std::string out =
      "history    per epoch: losses on the training frames, val_* on held-out frames\n  stage "
      "epoch";
  char cell[48];
  for (const std::string& c : columns) {
    std::snprintf(cell, sizeof cell, " %11s", c.c_str());
    out += cell;
  }
  out += "\n";
  for (const auto& epoch : h) {
    if (!epoch.is_object()) continue;
    const auto whole = [&](const char* key) {
      return epoch.contains(key) && epoch[key].is_number_integer()
                 ? std::to_string(epoch[key].get<long long>())
                 : std::string("-");
    };
    std::snprintf(cell, sizeof cell, "  %5s %5s", whole("stage").c_str(), whole("epoch").c_str());
    out += cell;
    for (const std::string& c : columns) {
      if (epoch.contains(c) && epoch[c].is_number()) {
        std::snprintf(cell, sizeof cell, " %11.4g", epoch[c].get<double>());
      } else {
        std::snprintf(cell, sizeof cell, " %11s", "-");
      }
      out += cell;
    }
    out += "\n";
  }
  return out;
}

}  // namespace gw::app
