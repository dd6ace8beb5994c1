// The planner off the UI thread: the newest request wins, a fault keeps the last good answer and
// waits for a restart, and the session shows an answer only for the frame it was asked for.

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "gw/debug/plan_queue.hpp"
#include "gw/debug/session.hpp"
#include "gw/scene_io.hpp"
#include "planner_commands.hpp"

namespace gw::debug {

namespace {

using namespace std::chrono_literals;

std::shared_ptr<const Scene> builtin() {
  return std::make_shared<Scene>(
      load_scene(test::source_dir() + "/scenes/builtin/highway_cut_in.gwscene.json"));
}

// Child processes of this test running the fake planner.
int planner_children() {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    // pid (comm) state ppid ...: the comm may hold spaces, so read after its closing parenthesis.
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid != static_cast<long>(getpid()) || state == 'Z') continue;
    std::ifstream cmd(entry.path() / "cmdline");
    const std::string args((std::istreambuf_iterator<char>(cmd)), std::istreambuf_iterator<char>());
    n += args.find("fake_planner") != std::string::npos;
  }
  return n;
}

PlanQueue::Request at(std::shared_ptr<const Scene> s, std::size_t frame, int K = 8) {
  PlanQueue::Request r;
  r.scene = std::move(s);
  r.frame = frame;
  r.settings.K = K;
  return r;
}

TEST(PlanQueue, StaleRequestsAreDroppedAndTheNewestAnswered) {
  PlanQueue q(test::fake_planner("slow", "--delay-ms 150"), {});
  const auto scene = builtin();
  ASSERT_TRUE(q.wait_idle(10s));  // started
  q.submit(at(scene, 1));
  std::this_thread::sleep_for(30ms);  // the first is running now
  for (std::size_t k = 2; k <= 6; ++k) q.submit(at(scene, k));
  EXPECT_TRUE(q.busy());
  EXPECT_NE(q.activity().find("replanning"), std::string::npos) << q.activity();
  ASSERT_TRUE(q.wait_idle(10s));
  EXPECT_GE(q.dropped(), 4);  // frames 2..5 never ran (and frame 1, if it had not started)
  const auto r = q.take();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->request.frame, 6u);  // frame 1's answer was replaced by frame 6's
  EXPECT_FALSE(q.take());
}

TEST(PlanQueue, AFaultKeepsWaitingUntilRestart) {
  PlanQueue q(test::fake_planner("crash-on-third"), {});
  const auto scene = builtin();
  for (std::size_t k = 1; k <= 3; ++k) {
    q.submit(at(scene, k));
    ASSERT_TRUE(q.wait_idle(10s));
  }
  EXPECT_NE(q.fault().find("exited with status 139"), std::string::npos) << q.fault();
  const auto last = q.take();
  ASSERT_TRUE(last);
  EXPECT_EQ(last->request.frame, 2u);  // the last good one
  q.submit(at(scene, 4));
  ASSERT_TRUE(q.wait_idle(2s));
  EXPECT_FALSE(q.take());  // stopped: nothing runs until restart
  q.restart();
  ASSERT_TRUE(q.wait_idle(10s));
  EXPECT_EQ(q.fault(), "");
  const auto after = q.take();
  ASSERT_TRUE(after);
  EXPECT_EQ(after->request.frame, 4u);  // the pending request ran on the new process
}

TEST(PlanQueue, TheSessionShowsThePlannerOnlyForTheFrameItAnswered) {
  Session s;
  s.set_scene(builtin());
  s.set_frame(10);
  s.set_external_planner(test::fake_planner("slow", "--delay-ms 100"));
  EXPECT_EQ(s.plan_source(), PlanSource::Planner);
  s.update();
  EXPECT_FALSE(s.has_plan());  // asked, not answered
  s.wait_for_planner(10s);
  ASSERT_TRUE(s.has_plan());
  EXPECT_EQ(s.trace().decoded.plan_traj.rows(), 2);
  EXPECT_TRUE(s.source_accepts("K"));
  EXPECT_FALSE(s.source_accepts("tau"));
  s.set_frame(11);
  s.update();
  EXPECT_FALSE(s.has_plan());  // frame 10's answer is not drawn on frame 11
  EXPECT_NE(s.plan_status().find("replanning"), std::string::npos) << s.plan_status();
  s.wait_for_planner(10s);
  EXPECT_TRUE(s.has_plan());
  EXPECT_EQ(s.plan_status(), "");
}

// The failure finder and the metrics curve for the user's planner: the per-frame series runs it in
// a process of its own; restarting (a setting moved) does not wait for the old run's request.
TEST(PlanQueue, TheSeriesRunsThePlannerOverEveryFrameAndRestartsWithoutWaiting) {
  Session s;
  const auto scene = builtin();
  s.set_scene(scene);
  s.set_external_planner(test::fake_planner("slow", "--delay-ms 40"));
  s.update();
  const auto t0 = std::chrono::steady_clock::now();
  for (int K = 2; K <= 5; ++K) {  // four restarts while the planner works
    model::InferenceSettings next = s.settings();
    next.K = K;
    s.set_settings(next);
    s.update();
  }
  const double restart_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(restart_ms, 200.0) << "restarting the series waited for the planner";
  // The live planner and at most one for the series: a cancelled series' planner is not joined
  // by another per restart (dragging a slider would start one per UI frame).
  EXPECT_LE(planner_children(), 2);
  for (int i = 0; i < 200 && !s.series().complete(); ++i) {
    s.update();  // as the UI does every frame: the postponed series starts here
    std::this_thread::sleep_for(50ms);
    EXPECT_LE(planner_children(), 2);
  }
  ASSERT_TRUE(s.series().complete()) << s.series().error();
  EXPECT_EQ(s.series().settings().K, 5);
  const auto stats = s.series().results();
  ASSERT_EQ(stats.size(), scene->frames.size());
  int planned = 0;
  for (const auto& st : stats) planned += st.plan.has_value();
  EXPECT_GT(planned, 20);  // every frame with a complete ground truth
}

TEST(PlanQueue, APlannerFaultStopsTheSeriesWithItsMessage) {
  FrameSeries series;
  series.start(
      builtin(),
      [] {
        return std::make_unique<planner::ExternalPlanner>(test::fake_planner("crash-on-third"));
      },
      {}, false);
  EXPECT_EQ(series.frames_done(), 2);
  EXPECT_NE(series.error().find("exited with status 139"), std::string::npos) << series.error();
}

}  // namespace

}  // namespace gw::debug
