// UI frame time of the debugger, headless (EGL + llvmpipe here), with the GPU work finished
// inside each iteration: what the window costs per frame when idle, when a parameter changes
// (replan + redraw) and while playing (a new frame each time).
#include <benchmark/benchmark.h>
#include <cstdlib>

#include <chrono>
#include <memory>
#include <string>

#include "../support/source_dir.hpp"
#include "debugger_ui.hpp"
#include "gw/scene_io.hpp"
#include "headless_context.hpp"
#include "render/render_target.hpp"
#include "ui_context.hpp"

namespace {

struct Fixture {
  std::unique_ptr<gw::app::HeadlessContext> context = gw::app::HeadlessContext::create();
  gw::viewer::UiContext ui_context{""};
  gw::viewer::DebuggerUi ui{GW_SOURCE_DIR + "/assets"};
  gw::viewer::RenderTarget target{0};
  gw::debug::Session session;
  gw::viewer::ViewState view;
  gw::viewer::HostLink host;

  // GW_BENCH_SCENE: any scene file (an imported real one: nuScenes scene-0061 has up to 155
  // agents a frame), at GW_BENCH_FRAME (default 20) with track GW_BENCH_SELECT inspected.
  Fixture() {
    const char* scene = std::getenv("GW_BENCH_SCENE");
    session.open_scene(scene ? std::string(scene)
                             : GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
    session.open_model(GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors");
    const char* frame = std::getenv("GW_BENCH_FRAME");
    session.set_frame(frame ? std::stoul(frame) : 20);
    if (const char* id = std::getenv("GW_BENCH_SELECT")) view.selected_agent = std::stoll(id);
    if (const char* only = std::getenv("GW_BENCH_PANELS")) {  // e.g. "scene": what costs what
      std::string list = only;
      for (std::size_t at = 0; at != std::string::npos;) {
        const std::size_t comma = list.find(',', at);
        view.panels.push_back(list.substr(at, comma == std::string::npos ? comma : comma - at));
        at = comma == std::string::npos ? comma : comma + 1;
      }
    }
    view.deterministic =
        false;  // as in the window: a picture that changes every frame is not multisampled
    target.resize(1600, 900);
  }
  void frame() {
    ui_context.begin_frame(1600, 900, 1.0f / 60.0f);
    ui.draw(session, view, host, 1600, 900, 1.0 / 60.0);
    target.bind_for_drawing();
    ui_context.end_frame(1600, 900);
    target.resolve();
    glFinish();
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_UiFrameIdle(benchmark::State& state) {
  Fixture& f = fixture();
  for (int i = 0; i < 5; ++i) f.frame();
  for (auto _ : state) f.frame();
}

void BM_UiFrameParameterChange(benchmark::State& state) {
  Fixture& f = fixture();
  bool wide = false;
  for (auto _ : state) {
    gw::model::InferenceSettings s = f.session.settings();
    s.tau = (wide = !wide) ? 20.0f : 12.0f;
    f.session.set_settings(s);  // replans this frame, restarts the all-frames series
    f.frame();
  }
  f.session.series().cancel();
}

void BM_UiFramePlaying(benchmark::State& state) {
  Fixture& f = fixture();
  std::size_t k = 0;
  for (auto _ : state) {
    f.session.set_frame(k++ % f.session.frame_count());
    f.frame();
  }
}

// A planner that takes 200 ms per request, while the user drags the K slider every frame: each
// frame submits a new request (the pending one is dropped) and draws; the UI never waits. Runs
// last: from here on the planner is the fixture's plan source (one ImGui context per process).
void BM_UiFrameWhilePlannerIsSlow(benchmark::State& state) {
  Fixture& f = fixture();
  if (!f.session.has_external_planner()) {
    f.session.set_external_planner("/usr/bin/python3 " + GW_SOURCE_DIR +
                                   "/tests/planner/fake_planner.py --mode slow --delay-ms 200");
    f.session.wait_for_planner(std::chrono::seconds(20));
  }
  int K = 4;
  for (auto _ : state) {
    gw::model::InferenceSettings s = f.session.settings();
    s.K = (K = K % 16 + 1);
    f.session.set_settings(s);
    f.frame();
  }
  state.counters["dropped"] = f.session.external_planner()->dropped();
}

}  // namespace

BENCHMARK(BM_UiFrameIdle)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_UiFrameParameterChange)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly();
BENCHMARK(BM_UiFramePlaying)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_UiFrameWhilePlannerIsSlow)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly();
BENCHMARK_MAIN();
