#pragma once

#include <imgui.h>

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

// Where named widgets were drawn in the last frame and a few values panels know, for scripted
// tests of the real window (gwdebug --state-file): a test clicks "parameters/K" or "sweep/cell/6/1"
// by its rectangle, not by a pixel position that moves with the layout. Off, and free, unless the
// host enables it.
namespace gw::viewer::probe {

void enable(bool on);
bool enabled();
void begin_frame();  // forgets the last frame's notes

// The last ImGui item's rectangle, under `name`.
void item(std::string_view name);
void rect(std::string_view name, ImVec2 min, ImVec2 max);
// A value a panel knows ("sweep": "running").
void value(std::string_view name, nlohmann::json v);

// {"items": {name: [x0, y0, x1, y1]}, "values": {name: value}} of the frame so far.
nlohmann::json notes();

}  // namespace gw::viewer::probe
