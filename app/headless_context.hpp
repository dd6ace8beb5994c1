#pragma once

#include <memory>
#include <string>

namespace gw::app {

// An OpenGL 3.3 core context with no window and no X server: EGL's device platform when a device
// is enumerated, else Mesa's surfaceless platform (llvmpipe). Rendering goes into framebuffer
// objects only.
class HeadlessContext {
 public:
  // Throws std::runtime_error saying what could not be had.
  static std::unique_ptr<HeadlessContext> create();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  const std::string& description() const { return description_; }  // platform and renderer

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string description_;
};

}  // namespace gw::app
