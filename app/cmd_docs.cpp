// gwdebug docs TOPIC: the lists the documentation holds, printed from the code that defines them
// (the settings table, the panel registry, the CSV writers). tools/update-docs.sh writes them into
// the docs between markers, and a test fails when a doc's list differs from the code's.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <type_traits>

#include "commands.hpp"
#include "gw/eval/per_frame_csv.hpp"
#include "gw/eval/report.hpp"
#include "gw/settings/settings_io.hpp"
#include "panel_registry.hpp"
#include "usage_error.hpp"

namespace gw::app {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string joined(std::span<const std::string_view> values, const char* sep) {
  std::string out;
  for (const std::string_view v : values) out += (out.empty() ? "" : sep) + std::string(v);
  return out;
}

const char* type_name(settings::Type t) {
  switch (t) {
    case settings::Type::Int:
      return "integer";
    case settings::Type::Float:
      return "number";
    case settings::Type::Bool:
      return "flag";
    case settings::Type::Enum:
      return "choice";
    case settings::Type::Ids:
      return "track ids";
  }
  return "";
}

std::string settings_table() {
  std::string out =
      "| setting | type | values | default | command line | `--grid` | planner handshake | "
      "used by | what it does |\n|---|---|---|---|---|---|---|---|---|\n";
  const model::InferenceSettings defaults;
  for (const settings::SettingInfo& s : settings::kSettings) {
    std::string values;
    switch (s.type) {
      case settings::Type::Int:
      case settings::Type::Float:
        values = number(s.min) + " … " + number(s.max) +
                 (s.unit.empty() ? "" : " " + std::string(s.unit));
        break;
      case settings::Type::Enum:
        values = joined(s.values, ", ");
        break;
      case settings::Type::Bool:
        values = "`--grid`: " + joined(s.values, ", ");
        break;
      case settings::Type::Ids:
        values = "comma-separated";
        break;
    }
    std::string def = settings::value_text(defaults, s);
    if (s.type == settings::Type::Bool) def = def == s.values[1] ? "on" : "off";
    if (s.type == settings::Type::Ids) def = "none";
    if (s.from_weights) def += " (the weight file's)";
    std::string users;
    if (s.sources & settings::kModel) users = "model";
    if (s.sources & settings::kPlanner) users += std::string(users.empty() ? "" : ", ") + "planner";
    out += "| `" + std::string(s.name) + "` | " + type_name(s.type) + " | " + values + " | " + def +
           " | `" + std::string(s.cli) + "` | " +
           (s.grid.empty() ? std::string("–") : "`" + std::string(s.grid) + "`") + " | `" +
           std::string(s.accept) + "` | " + users + " | " + std::string(s.doc) + " |\n";
  }
  return out;
}

const char* tile_name(viewer::Tile t) {
  switch (t) {
    case viewer::Tile::Scene:
      return "scene view";
    case viewer::Tile::Right:
      return "right";
    case viewer::Tile::FarRight:
      return "far right";
    case viewer::Tile::Timeline:
      return "timeline";
    case viewer::Tile::Tracks:
      return "tracks";
    case viewer::Tile::Bottom1:
      return "bottom 1";
    case viewer::Tile::Bottom2:
      return "bottom 2";
    case viewer::Tile::Bottom3:
      return "bottom 3";
    case viewer::Tile::Bottom4:
      return "bottom 4";
  }
  return "";
}

std::string panel_table() {
  std::string out = "| id (`--panels`) | title | where | shown |\n|---|---|---|---|\n";
  for (const viewer::PanelSpec& p : viewer::make_panels(nullptr)) {
    out += "| `" + p.id + "` | " + p.title + " | " + tile_name(p.tile) + " | " +
           (p.opt_in ? "when asked for" : "by default") + " |\n";
  }
  return out;
}

std::string code_line(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return "`" + out + "`\n";
}

std::string table_columns() {
  std::string header = eval::csv_table({});
  header.resize(header.find('\n'));
  return "`" + header + "`\n";
}

}  // namespace

static std::string docs_text(const std::string& topic) {
  if (topic == "settings") return settings_table();
  if (topic == "panels") return panel_table();
  if (topic == "per-frame-columns") return code_line(eval::per_frame_columns());
  if (topic == "table-columns") return table_columns();
  throw UsageError(
      "docs", "unknown topic '" + topic + "' (settings, panels, per-frame-columns, table-columns)");
}

Action add_docs_command(CLI::App& app) {
  auto topic = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "docs",
      "Print a list the docs hold, from the code that defines it: settings, panels, "
      "per-frame-columns, table-columns (tools/update-docs.sh)");
  cmd->add_option("topic", *topic, "settings | panels | per-frame-columns | table-columns")
      ->required();
  return [topic]() {
    std::cout << docs_text(*topic);
    return 0;
  };
}

}  // namespace gw::app
