#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "render/colour.hpp"
#include "render/gl.hpp"
#include "render/mesh_library.hpp"
#include "render/shader_program.hpp"

namespace gw::viewer {

// Coloured, optionally lit triangles built on the CPU each frame and drawn in one call. Lines are
// quads of a width in metres, so that they look the same on every driver.
class GeometryBatch {
 public:
  using V2 = Eigen::Vector2f;
  using V3 = Eigen::Vector3f;

  void clear() { vertices_.clear(); }
  // What the view can see: a box with a margin, and the size of a pixel (0: unknown, as in the
  // chase view). Lines and polygons outside the box make no triangles, dashed lines are cut to it,
  // and a line's vertices closer than half a pixel are merged, so that what a frame builds is
  // bounded by what it draws, not by the map (a recording may hold millions of points).
  void set_view(const V2& lo, const V2& hi, float metres_per_pixel) {
    clip_lo_ = lo;
    clip_hi_ = hi;
    min_step_ = 0.5f * metres_per_pixel;
  }
  bool empty() const { return vertices_.empty(); }

  void triangle(const V3& a, const V3& b, const V3& c, const Rgba& col, const V3& n = {0, 0, 1});
  void segment(const V2& a, const V2& b, float width, const Rgba& col, float z);
  void polyline(const std::vector<V2>& pts, float width, const Rgba& col, float z,
                bool closed = false);
  void dashed(const std::vector<V2>& pts, float width, float dash, float gap, const Rgba& col,
              float z);
  void disc(const V2& c, float radius, const Rgba& col, float z, int segments = 20);
  void ring(const V2& c, float radius, float width, const Rgba& col, float z, int segments = 96);
  void convex_polygon(const std::vector<V2>& pts, const Rgba& col, float z);
  // Rectangle centred at c with heading yaw, full length and width.
  void box(const V2& c, float yaw, float length, float width, const Rgba& col, float z);
  void box_outline(const V2& c, float yaw, float length, float width, float line, const Rgba& col,
                   float z);
  // Closed box on the ground with lit sides and top.
  void prism(const V2& c, float yaw, float length, float width, float height, const Rgba& col);
  // A unit-box mesh scaled to length x width x height, turned to yaw and placed at c.
  void mesh(const AgentMesh& m, const V2& c, float yaw, float length, float width, float height,
            const Rgba& col);
  void arrow_head(const V2& tip, const V2& dir, float size, const Rgba& col, float z);

  // Uploads and draws with the given view-projection; `lit` shades by the normals.
  void draw(const Eigen::Matrix4f& view_projection, bool lit);

  ~GeometryBatch();

 private:
  struct Vertex {
    float x, y, z, nx, ny, nz, r, g, b, a;
  };
  void ensure_gl();
  // Whether the box around a and b, grown by `pad`, meets the view.
  bool in_view(const V2& a, const V2& b, float pad) const;
  std::vector<Vertex> vertices_;
  V2 clip_lo_{-1e30f, -1e30f}, clip_hi_{1e30f, 1e30f};
  float min_step_ = 0;
  std::vector<V2> kept_;  // polyline's merged vertices, kept between calls
  GLuint vao_ = 0, vbo_ = 0;
  std::unique_ptr<ShaderProgram> program_;
  GLint mvp_loc_ = -1, lit_loc_ = -1;
};

}  // namespace gw::viewer
