#include "gw/model/model_config.hpp"

#include <nlohmann/json.hpp>

#include "gw/load_error.hpp"

namespace gw::model {

std::string_view to_string(Solver s) {
  return s == Solver::Euler ? "euler" : "heun";
}
std::string_view to_string(NeighbourStrategy s) {
  return s == NeighbourStrategy::Radius ? "radius" : "nearest";
}
std::string_view to_string(GraphStructure g) {
  return g == GraphStructure::Star ? "star" : "full";
}

std::optional<Solver> parse_solver(std::string_view s) {
  if (s == "euler") return Solver::Euler;
  if (s == "heun") return Solver::Heun;
  return std::nullopt;
}
std::optional<NeighbourStrategy> parse_strategy(std::string_view s) {
  if (s == "radius") return NeighbourStrategy::Radius;
  if (s == "nearest") return NeighbourStrategy::Nearest;
  return std::nullopt;
}
std::optional<GraphStructure> parse_graph(std::string_view s) {
  if (s == "star") return GraphStructure::Star;
  if (s == "full") return GraphStructure::Full;
  return std::nullopt;
}

std::string InferenceSettings::problem() const {
  if (K < 1 || K > 256) return "K must be in [1, 256]";
  if (!(tau > 0 && tau <= 200)) return "tau must be in (0, 200] m";
  if (S < 1 || S > 64) return "steps must be in [1, 64]";
  return "";
}

ModelConfig parse_model_config(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw LoadError(file, "__metadata__.config", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw LoadError(file, "__metadata__.config", "expected a JSON object");
  auto integer = [&](const char* key, int lo, int hi) {
    if (!j.contains(key) || !j[key].is_number_integer()) {
      throw LoadError(file, std::string("__metadata__.config.") + key, "missing or not an integer");
    }
    const auto v = j[key].get<std::int64_t>();
    if (v < lo || v > hi) {
      throw LoadError(file, std::string("__metadata__.config.") + key,
                      "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], found " + std::to_string(v));
    }
    return static_cast<int>(v);
  };
  auto text_field = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_string()) {
      throw LoadError(file, std::string("__metadata__.config.") + key, "missing or not a string");
    }
    return j[key].get<std::string>();
  };
  ModelConfig c;
  c.arch.C = integer("C", 2, 4096);
  c.arch.heads = integer("heads", 1, 64);
  if (c.arch.C % c.arch.heads != 0 || c.arch.C % 2 != 0) {
    throw LoadError(file, "__metadata__.config.heads", "C must be even and divisible by heads");
  }
  c.arch.M = integer("M", 1, 64);
  c.arch.M_ego = integer("M_ego", 1, 64);
  c.arch.T = integer("T", 1, 200);
  c.arch.L = integer("L", 1, 64);
  c.arch.map_points = integer("map_points", 2, 256);
  // Module ablations; weight files written before they existed have both modules.
  auto flag = [&](const char* key, bool absent) {
    if (!j.contains(key)) return absent;
    if (!j[key].is_boolean()) {
      throw LoadError(file, std::string("__metadata__.config.") + key, "expected true or false");
    }
    return j[key].get<bool>();
  };
  c.arch.ecig = flag("ecig", true);
  c.arch.wscp = flag("wscp", true);
  c.arch.velocity_prior = flag("velocity_prior", false);
  if (j.contains("step_seconds")) {
    if (!j["step_seconds"].is_number() || !(j["step_seconds"].get<double>() > 0) ||
        j["step_seconds"].get<double>() > 60) {
      throw LoadError(file, "__metadata__.config.step_seconds", "expected a number in (0, 60]");
    }
    c.arch.step_seconds = j["step_seconds"].get<float>();
  }
  c.defaults.K = integer("K", 1, 256);
  c.defaults.S = integer("S", 1, 64);
  if (!j.contains("tau") || !j["tau"].is_number()) {
    throw LoadError(file, "__metadata__.config.tau", "missing or not a number");
  }
  c.defaults.tau = j["tau"].get<float>();
  const std::string solver = text_field("solver"), strategy = text_field("strategy"),
                    graph = text_field("graph");
  if (!parse_solver(solver))
    throw LoadError(file, "__metadata__.config.solver", "expected euler or heun, found " + solver);
  if (!parse_strategy(strategy)) {
    throw LoadError(file, "__metadata__.config.strategy",
                    "expected radius or nearest, found " + strategy);
  }
  if (!parse_graph(graph))
    throw LoadError(file, "__metadata__.config.graph", "expected star or full, found " + graph);
  c.defaults.solver = *parse_solver(solver);
  c.defaults.strategy = *parse_strategy(strategy);
  c.defaults.graph = *parse_graph(graph);
  if (auto p = c.defaults.problem(); !p.empty()) throw LoadError(file, "__metadata__.config", p);
  return c;
}

}  // namespace gw::model
