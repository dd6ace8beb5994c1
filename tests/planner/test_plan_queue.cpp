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

// A file the fake planner waits for before it answers (--gate): the test decides when a request
// is in flight and when it ends, with no clock.
class Gate {
 public:
  explicit Gate(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              (name + "-" + std::to_string(::getpid()) + ".gate")) {
    std::filesystem::remove(path_);
  }
  ~Gate() { std::filesystem::remove(path_); }
  std::string option() const { return "--gate " + path_.string(); }
  void open() const { std::ofstream(path_) << "open\n"; }

 private:
  std::filesystem::path path_;
};

// Polls `done` (the test's own state) until it holds; the deadline only ends a hung test.
template <typename F>
bool eventually(F done, std::chrono::seconds deadline = 120s) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!done()) {
    if (std::chrono::steady_clock::now() - t0 > deadline) return false;
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

TEST(PlanQueue, StaleRequestsAreDroppedAndTheNewestAnswered) {
  const Gate gate("stale_requests");
  PlanQueue q(test::fake_planner("slow", gate.option()), {});
  const auto scene = builtin();
  ASSERT_TRUE(q.wait_idle(10s));  // started
  q.submit(at(scene, 1));
  // Frame 1 is with the planner, which holds it until the gate opens.
  ASSERT_TRUE(eventually([&] { return q.in_flight(); }));
  for (std::size_t k = 2; k <= 6; ++k) q.submit(at(scene, k));
  EXPECT_TRUE(q.busy());
  EXPECT_NE(q.activity().find("replanning"), std::string::npos) << q.activity();
  gate.open();
  ASSERT_TRUE(q.wait_idle(60s));
  EXPECT_EQ(q.dropped(), 4);  // frames 2..5 never ran: each was replaced by the next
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
  const Gate gate("series_restarts");
  s.set_external_planner(test::fake_planner("slow", gate.option()));
  s.update();
  // The planner holds every request until the gate opens: had a restart waited for it, this loop
  // would never end (and the test would time out).
  for (int K = 2; K <= 5; ++K) {  // four restarts while the planner works
    model::InferenceSettings next = s.settings();
    next.K = K;
    s.set_settings(next);
    s.update();
  }
  EXPECT_NE(s.plan_status(), "");  // the live planner is still at work
  // The live planner and at most one for the series: a cancelled series' planner is not joined
  // by another per restart (dragging a slider would start one per UI frame).
  EXPECT_LE(planner_children(), 2);
  gate.open();
  const bool complete = eventually([&] {
    s.update();  // as the UI does every frame: the postponed series starts here
    EXPECT_LE(planner_children(), 2);
    return s.series().complete();
  });
  ASSERT_TRUE(complete) << s.series().error();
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
