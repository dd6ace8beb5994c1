// The CommonRoad importer against the NGSIM samples in ../shared/data/commonroad (read in place,
// never copied), checked against values read from the XML here with tinyxml2, and malformed files.

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "../support/source_dir.hpp"
#include "../support/test_support.hpp"
#include "gw/import/commonroad_import.hpp"
#include "gw/load_error.hpp"

namespace gw::import {

namespace {

namespace fs = std::filesystem;

std::string data_dir() {
  if (const char* d = std::getenv("GW_SHARED_DATA")) return std::string(d) + "/commonroad";
  return gw::test::shared_data_dir() + "/commonroad";  // found by tests/CMakeLists.txt
}

std::string us101() {
  return data_dir() + "/USA_US101-4_1_T-1.xml";
}
std::string lanker() {
  return data_dir() + "/USA_Lanker-1_1_T-1.xml";
}

struct XmlState {
  double x, y, yaw, v;
};

// Obstacle id -> time step -> state, straight from the file (2020a layout).
std::map<long, std::map<long, XmlState>> read_tracks(const std::string& path) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS);
  std::map<long, std::map<long, XmlState>> tracks;
  auto read = [](const tinyxml2::XMLElement* s) {
    const auto* p = s->FirstChildElement("position")->FirstChildElement("point");
    return std::make_pair(
        std::lround(s->FirstChildElement("time")->FirstChildElement("exact")->DoubleText()),
        XmlState{p->FirstChildElement("x")->DoubleText(), p->FirstChildElement("y")->DoubleText(),
                 s->FirstChildElement("orientation")->FirstChildElement("exact")->DoubleText(),
                 s->FirstChildElement("velocity")->FirstChildElement("exact")->DoubleText()});
  };
  for (auto* o = doc.RootElement()->FirstChildElement("dynamicObstacle"); o;
       o = o->NextSiblingElement("dynamicObstacle")) {
    auto& t = tracks[o->Int64Attribute("id")];
    t.insert(read(o->FirstChildElement("initialState")));
    for (auto* s = o->FirstChildElement("trajectory")->FirstChildElement("state"); s;
         s = s->NextSiblingElement("state"))
      t.insert(read(s));
  }
  return tracks;
}

class CommonRoadSamples : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(us101()) || !fs::exists(lanker()))
      GTEST_SKIP() << "the CommonRoad samples are not in " << data_dir();
  }
};

// In a folder of this process's own, so that two test runs at once do not collide.
std::string write_temp(const std::string& name, const std::string& text) {
  static const test::TempDir dir;
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path, CommonRoadOptions o = {}) {
  ImportReport r;
  try {
    import_commonroad(path, o, r);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_F(CommonRoadSamples, PlanningProblemWithoutATrackGivesOneFrameWithEveryObstacle) {
  ImportReport report;
  const Scene s = import_commonroad(us101(), {}, report);
  ASSERT_EQ(s.frames.size(), 1u);
  const Frame& f = s.frames[0];
  EXPECT_DOUBLE_EQ(f.ego.pose.x, 0.0);
  EXPECT_DOUBLE_EQ(f.ego.pose.yaw, -0.76501);
  EXPECT_NEAR(std::hypot(f.ego.vx, f.ego.vy), 5.331, 1e-12);
  EXPECT_TRUE(f.ego.future.empty());
  const auto tracks = read_tracks(us101());
  ASSERT_EQ(tracks.size(), 22u);
  EXPECT_EQ(f.agents.size(), 22u);
  for (const AgentState& a : f.agents) {
    const auto& t = tracks.at(static_cast<long>(a.id));
    const XmlState& x0 = t.at(0);
    EXPECT_DOUBLE_EQ(a.pose.x, x0.x);
    EXPECT_DOUBLE_EQ(a.pose.y, x0.y);
    EXPECT_DOUBLE_EQ(a.pose.yaw, x0.yaw);
    EXPECT_NEAR(a.vx, x0.v * std::cos(x0.yaw), 1e-12);
    EXPECT_NEAR(a.vy, x0.v * std::sin(x0.yaw), 1e-12);
    // Future: every fifth step (0.5 s of 0.1 s steps) while the track lasts, at most 12.
    std::size_t expected = 0;
    while (expected < 12 && t.count(5 * static_cast<long>(expected + 1))) ++expected;
    ASSERT_EQ(a.future.size(), expected) << a.id;
    for (std::size_t j = 0; j < expected; ++j) {
      EXPECT_DOUBLE_EQ(a.future[j].x, t.at(5 * static_cast<long>(j + 1)).x);
      EXPECT_DOUBLE_EQ(a.future[j].yaw, t.at(5 * static_cast<long>(j + 1)).yaw);
    }
  }
  EXPECT_NE(report.lines[1].find("no recorded track"), std::string::npos);
}

TEST_F(CommonRoadSamples, AChosenObstacleBecomesTheEgoWithItsTrackAsGroundTruth) {
  CommonRoadOptions o;
  o.ego_obstacle = 373;
  ImportReport report;
  const Scene s = import_commonroad(us101(), o, report);
  const auto tracks = read_tracks(us101());
  const auto& t = tracks.at(373);
  const std::size_t frames = static_cast<std::size_t>(t.rbegin()->first / 5 + 1);
  ASSERT_EQ(s.frames.size(), frames);
  for (std::size_t k = 0; k < frames; ++k) {
    const Frame& f = s.frames[k];
    EXPECT_DOUBLE_EQ(f.timestamp, 0.5 * static_cast<double>(k));
    EXPECT_DOUBLE_EQ(f.ego.pose.x, t.at(5 * static_cast<long>(k)).x);
    EXPECT_EQ(f.find_agent(373), nullptr);  // the ego is not also an agent
    EXPECT_EQ(f.ego.future.size(), std::min<std::size_t>(12, frames - 1 - k));
  }
  EXPECT_DOUBLE_EQ(s.ego_size.length, 4.7244);
  EXPECT_DOUBLE_EQ(s.ego_size.width, 2.1031);
}

TEST_F(CommonRoadSamples, LaneletsGiveCentreLinesAndEachBoundOnce) {
  ImportReport report;
  const Scene s = import_commonroad(lanker(), {}, report);  // the 2018b <obstacle> layout
  int centre = 0, lines = 0;
  for (const MapElement& m : s.map) {
    centre += m.type == MapElementType::LaneCenterline;
    lines += m.type == MapElementType::LaneDivider || m.type == MapElementType::RoadBoundary;
  }
  EXPECT_EQ(centre, 91);
  EXPECT_LT(lines, 2 * 91);  // shared bounds of adjacent lanelets appear once
  EXPECT_GT(lines, 91);
  EXPECT_EQ(s.frames[0].agents.size(), 24u);

  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(lanker().c_str()), tinyxml2::XML_SUCCESS);
  const auto* l = doc.RootElement()->FirstChildElement("lanelet");
  const auto* lp = l->FirstChildElement("leftBound")->FirstChildElement("point");
  const auto* rp = l->FirstChildElement("rightBound")->FirstChildElement("point");
  const double cx =
      0.5 * (lp->FirstChildElement("x")->DoubleText() + rp->FirstChildElement("x")->DoubleText());
  EXPECT_NEAR(s.map[0].points[0].x, cx, 1e-9);  // the first lanelet's centre-line comes first
}

TEST(CommonRoadErrors, MalformedFilesNameTheFileAndField) {
  const std::string truncated = write_temp("gw_truncated.xml", "<commonRoad timeStepSize=\"0.1\">");
  EXPECT_NE(error_of(truncated).find("gw_truncated.xml: not well-formed XML"), std::string::npos)
      << error_of(truncated);
  const std::string root = write_temp("gw_root.xml", "<scenario/>");
  EXPECT_NE(error_of(root).find("root: expected a <commonRoad>"), std::string::npos);
  const std::string step = write_temp("gw_step.xml", "<commonRoad/>");
  EXPECT_NE(error_of(step).find("commonRoad.timeStepSize: missing"), std::string::npos);
  const std::string odd = write_temp("gw_odd.xml", "<commonRoad timeStepSize=\"0.3\"/>");
  EXPECT_NE(error_of(odd).find("is not a multiple of the time step"), std::string::npos);
  const std::string bad_number = write_temp(
      "gw_number.xml",
      "<commonRoad timeStepSize=\"0.1\"><dynamicObstacle id=\"4\"><type>car</type><shape>"
      "<rectangle><length>4x</length><width>2</width></rectangle></shape></dynamicObstacle>"
      "</commonRoad>");
  EXPECT_NE(
      error_of(bad_number)
          .find("dynamicObstacle[id=4].shape.rectangle.length: expected a number, found '4x'"),
      std::string::npos)
      << error_of(bad_number);
  const std::string no_problem =
      write_temp("gw_noproblem.xml", "<commonRoad timeStepSize=\"0.1\"/>");
  EXPECT_NE(error_of(no_problem).find("planningProblem: missing"), std::string::npos);
  CommonRoadOptions o;
  o.ego_obstacle = 99;
  EXPECT_NE(error_of(no_problem, o).find("--ego: no dynamic obstacle with id 99"),
            std::string::npos);
  for (const auto& p : {truncated, root, step, odd, bad_number, no_problem}) fs::remove(p);
}

// An importer writes a scene that `info` accepts, or fails with one line: absurd time steps and
// ids that int64 cannot hold used to import (the ids clamped into false duplicates).
TEST(CommonRoadErrors, AbsurdTimeStepsAndOverflowingIdsAreRefused) {
  const auto obstacle = [](const char* id, const char* time) {
    return std::string("<dynamicObstacle id=\"") + id +
           "\"><type>car</type><shape><rectangle><length>4</length><width>2</width></rectangle>"
           "</shape><initialState><position><point><x>0</x><y>0</y></point></position>"
           "<orientation><exact>0</exact></orientation><time><exact>" +
           time + "</exact></time></initialState></dynamicObstacle>";
  };
  for (const char* t : {"1e19", "1e300"}) {
    const std::string path = write_temp(
        "gw_time.xml", "<commonRoad timeStepSize=\"0.1\">" + obstacle("4", t) + "</commonRoad>");
    EXPECT_NE(error_of(path).find("initialState.time: expected a whole time step in [0, 1e7]"),
              std::string::npos)
        << error_of(path);
  }
  const std::string ids = write_temp(
      "gw_ids.xml", "<commonRoad timeStepSize=\"0.1\">" + obstacle("99999999999999999999", "0") +
                        obstacle("99999999999999999998", "0") + "</commonRoad>");
  EXPECT_NE(error_of(ids).find(".id: expected an integer id of at most 19 digits"),
            std::string::npos)
      << error_of(ids);
}

namespace {

// A car (obstacle 4, the ego) driving 30 steps of 0.1 s along two lanelets: lanelet 1 has a stop
// line that refers to light 7, lanelet 2 refers to it itself; light 7 (unless `light` replaces it)
// is red for 10 steps, green for 10, yellow for 5, offset by 3.
std::string signal_scenario(const std::string& light = "") {
  std::string track;
  for (int t = 1; t <= 30; ++t) {
    track += "<state><position><point><x>" + std::to_string(t) +
             "</x><y>0</y></point></position><orientation><exact>0</exact></orientation><time>"
             "<exact>" +
             std::to_string(t) +
             "</exact></time><velocity><exact>10</exact>"
             "</velocity></state>";
  }
  const auto lanelet = [](int id, double y, const std::string& extra) {
    const auto pt = [](double x, double py) {
      return "<point><x>" + std::to_string(x) + "</x><y>" + std::to_string(py) + "</y></point>";
    };
    return "<lanelet id=\"" + std::to_string(id) + "\"><leftBound>" + pt(0, y + 1.75) +
           pt(50, y + 1.75) + "</leftBound><rightBound>" + pt(0, y - 1.75) + pt(50, y - 1.75) +
           "</rightBound>" + extra + "</lanelet>";
  };
  const std::string stop =
      "<stopLine><point><x>40</x><y>1.75</y></point><point><x>40</x><y>-1.75</y></point>"
      "<lineMarking>solid</lineMarking><trafficLightRef ref=\"7\"/></stopLine>";
  const std::string default_light =
      "<trafficLight id=\"7\"><cycle><cycleElement><duration>10</duration><color>red</color>"
      "</cycleElement><cycleElement><duration>10</duration><color>green</color></cycleElement>"
      "<cycleElement><duration>5</duration><color>yellow</color></cycleElement>"
      "<timeOffset>3</timeOffset></cycle><active>true</active></trafficLight>";
  return "<commonRoad timeStepSize=\"0.1\">" + lanelet(1, 0, stop) +
         lanelet(2, 3.5, "<trafficLightRef ref=\"7\"/>") + (light.empty() ? default_light : light) +
         "<dynamicObstacle id=\"4\"><type>car</type><shape><rectangle><length>4</length><width>2"
         "</width></rectangle></shape><initialState><position><point><x>0</x><y>0</y></point>"
         "</position><orientation><exact>0</exact></orientation><time><exact>0</exact></time>"
         "<velocity><exact>10</exact></velocity></initialState><trajectory>" +
         track + "</trajectory></dynamicObstacle></commonRoad>";
}

Scene import_signal_scenario(const std::string& light, ImportReport& r) {
  CommonRoadOptions o;
  o.ego_obstacle = 4;
  const std::string xml = signal_scenario(light);
  return import_commonroad_xml(xml, "signals.xml", o, r);
}

}  // namespace

// A third lanelet beside lanelet 1, in the other direction, with a speed-limit sign; `sign` and
// `direction` may be spoiled.
static std::string road_extra(const std::string& direction, const std::string& value) {
  return "<lanelet id=\"3\"><leftBound><point><x>50</x><y>-5.25</y></point><point><x>0</x>"
         "<y>-5.25</y></point></leftBound><rightBound><point><x>50</x><y>-1.75</y></point><point>"
         "<x>0</x><y>-1.75</y></point></rightBound><adjacentLeft ref=\"1\" drivingDir=\"" +
         direction +
         "\"/><trafficSignRef ref=\"9\"/></lanelet><trafficSign id=\"9\">"
         "<trafficSignElement><trafficSignID>R2-1</trafficSignID><additionalValue>" +
         value + "</additionalValue></trafficSignElement></trafficSign>";
}

TEST(CommonRoadRoad, LaneletsBecomeLanesWithAdjacencyAndSpeedLimits) {
  ImportReport r;
  CommonRoadOptions o;
  o.ego_obstacle = 4;
  const Scene s =
      import_commonroad_xml(signal_scenario(road_extra("opposite", "13.9")), "road.xml", o, r);
  ASSERT_EQ(s.lanes.size(), 3u);
  ASSERT_EQ(s.drivable_area.size(), 3u);
  // Lanelet ids 1-3 are also map element ids here: the lanes are 1000001-1000003.
  const std::int64_t shift = 1'000'000;
  const Lane* third = s.find_lane(shift + 3);
  ASSERT_NE(third, nullptr);
  ASSERT_TRUE(third->left.has_value());
  EXPECT_EQ(third->left->id, shift + 1);
  EXPECT_FALSE(third->left->same_direction);
  ASSERT_TRUE(third->speed_limit.has_value());
  EXPECT_DOUBLE_EQ(*third->speed_limit, 13.9);
  EXPECT_EQ(s.route, (std::vector<std::int64_t>{shift + 1}));  // the ego stays in lanelet 1
  bool reported = false;
  for (const auto& line : r.lines) reported = reported || line.find("ids + 1000000") != line.npos;
  EXPECT_TRUE(reported);
}

TEST(CommonRoadRoad, ABadDrivingDirectionOrSpeedLimitIsNamed) {
  CommonRoadOptions o;
  o.ego_obstacle = 4;
  ImportReport r;
  test::expect_load_error(
      [&] {
        import_commonroad_xml(signal_scenario(road_extra("sideways", "13.9")), "road.xml", o, r);
      },
      "lanelet[id=3].adjacentLeft.drivingDir", "expected \"same\" or \"opposite\"");
  test::expect_load_error(
      [&] { import_commonroad_xml(signal_scenario(road_extra("same", "-5")), "road.xml", o, r); },
      "trafficSign[id=9].trafficSignElement.additionalValue",
      "expected a speed limit in (0, 1000] m/s");
}

TEST(CommonRoadSignals, ALightsCycleBecomesAStateEveryFrameOnTheElementsItControls) {
  ImportReport r;
  const Scene s = import_signal_scenario("", r);
  ASSERT_EQ(s.frames.size(), 7u);  // steps 0, 5, ..., 30
  std::int64_t stop_line = -1, lane2 = -1;
  for (const MapElement& m : s.map) {
    if (m.type == MapElementType::StopLine) stop_line = m.id;
  }
  int centre_lines = 0;
  for (const MapElement& m : s.map) {
    if (m.type == MapElementType::LaneCenterline && centre_lines++ == 1) lane2 = m.id;
  }
  ASSERT_GE(stop_line, 0);
  ASSERT_GE(lane2, 0);
  // (step - 3) mod 25: red below 10, green below 20, yellow below 25.
  const SignalState expected[] = {SignalState::Yellow, SignalState::Red,   SignalState::Red,
                                  SignalState::Green,  SignalState::Green, SignalState::Yellow,
                                  SignalState::Red};
  for (std::size_t k = 0; k < s.frames.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const Frame& f = s.frames[k];
    // The two elements, and the two lanes of the lanelets that refer to the light (the driving
    // score's red lanes).
    ASSERT_EQ(f.signals.size(), 4u);
    ASSERT_TRUE(f.find_signal(stop_line));
    ASSERT_TRUE(f.find_signal(lane2));
    EXPECT_EQ(f.find_signal(stop_line)->state, expected[k]);
    EXPECT_EQ(f.find_signal(lane2)->state, expected[k]);
    int on_lanes = 0;
    for (const Signal& sig : f.signals) {
      if (!s.find_lane(sig.map_id)) continue;
      ++on_lanes;
      EXPECT_EQ(sig.state, expected[k]);
    }
    EXPECT_EQ(on_lanes, 2);
  }
  bool reported = false;
  for (const auto& line : r.lines)
    reported = reported || line.find("1 traffic lights") != line.npos;
  EXPECT_TRUE(reported);
}

TEST(CommonRoadSignals, InactiveLightsAndBadCyclesAreNamed) {
  ImportReport r;
  const Scene off = import_signal_scenario(
      "<trafficLight id=\"7\"><cycle><cycleElement><duration>5</duration><color>red</color>"
      "</cycleElement></cycle><active>false</active></trafficLight>",
      r);
  for (const Frame& f : off.frames) EXPECT_TRUE(f.signals.empty());
  const auto error = [](const std::string& light) {
    ImportReport ignored;
    try {
      import_signal_scenario(light, ignored);
    } catch (const LoadError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("<trafficLight id=\"7\"><cycle><cycleElement><duration>5</duration><color>"
                  "purple</color></cycleElement></cycle></trafficLight>")
                .find("signals.xml: trafficLight[id=7].cycle.cycleElement[0].color: unknown "
                      "colour 'purple'"),
            std::string::npos);
  EXPECT_NE(error("<trafficLight id=\"7\"><cycle><cycleElement><duration>0</duration><color>"
                  "red</color></cycleElement></cycle></trafficLight>")
                .find("cycleElement[0].duration: expected a whole number of time steps"),
            std::string::npos);
  EXPECT_NE(error("<trafficLight id=\"7\"><cycle></cycle></trafficLight>")
                .find("trafficLight[id=7].cycle: expected at least one <cycleElement>"),
            std::string::npos);
  EXPECT_NE(error("<trafficLight id=\"7\"><cycle><cycleElement><duration>5</duration><color>"
                  "red</color></cycleElement><timeOffset>2.5</timeOffset></cycle></trafficLight>")
                .find("trafficLight[id=7].cycle.timeOffset: expected a whole number of time steps"),
            std::string::npos);
  ImportReport r2;
  CommonRoadOptions o;
  o.ego_obstacle = 4;
  std::string bad_ref = signal_scenario();
  const std::string lane_ref = "<trafficLightRef ref=\"7\"/></lanelet>";
  bad_ref.replace(bad_ref.find(lane_ref), lane_ref.size(),
                  "<trafficLightRef ref=\"x\"/></lanelet>");
  try {
    import_commonroad_xml(bad_ref, "signals.xml", o, r2);
    ADD_FAILURE() << "a non-integer trafficLightRef was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "signals.xml: lanelet[id=2].trafficLightRef.ref: expected an integer attribute"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace gw::import
