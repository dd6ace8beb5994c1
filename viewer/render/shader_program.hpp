#pragma once

#include <string>

#include "render/gl.hpp"

namespace gw::viewer {

// A linked vertex + fragment program; throws std::runtime_error with the driver's log.
class ShaderProgram {
 public:
  ShaderProgram(const char* vertex_src, const char* fragment_src);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(id_); }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

}  // namespace gw::viewer
