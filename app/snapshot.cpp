#include "snapshot.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "build_paths.hpp"
#include "debugger_ui.hpp"
#include "gw/image/image_compare.hpp"
#include "gw/image/rgba_image.hpp"
#include "headless_context.hpp"
#include "render/read_pixels.hpp"
#include "render/render_target.hpp"
#include "ui_context.hpp"
#include "usage_error.hpp"

namespace gw::app {

namespace {

// The window as it would appear after `warmup` UI frames at a fixed 60 Hz step.
image::RgbaImage render(debug::Session& s, viewer::ViewState& v, viewer::DebuggerUi& ui,
                        viewer::UiContext& ctx, viewer::RenderTarget& target, int warmup) {
  const int w = target.width(), h = target.height();
  viewer::HostLink host;
  for (int i = 0; i < warmup; ++i) {
    ctx.begin_frame(static_cast<float>(w), static_cast<float>(h), 1.0f / 60.0f);
    ui.draw(s, v, host, static_cast<float>(w), static_cast<float>(h), 0.0);
    target.bind_for_drawing();
    ctx.end_frame(w, h);
    target.resolve();
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.resolved_framebuffer());
  image::RgbaImage img = viewer::read_pixels(w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

// The session's frame once the planner answered (or failed: never a half state; the handshake
// and the request each have the timeout), after `warmup` UI frames.
image::RgbaImage render_frame(debug::Session& session, viewer::ViewState& v, viewer::DebuggerUi& ui,
                              viewer::UiContext& ui_context, viewer::RenderTarget& target,
                              const ViewOptions& view, int warmup) {
  session.update();
  const auto timeout =
      planner::PlannerOptions{}.start_timeout +
      std::chrono::milliseconds(static_cast<long long>(view.planner_timeout_s * 1000) + 1000);
  session.wait_for_planner(timeout);
  // A planner fault is the run's result, not only a line in the picture: a check case or a CI
  // job must see it in the exit status.
  if (const debug::PlanQueue* q = session.external_planner()) {
    const std::string where = view.scene + ": frame " + std::to_string(session.frame());
    if (view.expect_planner_fault) {
      if (q->fault().empty())
        throw std::runtime_error(where + ": --expect-planner-fault: the planner did not fault");
      return render(session, v, ui, ui_context, target, warmup);
    }
    if (!q->fault().empty()) throw std::runtime_error(where + ": planner: " + q->fault());
    if (session.plan_source() == debug::PlanSource::Planner && !session.has_plan()) {
      throw std::runtime_error(where + ": the planner gave no plan within " +
                               std::to_string(timeout.count() / 1000) + " s");
    }
  }
  if (!session.plan_problem().empty()) {
    throw std::runtime_error(view.scene + ": " + session.plan_problem());
  }
  return render(session, v, ui, ui_context, target, warmup);
}

bool parse_range(const std::string& text, std::size_t frames, std::size_t& a, std::size_t& b) {
  long x = 0, y = 0;
  char colon = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%ld%c%ld%c", &x, &colon, &y, &rest) != 3 || colon != ':') {
    return false;
  }
  if (x < 0 || y < x || static_cast<std::size_t>(y) >= frames) return false;
  a = static_cast<std::size_t>(x);
  b = static_cast<std::size_t>(y);
  return true;
}

int compare_with_golden(const image::RgbaImage& img, const std::string& output,
                        const SnapshotOptions& o) {
  if (!std::filesystem::exists(*o.compare)) {
    std::cerr << "error: --compare: " << *o.compare << ": no golden image; the candidate is "
              << output << " (copy it there to accept it)\n";
    return 3;
  }
  const image::RgbaImage golden = image::read_png(*o.compare);
  const image::CompareTolerance tol{o.channel_tolerance, o.threshold};
  const image::CompareResult r = image::compare_images(img, golden, tol);
  if (r.matches) {
    std::cout << "matches " << *o.compare << ": " << r.describe() << "\n";
    return 0;
  }
  const std::string diff =
      std::filesystem::path(output).replace_extension("").string() + ".diff.png";
  image::write_png(diff, image::difference_image(img, golden, tol));
  std::cerr << "error: " << output << " does not match " << *o.compare << ": " << r.describe()
            << "; difference image " << diff << "\n";
  return 3;
}

}  // namespace

image::RgbaImage render_view(const ViewOptions& view, int warmup, double series_budget) {
  debug::Session session;
  session.set_series_in_background(false);
  session.set_series_time_budget(series_budget);
  viewer::ViewState v;
  v.deterministic = true;
  view.open(session, v);
  viewer::UiContext ui_context("", view.ui_scale.value_or(1.0f));
  viewer::DebuggerUi ui(assets_dir());
  if (const std::string unknown = ui.unknown_panel(v.panels); !unknown.empty()) {
    throw UsageError("--panels",
                     "no panel named '" + unknown + "' (panels: " + ui.panel_ids() + ")");
  }
  viewer::RenderTarget target(0);
  target.resize(view.width(), view.height());
  return render_frame(session, v, ui, ui_context, target, view, warmup);
}

void SnapshotOptions::add_to(CLI::App& app) {
  app.add_option("--snapshot", output, "Render the window headless (EGL) into this PNG and exit");
  app.add_option("--frames", frames, "Render frames A:B (inclusive), one PNG each, into --out");
  app.add_option("--out", out_dir, "Folder for --frames");
  app.add_option("--compare", compare, "Golden PNG the snapshot must match");
  app.add_option("--threshold", threshold,
                 "Largest fraction of differing pixels that still matches")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--channel-tolerance", channel_tolerance,
                 "Channel difference (0-255) above which a pixel differs")
      ->check(CLI::Range(0, 255));
  app.add_option("--warmup", warmup, "UI frames rendered before the picture is taken")
      ->check(CLI::Range(1, 60));
  app.add_option("--series-budget", series_budget,
                 "Seconds the per-frame series (metrics curve, failure finder) may take before "
                 "the picture is taken; 0: no limit (default 20)")
      ->check(CLI::Range(0.0, 86400.0));
}

int run_snapshot(const ViewOptions& view, const SnapshotOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.frames && o.out_dir.empty()) throw UsageError("--frames", "needs --out DIR");
  if (o.frames && o.compare) throw UsageError("--compare", "compares one --snapshot only");
  if (!o.frames && o.output.empty()) throw UsageError("--snapshot", "needs a file name");

  debug::Session session;
  session.set_series_in_background(false);  // the whole series is in every picture
  session.set_series_time_budget(o.series_budget);
  viewer::ViewState v;
  v.deterministic = true;
  view.open(session, v);
  std::size_t first = session.frame(), last = session.frame();
  if (o.frames && !parse_range(*o.frames, session.frame_count(), first, last)) {
    throw UsageError("--frames", *o.frames + " is not A:B with 0 <= A <= B <= " +
                                     std::to_string(session.frame_count() - 1));
  }

  const auto context = HeadlessContext::create();
  viewer::UiContext ui_context("", view.ui_scale.value_or(1.0f));
  viewer::DebuggerUi ui(assets_dir());
  if (const std::string unknown = ui.unknown_panel(v.panels); !unknown.empty()) {
    throw UsageError("--panels",
                     "no panel named '" + unknown + "' (panels: " + ui.panel_ids() + ")");
  }
  viewer::RenderTarget target(0);  // ImGui anti-aliases itself, as in the window
  target.resize(view.width(), view.height());
  int status = 0;
  if (o.frames) std::filesystem::create_directories(o.out_dir);
  for (std::size_t k = first; k <= last; ++k) {
    session.set_frame(k);
    const image::RgbaImage img = render_frame(session, v, ui, ui_context, target, view, o.warmup);
    std::string path = o.output;
    if (o.frames) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%03zu.png", k);
      path = (std::filesystem::path(o.out_dir) / name).string();
    }
    image::write_png(path, img);
    if (!o.frames) {
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::cout << "wrote " << path << " (" << view.width() << "x" << view.height() << ", "
                << context->description() << ", " << static_cast<int>(ms) << " ms)\n";
    }
    if (o.compare) status = compare_with_golden(img, path, o);
  }
  if (const auto& series = session.series(); series.stopped_by_budget()) {
    std::cout << "note: the per-frame series stopped at its " << o.series_budget
              << " s budget after " << series.frames_done() << " of " << series.frame_total()
              << " frames; the metrics curve and the failure finder show those "
                 "(--series-budget 0 waits for all)\n";
  }
  if (o.frames) {
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "wrote " << last - first + 1 << " pictures to " << o.out_dir << " ("
              << view.width() << "x" << view.height() << ", " << context->description() << ", "
              << secs << " s)\n";
  }
  return status;
}

}  // namespace gw::app
