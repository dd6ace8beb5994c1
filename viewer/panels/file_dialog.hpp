#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gw::viewer {

// An ImGui-drawn modal file chooser: folders first, then files ending in one of the suffixes.
class FileDialog {
 public:
  void open(const std::string& title, const std::string& start_dir,
            std::vector<std::string> suffixes);
  // Draws the dialog when open; returns the chosen file once.
  std::optional<std::string> draw();
  bool is_open() const { return open_; }

 private:
  void list(const std::string& dir);
  bool open_ = false, just_opened_ = false;
  std::string title_, dir_, error_;
  std::vector<std::string> suffixes_, folders_, files_;
  char path_[1024] = {};
};

}  // namespace gw::viewer
