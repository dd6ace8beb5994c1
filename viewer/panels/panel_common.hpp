#pragma once

#include <imgui.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gw/debug/session.hpp"
#include "host_link.hpp"
#include "render/colour.hpp"
#include "view_state.hpp"

namespace gw::viewer {

inline ImVec4 to_imvec4(const Rgba& c) {
  return ImVec4(c.r, c.g, c.b, c.a);
}
inline ImU32 to_imu32(const Rgba& c) {
  return c.packed();
}

// ImGui::SameLine() when the next item, `width` pixels wide, still fits on the line; otherwise it
// starts a line of its own (a narrow panel wraps its buttons instead of cutting them off).
void same_line_if_fits(float width);
// The width of a button or a checkbox labelled `label`.
float button_width(const char* label);
float checkbox_width(const char* label);

// "q3", "#12": a prefix and a number (GCC 12 warns falsely on "literal" + std::to_string).
std::string numbered(const char* prefix, long long n);
inline std::string agent_label(std::int64_t id) {
  return numbered("#", id);
}

// Row of the current frame's agent with track id `id` in the model inputs, or -1.
int input_row(const debug::Session& s, std::int64_t id);

// Why there is no plan to show for this frame, for a panel that needs one: no model, a frame
// without a recording, the planner still working or failed.
std::string no_plan_message(const debug::Session& s);

// The line a panel shows when the plan source in use did not provide what it draws: "The recorded
// gave no importance alpha (record recorded.alpha [N, M])." `record` says what to record into a
// scene, `reply` what a planner's reply lacks.
void explain_missing_output(const debug::Session& s, const char* what, const char* record,
                            const char* reply);

// What the Compare panel (and the split view's right side) sets the shown plan against, from
// ViewState::compare_against: `source` empty for the model with its default settings. Empty when
// that choice is not available in this session (no model, no recording, no planner).
struct CompareTarget {
  std::optional<debug::PlanSource> source;
  std::string label;  // "the model, default settings", "recorded", ...
};
std::optional<CompareTarget> compare_target(const debug::Session& s, const ViewState& v);
// Every choice Compare offers in this session, in menu order.
std::vector<CompareTarget> compare_targets(const debug::Session& s);
// "model: radius tau 10.0 K 8 S 2 euler", "recorded", "model, default settings: ...": the shown
// plan (after Session::show_other, the other one).
std::string describe_shown_plan(const debug::Session& s, bool defaults);
// "radius tau 10.0 K 8 S 2 euler -1 excluded"
std::string describe_settings_short(const model::InferenceSettings& s);

// Changes the session's parameters through a copy, as one undo step (a slider drag merges into
// one); shows the reason in the status line when the new set is invalid.
void apply_settings(debug::Session& s, HostLink& h, const model::InferenceSettings& next);
// Ctrl+Z / Ctrl+Shift+Z: takes the last settings change back (or redoes it), saying which.
void undo_settings(debug::Session& s, HostLink& h, bool redo);
// Called once per UI frame, before the panels (for apply_settings's merging).
void note_ui_frame();

}  // namespace gw::viewer
