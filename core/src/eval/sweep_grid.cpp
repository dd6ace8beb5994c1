#include "gw/eval/sweep_grid.hpp"

#include <functional>
#include <sstream>
#include <stdexcept>

#include "gw/settings/settings_io.hpp"

namespace gw::eval {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

using Setter = std::function<void(model::InferenceSettings&, const std::string&)>;

Setter setter_for(const std::string& key) {
  const settings::SettingInfo* info = settings::find_grid_key(key);
  if (!info) {
    std::string keys;
    for (const settings::SettingInfo& s : settings::kSettings) {
      if (!s.grid.empty()) keys += (keys.empty() ? "" : ", ") + std::string(s.grid);
    }
    throw std::invalid_argument("grid: unknown key '" + key + "' (expected " + keys + ")");
  }
  return [info, key](model::InferenceSettings& s, const std::string& v) {
    try {
      settings::set_from_text(s, *info, v);
    } catch (const std::invalid_argument& e) {
      // The message names the setting; the user wrote its grid key.
      const std::string what = e.what();
      throw std::invalid_argument("grid: " + key + what.substr(info->name.size()));
    }
  };
}

}  // namespace

std::vector<SweepPoint> expand_grid(const std::string& grid, const model::InferenceSettings& base) {
  struct Axis {
    std::string key;
    std::vector<std::string> values;
    Setter set;
  };
  std::vector<Axis> axes;
  std::istringstream in(grid);
  std::string term;
  while (in >> term) {
    const auto eq = term.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == term.size())
      throw std::invalid_argument("grid: '" + term + "': expected KEY=V1,V2,...");
    Axis a{term.substr(0, eq), split(term.substr(eq + 1), ','), {}};
    a.set = setter_for(a.key);
    for (const Axis& other : axes) {
      if (other.key == a.key) throw std::invalid_argument("grid: " + a.key + " given twice");
    }
    for (const std::string& v : a.values) {
      if (v.empty()) throw std::invalid_argument("grid: " + a.key + ": empty value");
    }
    axes.push_back(std::move(a));
  }
  if (axes.empty()) throw std::invalid_argument("grid: empty (expected e.g. \"tau=5,10 K=4,8\")");
  std::vector<SweepPoint> points{{"", base}};
  for (const Axis& a : axes) {
    std::vector<SweepPoint> grown;
    for (const SweepPoint& p : points) {
      for (const std::string& v : a.values) {
        SweepPoint q = p;
        a.set(q.settings, v);
        q.label += (q.label.empty() ? "" : " ") + a.key + "=" + v;
        grown.push_back(std::move(q));
      }
    }
    points = std::move(grown);
  }
  for (const SweepPoint& p : points) {
    if (auto problem = p.settings.problem(); !problem.empty())
      throw std::invalid_argument("grid: " + p.label + ": " + problem);
  }
  return points;
}

model::InferenceSettings described_settings(const std::string& text,
                                            const model::InferenceSettings& base) {
  return settings::parse_settings_text(text, base);
}

}  // namespace gw::eval
