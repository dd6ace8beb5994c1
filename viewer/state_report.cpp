#include "state_report.hpp"

#include "gw/settings/settings_io.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

nlohmann::json state_report(debug::Session& s, const ViewState& v, const HostLink& h,
                            long frames_drawn) {
  nlohmann::json j;
  j["frames_drawn"] = frames_drawn;
  j["status"] = h.status;
  j["screenshots"] = h.screenshots;
  if (!s.has_scene()) return j;
  j["scene"] = s.scene().name;
  j["scene_path"] = v.scene_path;
  j["frame"] = s.frame();
  j["settings"] = settings::to_json(s.settings());
  j["selected_agent"] = v.selected_agent ? nlohmann::json(*v.selected_agent) : nlohmann::json();
  j["plan"] = {{"source", std::string(debug::to_string(s.plan_source()))},
               {"shown", s.has_plan()},
               {"serial", s.shown_plan_serial()},
               {"replans", s.replans()},
               {"problem", s.plan_problem()}};
  const bool planner_busy = s.has_external_planner() && s.external_planner()->busy();
  j["planner"] = {
      {"present", s.has_external_planner()}, {"busy", planner_busy}, {"status", s.plan_status()}};
  const debug::FrameSeries& series = s.series();
  // Done: every frame planned with the settings now shown (a series that still waits for the
  // settings to hold still, or runs for older ones, is not).
  j["series"] = {
      {"running", series.running()},
      {"frames_done", series.frames_done()},
      {"frames", series.frame_total()},
      {"done", series.complete() && !series.running() && series.settings() == s.settings()}};
  const LayoutSplits& l = v.splits;
  j["layout"] = {{"scene", l.scene}, {"right", l.right}, {"top", l.top}, {"tracks", l.tracks}};
  const nlohmann::json notes = probe::notes();
  j["items"] = notes["items"];
  j["values"] = notes["values"];
  return j;
}

}  // namespace gw::viewer
