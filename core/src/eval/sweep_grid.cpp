#include "gw/eval/sweep_grid.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace gw::eval {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

int parse_int(const std::string& key, const std::string& v) {
  int x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec != std::errc() || end != v.data() + v.size())
    throw std::invalid_argument("grid: " + key + ": '" + v + "' is not an integer");
  return x;
}

float parse_float(const std::string& key, const std::string& v) {
  std::size_t used = 0;
  float x = 0;
  try {
    x = std::stof(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty() || !std::isfinite(x))
    throw std::invalid_argument("grid: " + key + ": '" + v + "' is not a number");
  return x;
}

using Setter = std::function<void(model::InferenceSettings&, const std::string&)>;

Setter setter_for(const std::string& key) {
  if (key == "tau") return [key](auto& s, const std::string& v) { s.tau = parse_float(key, v); };
  if (key == "K") return [key](auto& s, const std::string& v) { s.K = parse_int(key, v); };
  if (key == "S") return [key](auto& s, const std::string& v) { s.S = parse_int(key, v); };
  if (key == "solver") {
    return [](auto& s, const std::string& v) {
      auto p = model::parse_solver(v);
      if (!p)
        throw std::invalid_argument("grid: solver: expected euler or heun, found '" + v + "'");
      s.solver = *p;
    };
  }
  if (key == "strategy") {
    return [](auto& s, const std::string& v) {
      auto p = model::parse_strategy(v);
      if (!p) {
        throw std::invalid_argument("grid: strategy: expected radius or nearest, found '" + v +
                                    "'");
      }
      s.strategy = *p;
    };
  }
  if (key == "graph") {
    return [](auto& s, const std::string& v) {
      auto p = model::parse_graph(v);
      if (!p) throw std::invalid_argument("grid: graph: expected star or full, found '" + v + "'");
      s.graph = *p;
    };
  }
  if (key == "static") {
    return [](auto& s, const std::string& v) {
      if (v != "keep" && v != "ignore")
        throw std::invalid_argument("grid: static: expected keep or ignore, found '" + v + "'");
      s.ignore_static = v == "ignore";
    };
  }
  if (key == "min_score") {
    return [key](auto& s, const std::string& v) { s.min_score = parse_float(key, v); };
  }
  throw std::invalid_argument("grid: unknown key '" + key +
                              "' (expected tau, K, S, solver, strategy, graph, static, min_score)");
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
  std::string grid = text;
  const std::string flag = "ignore_static";
  if (const auto at = grid.find(flag); at != std::string::npos) {
    grid.replace(at, flag.size(), "static=ignore");
  } else {
    grid += " static=keep";
  }
  if (grid.find("min_score=") == std::string::npos) grid += " min_score=0";
  const std::vector<SweepPoint> points = expand_grid(grid, base);
  if (points.size() != 1) throw std::invalid_argument("settings: one value per key expected");
  return points.front().settings;
}

}  // namespace gw::eval
