#pragma once

// Helpers shared by the tests: a small valid scene, temporary directories, file I/O.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "gw/load_error.hpp"
#include "gw/scene.hpp"

// A test whose work the Release tree checks and the sanitizer tree only repeats more slowly
// (statistics of generated corpora, byte-for-byte outputs): skipped there, saying so.
#ifdef GW_SANITIZED_BUILD
#define GW_SKIP_IN_SANITIZER_TREE() GTEST_SKIP() << "checked in the Release tree"
#else
#define GW_SKIP_IN_SANITIZER_TREE() static_cast<void>(0)
#endif

namespace gw::test {

// Two frames, two agents, one map element of each type: every field the format has.
inline Scene small_scene() {
  Scene s;
  s.name = "small";
  s.description = "hand-made test scene";
  s.source = "test";
  s.period = 0.5;
  s.future_steps = 3;
  s.map = {{0, MapElementType::LaneCenterline, {{0, 0}, {50, 0}}},
           {1, MapElementType::LaneDivider, {{0, 1.75}, {50, 1.75}}},
           {2, MapElementType::RoadBoundary, {{0, -1.75}, {50, -1.75}}},
           {3, MapElementType::Crosswalk, {{20, -2}, {24, -2}, {24, 2}, {20, 2}}},
           {4, MapElementType::StopLine, {{18, -1.75}, {18, 1.75}}}};
  for (int k = 0; k < 2; ++k) {
    Frame f;
    f.timestamp = 0.5 * k;
    f.command = Command::Straight;
    f.ego.pose = {5.0 * k, 0, 0};
    f.ego.vx = 10;
    f.ego.future = {{5.0 * k + 5, 0, 0}, {5.0 * k + 10, 0, 0}};
    AgentState car;
    car.id = 7;
    car.cls = AgentClass::Car;
    car.size = {4.5, 1.9, 1.6};
    car.pose = {15.0 + 4 * k, 3.5, 0.01};
    car.vx = 8;
    car.future = {{19.0 + 4 * k, 3.5, 0.01}};
    AgentState ped;
    ped.id = 9;
    ped.cls = AgentClass::Pedestrian;
    ped.size = {0.6, 0.6, 1.7};
    ped.pose = {22, -3.0 + 0.7 * k, 1.57};
    ped.vy = 1.4;
    ped.score = 0.8;
    f.agents = {car, ped};
    f.signals = {{4, k == 0 ? SignalState::Red : SignalState::Green}};
    s.frames.push_back(f);
  }
  return s;
}

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("gwtest-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::filesystem::path path_;
};

inline std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << bytes;
}

// Runs fn and expects a LoadError whose field contains `field` and whose message contains
// `message` (either may be empty to skip that check).
inline void expect_load_error(const std::function<void()>& fn, const std::string& field,
                              const std::string& message) {
  try {
    fn();
    ADD_FAILURE() << "expected a LoadError for field '" << field << "'";
  } catch (const LoadError& e) {
    EXPECT_NE(e.field().find(field), std::string::npos)
        << "field was: " << e.field() << " (" << e.what() << ")";
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
        << "message was: " << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "message must be one line";
  }
}

}  // namespace gw::test
