#include "render/geometry_batch.hpp"

#include <algorithm>
#include <cmath>

namespace gw::viewer {

namespace {

// The parameter interval [enter, leave] of a + d t, t in [enter, leave], inside the box
// (Liang-Barsky); false when none of it is.
bool clip_segment(const Eigen::Vector2f& a, const Eigen::Vector2f& d, const Eigen::Vector2f& lo,
                  const Eigen::Vector2f& hi, float& enter, float& leave) {
  for (int k = 0; k < 2; ++k) {
    if (std::fabs(d[k]) < 1e-12f) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    float t0 = (lo[k] - a[k]) / d[k], t1 = (hi[k] - a[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter >= leave) return false;
  }
  return true;
}

// The dash pattern's state after `length` more metres, without drawing them.
void advance_pattern(float length, float dash, float gap, bool& on, float& left) {
  if (!(length > 0)) return;
  if (length < left) {
    left -= length;
    return;
  }
  length = std::fmod(length - left, dash + gap);
  on = !on;
  left = on ? dash : gap;
  if (length >= left) {
    length -= left;
    on = !on;
    left = on ? dash : gap;
  }
  left -= length;
}

constexpr float kPi = 3.14159265358979f;

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_colour;
uniform mat4 u_mvp;
out vec3 v_normal;
out vec4 v_colour;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  v_normal = a_normal;
  v_colour = a_colour;
})";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_normal;
in vec4 v_colour;
uniform int u_lit;
out vec4 o_colour;
void main() {
  float shade = 1.0;
  if (u_lit != 0) {
    vec3 l = normalize(vec3(-0.35, -0.5, 0.8));
    shade = 0.55 + 0.45 * max(dot(normalize(v_normal), l), 0.0);
  }
  o_colour = vec4(v_colour.rgb * shade, v_colour.a);
})";

}  // namespace

GeometryBatch::~GeometryBatch() {
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void GeometryBatch::ensure_gl() {
  if (vao_) return;
  program_ = std::make_unique<ShaderProgram>(kVertexShader, kFragmentShader);
  mvp_loc_ = program_->uniform("u_mvp");
  lit_loc_ = program_->uniform("u_lit");
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(6 * sizeof(float)));
  glBindVertexArray(0);
}

void GeometryBatch::triangle(const V3& a, const V3& b, const V3& c, const Rgba& col, const V3& n) {
  for (const V3* p : {&a, &b, &c}) {
    vertices_.push_back({p->x(), p->y(), p->z(), n.x(), n.y(), n.z(), col.r, col.g, col.b, col.a});
  }
}

void GeometryBatch::segment(const V2& a, const V2& b, float width, const Rgba& col, float z) {
  V2 d = b - a;
  const float len = d.norm();
  if (len < 1e-6f) return;
  d /= len;
  const V2 n = V2(-d.y(), d.x()) * (0.5f * width);
  const V3 p0(a.x() + n.x(), a.y() + n.y(), z), p1(a.x() - n.x(), a.y() - n.y(), z);
  const V3 p2(b.x() - n.x(), b.y() - n.y(), z), p3(b.x() + n.x(), b.y() + n.y(), z);
  triangle(p0, p1, p2, col);
  triangle(p0, p2, p3, col);
}

bool GeometryBatch::in_view(const V2& a, const V2& b, float pad) const {
  return std::max(a.x(), b.x()) + pad >= clip_lo_.x() &&
         std::min(a.x(), b.x()) - pad <= clip_hi_.x() &&
         std::max(a.y(), b.y()) + pad >= clip_lo_.y() &&
         std::min(a.y(), b.y()) - pad <= clip_hi_.y();
}

void GeometryBatch::polyline(const std::vector<V2>& pts, float width, const Rgba& col, float z,
                             bool closed) {
  if (pts.size() < 2) return;
  // Vertices closer than half a pixel to the last one kept are merged (the last always stays).
  kept_.clear();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (kept_.empty() || i + 1 == pts.size() || (pts[i] - kept_.back()).norm() >= min_step_)
      kept_.push_back(pts[i]);
  }
  // Segments with small discs at the joints that bend: no gaps there, cheap and
  // driver-independent. Where the line turns by under 3 degrees, or is under a pixel wide, the gap
  // is far below a pixel, and a disc would be most of a long line's triangles.
  const bool joints = col.a >= 0.999f && width > 2 * min_step_;
  constexpr float kBendSine = 0.052f;  // sin 3°
  for (std::size_t i = 0; i + 1 < kept_.size(); ++i) {
    if (!in_view(kept_[i], kept_[i + 1], width)) continue;
    segment(kept_[i], kept_[i + 1], width, col, z);
    if (!joints || i == 0) continue;
    const V2 in = kept_[i] - kept_[i - 1], out = kept_[i + 1] - kept_[i];
    const float cross = in.x() * out.y() - in.y() * out.x();
    const float dot = in.dot(out);
    if (dot < 0 || std::abs(cross) > kBendSine * in.norm() * out.norm())
      disc(kept_[i], 0.5f * width, col, z, 8);
  }
  if (closed && in_view(kept_.back(), kept_.front(), width))
    segment(kept_.back(), kept_.front(), width, col, z);
}

void GeometryBatch::dashed(const std::vector<V2>& pts, float width, float dash, float gap,
                           const Rgba& col, float z) {
  if (dash <= 0 || gap <= 0) return polyline(pts, width, col, z);
  // Dashes under a pixel: a solid line as light as the dashes are on average.
  if (dash + gap < 4 * min_step_)
    return polyline(pts, width, col.with_alpha(col.a * dash / (dash + gap)), z);
  // Walk the polyline with the pattern's state carried across vertices; only the part of each
  // segment inside the clip box is walked (the pattern's phase is kept across the part cut off).
  bool on = true;
  float left = dash;  // length left in the current dash or gap
  const float period = dash + gap;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const V2 a = pts[i], b = pts[i + 1];
    const float len = (b - a).norm();
    if (!(len >= 1e-6f) || !std::isfinite(len)) continue;
    const V2 d = (b - a) / len;
    float enter = 0, leave = len;
    if (!clip_segment(a, d, clip_lo_, clip_hi_, enter, leave)) {
      advance_pattern(len, dash, gap, on, left);
      continue;
    }
    advance_pattern(enter, dash, gap, on, left);
    float s = enter;
    // Far from the origin a step may not change s in float arithmetic: bound the walk.
    const auto max_steps = static_cast<long>(2 * (leave - enter) / period) + 4;
    for (long n = 0; s < leave && n < max_steps; ++n) {
      const float step = std::min(left, leave - s);
      if (on) segment(a + d * s, a + d * (s + step), width, col, z);
      s += step;
      left -= step;
      if (left <= 1e-6f) {
        on = !on;
        left = on ? dash : gap;
      }
    }
    advance_pattern(len - leave, dash, gap, on, left);
  }
}

void GeometryBatch::disc(const V2& c, float radius, const Rgba& col, float z, int segments) {
  const V3 centre(c.x(), c.y(), z);
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
    triangle(centre, V3(c.x() + radius * std::cos(a0), c.y() + radius * std::sin(a0), z),
             V3(c.x() + radius * std::cos(a1), c.y() + radius * std::sin(a1), z), col);
  }
}

void GeometryBatch::ring(const V2& c, float radius, float width, const Rgba& col, float z,
                         int segments) {
  const float r0 = radius - 0.5f * width, r1 = radius + 0.5f * width;
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2 * kPi * i / segments, a1 = 2 * kPi * (i + 1) / segments;
    const V3 p0(c.x() + r0 * std::cos(a0), c.y() + r0 * std::sin(a0), z);
    const V3 p1(c.x() + r1 * std::cos(a0), c.y() + r1 * std::sin(a0), z);
    const V3 p2(c.x() + r1 * std::cos(a1), c.y() + r1 * std::sin(a1), z);
    const V3 p3(c.x() + r0 * std::cos(a1), c.y() + r0 * std::sin(a1), z);
    triangle(p0, p1, p2, col);
    triangle(p0, p2, p3, col);
  }
}

void GeometryBatch::convex_polygon(const std::vector<V2>& pts, const Rgba& col, float z) {
  if (pts.empty()) return;
  V2 lo = pts[0], hi = pts[0];
  for (const V2& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (!in_view(lo, hi, 0)) return;
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    triangle(V3(pts[0].x(), pts[0].y(), z), V3(pts[i].x(), pts[i].y(), z),
             V3(pts[i + 1].x(), pts[i + 1].y(), z), col);
  }
}

namespace {

std::vector<Eigen::Vector2f> box_corners(const Eigen::Vector2f& c, float yaw, float length,
                                         float width) {
  const Eigen::Vector2f f(std::cos(yaw) * 0.5f * length, std::sin(yaw) * 0.5f * length);
  const Eigen::Vector2f l(-std::sin(yaw) * 0.5f * width, std::cos(yaw) * 0.5f * width);
  return {c + f + l, c - f + l, c - f - l, c + f - l};
}

}  // namespace

void GeometryBatch::box(const V2& c, float yaw, float length, float width, const Rgba& col,
                        float z) {
  convex_polygon(box_corners(c, yaw, length, width), col, z);
}

void GeometryBatch::box_outline(const V2& c, float yaw, float length, float width, float line,
                                const Rgba& col, float z) {
  polyline(box_corners(c, yaw, length, width), line, col, z, true);
}

void GeometryBatch::prism(const V2& c, float yaw, float length, float width, float height,
                          const Rgba& col) {
  const auto k = box_corners(c, yaw, length, width);
  for (std::size_t i = 0; i < 4; ++i) {
    const V2& a = k[i];
    const V2& b = k[(i + 1) % 4];
    const V2 e = b - a;
    const V3 n = V3(e.y(), -e.x(), 0).normalized();
    const V3 a0(a.x(), a.y(), 0), b0(b.x(), b.y(), 0), a1(a.x(), a.y(), height),
        b1(b.x(), b.y(), height);
    triangle(a0, b0, b1, col, n);
    triangle(a0, b1, a1, col, n);
  }
  const V3 top(0, 0, 1);
  triangle(V3(k[0].x(), k[0].y(), height), V3(k[1].x(), k[1].y(), height),
           V3(k[2].x(), k[2].y(), height), col, top);
  triangle(V3(k[0].x(), k[0].y(), height), V3(k[2].x(), k[2].y(), height),
           V3(k[3].x(), k[3].y(), height), col, top);
}

void GeometryBatch::mesh(const AgentMesh& m, const V2& c, float yaw, float length, float width,
                         float height, const Rgba& col) {
  const float cs = std::cos(yaw), sn = std::sin(yaw);
  const Eigen::Vector3f scale(length, width, height);
  auto place = [&](const V3& p) {
    const V3 q = p.cwiseProduct(scale);
    return V3(c.x() + cs * q.x() - sn * q.y(), c.y() + sn * q.x() + cs * q.y(), q.z());
  };
  for (const AgentMesh::Triangle& t : m.triangles) {
    // Normals of a non-uniformly scaled mesh scale by the inverse.
    const V3 n0 = t.normal.cwiseQuotient(scale).normalized();
    const V3 n(cs * n0.x() - sn * n0.y(), sn * n0.x() + cs * n0.y(), n0.z());
    triangle(place(t.p[0]), place(t.p[1]), place(t.p[2]),
             Rgba{col.r * t.shade, col.g * t.shade, col.b * t.shade, col.a}, n);
  }
}

void GeometryBatch::arrow_head(const V2& tip, const V2& dir, float size, const Rgba& col, float z) {
  const V2 d = dir.normalized();
  const V2 n(-d.y(), d.x());
  const V2 base = tip - d * size;
  triangle(V3(tip.x(), tip.y(), z),
           V3(base.x() + n.x() * 0.5f * size, base.y() + n.y() * 0.5f * size, z),
           V3(base.x() - n.x() * 0.5f * size, base.y() - n.y() * 0.5f * size, z), col);
}

void GeometryBatch::draw(const Eigen::Matrix4f& view_projection, bool lit) {
  if (vertices_.empty()) return;
  ensure_gl();
  program_->use();
  glUniformMatrix4fv(mvp_loc_, 1, GL_FALSE, view_projection.data());
  glUniform1i(lit_loc_, lit ? 1 : 0);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)),
               vertices_.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
  glBindVertexArray(0);
}

}  // namespace gw::viewer
