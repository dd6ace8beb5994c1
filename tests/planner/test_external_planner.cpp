// The external planner's faults, each with a scripted fake planner (fake_planner.py): a clear
// one-line message naming what happened with its last stderr lines, the last good plan kept, and
// a restart that works.

#include <gtest/gtest.h>

#include <chrono>

#include "gw/planner/external_planner.hpp"
#include "gw/scene_io.hpp"
#include "planner_commands.hpp"

namespace gw {

namespace {

using planner::ExternalPlanner;
using planner::FaultKind;
using planner::PlannerFault;

class ExternalPlannerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene = load_scene(test::source_dir() + "/scenes/builtin/highway_cut_in.gwscene.json");
  }
  // The fault a planner in `mode` gives on its first request (or in its constructor).
  PlannerFault fault_of(const std::string& mode, planner::PlannerOptions o = {}) {
    try {
      ExternalPlanner p(test::fake_planner(mode), o);
      p.plan(scene, 10, s);
    } catch (const PlannerFault& f) {
      return f;
    }
    ADD_FAILURE() << mode << ": no fault";
    return PlannerFault(FaultKind::Start, "");
  }
  Scene scene;
  model::InferenceSettings s;
};

TEST_F(ExternalPlannerTest, PlansAndReportsItsHandshake) {
  ExternalPlanner p(test::fake_planner("ok"));
  EXPECT_EQ(p.name(), "fake-ok 1");
  EXPECT_TRUE(p.info().accepts("K"));
  EXPECT_FALSE(p.info().accepts("tau"));
  p.plan(scene, 10, s);
  const auto& d = p.trace().decoded;
  ASSERT_EQ(d.plan_traj.rows(), 2);
  ASSERT_EQ(d.plan_traj.cols(), 24);
  EXPECT_EQ(d.chosen_mode, 0);  // plan_prob 0.7, 0.3
  EXPECT_NEAR(d.plan_prob[1], 0.3f, 1e-6);
  EXPECT_GT(d.plan_traj(0, 22), 5.0f);  // moving forward at the ego's speed
  EXPECT_GE(p.last_reply().compute_ms, 0.0);
  EXPECT_GT(p.replan_ms(), 0.0);
  EXPECT_EQ(p.trace().ecig_attn.size(), 0);  // not sent: stays empty
}

TEST_F(ExternalPlannerTest, ExitDuringTheHandshakeIsAStartFaultWithItsStderr) {
  const PlannerFault f = fault_of("exit-in-handshake");
  EXPECT_EQ(f.kind(), FaultKind::Start);
  EXPECT_NE(std::string(f.what()).find("exited with status 3 during the handshake"),
            std::string::npos)
      << f.what();
  EXPECT_NE(std::string(f.what()).find("cannot load my weights"), std::string::npos) << f.what();
}

TEST_F(ExternalPlannerTest, AProtocolVersionItDoesNotSpeakIsRefusedAtTheHandshake) {
  const PlannerFault f = fault_of("bad-protocol");
  EXPECT_EQ(f.kind(), FaultKind::Start);
  EXPECT_NE(std::string(f.what()).find("gw.protocol"), std::string::npos) << f.what();
}

TEST_F(ExternalPlannerTest, ACommandThatDoesNotExistIsAStartFault) {
  try {
    ExternalPlanner p("/nonexistent/planner --serve");
    FAIL() << "started";
  } catch (const PlannerFault& f) {
    EXPECT_EQ(f.kind(), FaultKind::Start);
    EXPECT_NE(std::string(f.what()).find("exited with status 127"), std::string::npos) << f.what();
  }
}

TEST_F(ExternalPlannerTest, ACrashNamesTheExitAndTheLastStderrLine) {
  const PlannerFault f = fault_of("crash");
  EXPECT_EQ(f.kind(), FaultKind::Exited);
  EXPECT_NE(std::string(f.what()).find("exited with status 139 while planning"), std::string::npos)
      << f.what();
  EXPECT_NE(std::string(f.what()).find("segmentation fault in my_model.forward"),
            std::string::npos);
}

TEST_F(ExternalPlannerTest, AWrongShapeNamesTheTensorAndBothShapes) {
  const PlannerFault f = fault_of("wrong-shape");
  EXPECT_EQ(f.kind(), FaultKind::Protocol);
  EXPECT_NE(std::string(f.what()).find("plan_traj: expected shape [*, 12, 2], found [2, 5, 2]"),
            std::string::npos)
      << f.what();
}

TEST_F(ExternalPlannerTest, ANaNNamesTheElement) {
  const PlannerFault f = fault_of("nan");
  EXPECT_EQ(f.kind(), FaultKind::Protocol);
  EXPECT_NE(std::string(f.what()).find("plan_traj: element [0, 3, 1] is NaN"), std::string::npos)
      << f.what();
}

TEST_F(ExternalPlannerTest, ATruncatedMessageIsAProtocolFault) {
  const PlannerFault f = fault_of("truncated");
  EXPECT_EQ(f.kind(), FaultKind::Protocol);
  EXPECT_NE(std::string(f.what()).find("truncated"), std::string::npos) << f.what();
}

TEST_F(ExternalPlannerTest, PrintingOnStdoutIsNamedAsSuch) {
  const PlannerFault f = fault_of("stdout-noise");
  EXPECT_EQ(f.kind(), FaultKind::Protocol);
  EXPECT_NE(std::string(f.what()).find("not a protocol message"), std::string::npos) << f.what();
  EXPECT_NE(std::string(f.what()).find("\"loading \""), std::string::npos) << f.what();
}

TEST_F(ExternalPlannerTest, AHangEndsAtTheTimeoutAndStopsThePlanner) {
  planner::PlannerOptions o;
  o.timeout = std::chrono::milliseconds(800);
  const auto t0 = std::chrono::steady_clock::now();
  const PlannerFault f = fault_of("hang", o);
  const double s_taken =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(f.kind(), FaultKind::Timeout);
  EXPECT_NE(std::string(f.what()).find("no reply within 800 ms"), std::string::npos) << f.what();
  EXPECT_LT(s_taken, 5.0);  // bounded, not the planner's hour-long sleep
}

TEST_F(ExternalPlannerTest, AStartThatNeverAnswersEndsAtTheStartTimeout) {
  planner::PlannerOptions o;
  o.start_timeout = std::chrono::milliseconds(700);
  const PlannerFault f = fault_of("hang-in-handshake", o);
  EXPECT_EQ(f.kind(), FaultKind::Start);
  EXPECT_NE(std::string(f.what()).find("no reply within 700 ms during the handshake"),
            std::string::npos)
      << f.what();
}

TEST_F(ExternalPlannerTest, ARefusalKeepsThePlannerRunning) {
  ExternalPlanner p(test::fake_planner("refuse"));
  try {
    p.plan(scene, 10, s);
    FAIL() << "planned";
  } catch (const PlannerFault& f) {
    EXPECT_EQ(f.kind(), FaultKind::Refused);
    EXPECT_NE(std::string(f.what()).find("RuntimeError: CUDA out of memory (fake)"),
              std::string::npos)
        << f.what();
  }
  EXPECT_TRUE(p.running());
}

TEST_F(ExternalPlannerTest, AfterACrashTheLastGoodPlanStaysAndRestartWorks) {
  ExternalPlanner p(test::fake_planner("crash-on-third"));
  p.plan(scene, 10, s);
  p.plan(scene, 11, s);
  const nn::Mat good = p.trace().decoded.plan_traj;
  EXPECT_THROW(p.plan(scene, 12, s), PlannerFault);
  EXPECT_FALSE(p.running());
  EXPECT_TRUE(p.trace().decoded.plan_traj.isApprox(good));
  EXPECT_THROW(p.plan(scene, 12, s), PlannerFault);  // not running: says so, no crash
  p.restart();
  p.plan(scene, 12, s);  // a new process: its third request is far away
  EXPECT_EQ(p.trace().decoded.plan_traj.rows(), 2);
}

}  // namespace

}  // namespace gw
