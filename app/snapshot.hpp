#pragma once

#include <optional>
#include <string>

#include "gw/image/rgba_image.hpp"
#include "view_options.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace gw::app {

// Headless rendering of the debugger's window to PNG, and golden-image comparison.
struct SnapshotOptions {
  std::string output;                 // --snapshot FILE
  std::optional<std::string> frames;  // --frames A:B (inclusive), with --out DIR
  std::string out_dir;
  std::optional<std::string> compare;  // --compare GOLDEN
  double threshold = 0.002;            // largest fraction of differing pixels
  int channel_tolerance = 24;
  int warmup = 3;
  double series_budget = 20;  // seconds for the per-frame series; 0: no limit

  void add_to(CLI::App& app);
  bool requested() const { return !output.empty() || frames.has_value(); }
};

// Exit codes: 0 written (and matching), 1 bad input or no EGL, 2 bad options, 3 no match.
int run_snapshot(const ViewOptions& view, const SnapshotOptions& snap);

// The picture of `view` as --snapshot takes it, into a GL context current on this thread (a
// HeadlessContext): the scene and model opened, the planner's answer waited for, `warmup` UI
// frames drawn. Throws LoadError, UsageError or std::runtime_error as --snapshot reports them.
image::RgbaImage render_view(const ViewOptions& view, int warmup = 3, double series_budget = 20);

}  // namespace gw::app
