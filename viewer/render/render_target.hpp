#pragma once

#include "render/gl.hpp"

namespace gw::viewer {

// An offscreen framebuffer: a multisampled colour + depth buffer that resolves into a plain RGBA
// texture, which ImGui can show and glReadPixels can read.
class RenderTarget {
 public:
  explicit RenderTarget(int samples = 4) : samples_(samples) {}
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  void resize(int width, int height);  // no-op when unchanged
  void bind_for_drawing();             // binds the multisampled buffer and sets the viewport
  void resolve();                      // multisampled buffer -> texture
  GLuint texture() const { return texture_; }
  GLuint resolved_framebuffer() const { return resolved_fbo_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();
  int samples_ = 4;
  int width_ = 0, height_ = 0;
  GLuint msaa_fbo_ = 0, msaa_color_ = 0, msaa_depth_ = 0;
  GLuint resolved_fbo_ = 0, texture_ = 0;
};

}  // namespace gw::viewer
