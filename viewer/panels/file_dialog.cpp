#include "panels/file_dialog.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

namespace gw::viewer {

namespace fs = std::filesystem;

void FileDialog::open(const std::string& title, const std::string& start_dir,
                      std::vector<std::string> suffixes) {
  title_ = title;
  suffixes_ = std::move(suffixes);
  open_ = just_opened_ = true;
  list(start_dir.empty() ? fs::current_path().string() : start_dir);
}

void FileDialog::list(const std::string& dir) {
  folders_.clear();
  files_.clear();
  error_.clear();
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::path(dir), ec);
  dir_ = ec ? dir : p.string();
  for (fs::directory_iterator it(dir_, fs::directory_options::skip_permission_denied, ec), end;
       !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code type_ec;
    if (it->is_directory(type_ec)) {
      folders_.push_back(name);
    } else if (std::any_of(suffixes_.begin(), suffixes_.end(), [&](const std::string& s) {
                 return name.size() >= s.size() &&
                        name.compare(name.size() - s.size(), s.size(), s) == 0;
               })) {
      files_.push_back(name);
    }
  }
  if (ec) error_ = dir_ + ": " + ec.message();
  std::sort(folders_.begin(), folders_.end());
  std::sort(files_.begin(), files_.end());
  std::snprintf(path_, sizeof path_, "%s", dir_.c_str());
}

std::optional<std::string> FileDialog::draw() {
  if (!open_) return std::nullopt;
  if (just_opened_) {
    ImGui::OpenPopup(title_.c_str());
    just_opened_ = false;
  }
  std::optional<std::string> chosen;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(
      ImVec2(std::min(720.0f, display.x - 40), std::min(480.0f, display.y - 40)),
      ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(0.5f * display.x, 0.5f * display.y), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(title_.c_str(), &open_)) return std::nullopt;
  if (ImGui::Button("Up")) list((fs::path(dir_) / "..").string());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##path", path_, sizeof path_, ImGuiInputTextFlags_EnterReturnsTrue)) {
    std::error_code ec;
    if (fs::is_directory(path_, ec)) {
      list(path_);
    } else {
      chosen = std::string(path_);
    }
  }
  if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
  ImGui::BeginChild("entries", ImVec2(0, -ImGui::GetFrameHeightWithSpacing()), true);
  std::string go_into;
  // Only the visible rows are drawn (a folder may hold a million files), and a name is shown as
  // text after an empty-label row: ImGui would read "##" inside a file name as an ID marker.
  const int rows = static_cast<int>(folders_.size() + files_.size());
  ImGuiListClipper clipper;
  clipper.Begin(rows);
  while (clipper.Step()) {
    for (int r = clipper.DisplayStart; r < clipper.DisplayEnd; ++r) {
      const auto i = static_cast<std::size_t>(r);
      const bool folder = i < folders_.size();
      const std::string& name = folder ? folders_[i] : files_[i - folders_.size()];
      ImGui::PushID(r);
      const bool clicked =
          ImGui::Selectable("##entry", false, ImGuiSelectableFlags_AllowDoubleClick);
      ImGui::SameLine(0, 0);
      ImGui::TextUnformatted(name.c_str());
      if (folder) {
        ImGui::SameLine(0, 0);
        ImGui::TextUnformatted("/");
      }
      ImGui::PopID();
      if (clicked && folder) go_into = name;
      if (clicked && !folder) chosen = (fs::path(dir_) / name).string();
    }
  }
  ImGui::EndChild();
  if (!go_into.empty()) list((fs::path(dir_) / go_into).string());
  if (ImGui::Button("Cancel")) open_ = false;
  ImGui::SameLine();
  ImGui::TextDisabled("showing folders and *%s", suffixes_.empty() ? "" : suffixes_[0].c_str());
  if (chosen) open_ = false;
  if (!open_) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return chosen;
}

}  // namespace gw::viewer
