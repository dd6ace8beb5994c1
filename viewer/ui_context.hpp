#pragma once

#include <string>

namespace gw::viewer {

// The ImGui context with the debugger's theme and the OpenGL 3 renderer backend, for whichever
// host owns the GL context. `ini_path` empty: no layout file (snapshots are reproducible).
// `scale` enlarges the font and every spacing (a 4K monitor's content scale, or --ui-scale).
class UiContext {
 public:
  explicit UiContext(const std::string& ini_path, float scale = 1.0f);
  ~UiContext();
  UiContext(const UiContext&) = delete;
  UiContext& operator=(const UiContext&) = delete;

  // Starts a frame of the given size; the platform backend (if any) runs before this.
  void begin_frame(float width, float height, float dt);
  // Renders the frame into the bound framebuffer, cleared first.
  void end_frame(int framebuffer_width, int framebuffer_height);

 private:
  std::string ini_path_;
};

}  // namespace gw::viewer
