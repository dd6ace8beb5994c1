#include "ui_probe.hpp"

namespace gw::viewer::probe {

namespace {

struct Notes {
  bool on = false;
  nlohmann::json items = nlohmann::json::object(), values = nlohmann::json::object();
};

Notes& notes_of_this_frame() {
  static Notes n;
  return n;
}

}  // namespace

void enable(bool on) {
  notes_of_this_frame().on = on;
}

bool enabled() {
  return notes_of_this_frame().on;
}

void begin_frame() {
  Notes& n = notes_of_this_frame();
  n.items = nlohmann::json::object();
  n.values = nlohmann::json::object();
}

void item(std::string_view name) {
  if (enabled()) rect(name, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

void rect(std::string_view name, ImVec2 min, ImVec2 max) {
  Notes& n = notes_of_this_frame();
  if (n.on) n.items[std::string(name)] = {min.x, min.y, max.x, max.y};
}

void value(std::string_view name, nlohmann::json v) {
  Notes& n = notes_of_this_frame();
  if (n.on) n.values[std::string(name)] = std::move(v);
}

nlohmann::json notes() {
  const Notes& n = notes_of_this_frame();
  return {{"items", n.items}, {"values", n.values}};
}

}  // namespace gw::viewer::probe
