#include "panels/bookmarks_panel.hpp"

#include <cstdio>
#include <exception>

#include "gw/load_error.hpp"
#include "panels/panel_common.hpp"

namespace gw::viewer {

void BookmarksPanel::reload(const ViewState& v, HostLink& h) {
  scene_path_ = v.scene_path;
  marks_.clear();
  unreadable_ = false;
  foreign_.clear();
  if (scene_path_.empty()) return;
  try {
    marks_ = debug::load_bookmarks(debug::bookmarks_path_for(scene_path_));
  } catch (const LoadError& e) {
    unreadable_ = true;  // kept as it is until a bookmark is added, then moved aside
    if (e.message() == "unknown field" || e.field() == "version" ||
        e.message().rfind("expected at most", 0) == 0)
      foreign_ = e.what();  // a newer gwdebug's file: left alone
    h.status = std::string("bookmarks not loaded: ") + e.what();
  } catch (const std::exception& e) {
    unreadable_ = true;
    h.status = std::string("bookmarks not loaded: ") + e.what();
  }
}

void BookmarksPanel::save(HostLink& h) {
  try {
    const std::string path = debug::bookmarks_path_for(scene_path_);
    if (unreadable_) {
      // The user's file is not ours to overwrite: keep it under another name, and say where.
      const std::string kept = debug::save_bookmarks_keeping_unreadable(path, marks_);
      if (!kept.empty()) h.status = "the unreadable bookmarks file was kept as " + kept;
      unreadable_ = false;
    } else {
      debug::save_bookmarks(path, marks_);
    }
  } catch (const std::exception& e) {
    h.status = std::string("error: ") + e.what();
  }
}

void BookmarksPanel::draw(debug::Session& s, ViewState& v, HostLink& h) {
  if (v.scene_path != scene_path_) reload(v, h);
  ImGui::SetNextItemWidth(-60);
  const bool enter = ImGui::InputTextWithHint("##note", "note for this frame and parameters", note_,
                                              sizeof note_, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Add") || enter) && !scene_path_.empty()) {
    if (!foreign_.empty()) {
      h.status = "error: bookmarks are not changed: " + foreign_;
    } else if (marks_.size() >= debug::kMaxBookmarks) {
      h.status = "error: a scene keeps at most " + std::to_string(debug::kMaxBookmarks) +
                 " bookmarks; remove some first";
    } else {
      marks_.push_back({s.frame(), s.settings(), s.flow_t(), note_});
      note_[0] = '\0';
      save(h);
    }
  }
  if (!foreign_.empty()) {
    ImGui::TextWrapped("This scene's bookmarks file is not this gwdebug's to change: %s",
                       foreign_.c_str());
  }
  int erase = -1;
  // Only the rows in view are laid out: the frame time does not grow with the count.
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(marks_.size()));
  while (clipper.Step()) {
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const auto i = static_cast<std::size_t>(row);
      const debug::Bookmark& m = marks_[i];
      ImGui::PushID(static_cast<int>(i));
      char label[384];
      std::snprintf(label, sizeof label, "f%zu  tau %.1f K %d S %d t %.2f  %s", m.frame,
                    m.settings.tau, m.settings.K, m.settings.S, m.flow_t, m.note.c_str());
      if (ImGui::SmallButton("x")) erase = static_cast<int>(i);
      ImGui::SameLine();
      const bool here =
          m.frame == s.frame() && m.settings == s.settings() && m.flow_t == s.flow_t();
      if (ImGui::Selectable(label, here)) {
        s.set_frame(m.frame);
        apply_settings(s, h, m.settings);
        s.set_flow_t(m.flow_t);
      }
      ImGui::PopID();
    }
  }
  if (erase >= 0) {
    marks_.erase(marks_.begin() + erase);
    save(h);
  }
  v.timeline_bookmarks.clear();
  for (const debug::Bookmark& m : marks_) v.timeline_bookmarks.push_back({m.frame, m.note});
  if (marks_.empty()) {
    ImGui::TextDisabled("No bookmarks yet; they are saved beside the scene file.");
  }
}

}  // namespace gw::viewer
