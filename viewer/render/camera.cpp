#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace gw::viewer {

namespace {

Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                        const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f perspective(float fov_y, float aspect, float near, float far) {
  const float t = 1.0f / std::tan(0.5f * fov_y);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2 * far * near / (near - far);
  m(3, 2) = -1;
  return m;
}

}  // namespace

Eigen::Matrix4f Camera::view_projection(int width, int height) const {
  if (mode == Mode::Chase) {
    const Eigen::Vector2f dir(std::cos(chase_heading), std::sin(chase_heading));
    const Eigen::Vector3f eye(centre.x() - chase_distance * dir.x(),
                              centre.y() - chase_distance * dir.y(), chase_height);
    const Eigen::Vector3f target(centre.x() + 12 * dir.x(), centre.y() + 12 * dir.y(), 0);
    return perspective(0.9f, float(width) / float(height), 0.5f, 400.0f) *
           look_at(eye, target, Eigen::Vector3f::UnitZ());
  }
  // Rotate so that up_heading points to +y on screen, then scale metres to clip space.
  const float r = 1.5708f - up_heading;
  const float c = std::cos(r), s = std::sin(r);
  const float sx = 2.0f * pixels_per_metre / width, sy = 2.0f * pixels_per_metre / height;
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = sx * c;
  m(0, 1) = -sx * s;
  m(1, 0) = sy * s;
  m(1, 1) = sy * c;
  m(0, 3) = -(m(0, 0) * centre.x() + m(0, 1) * centre.y());
  m(1, 3) = -(m(1, 0) * centre.x() + m(1, 1) * centre.y());
  m(2, 2) = -0.01f;  // z in [-100, 100] m maps inside the clip volume
  return m;
}

std::optional<Eigen::Vector2f> Camera::project(const Eigen::Vector3f& world, int width,
                                               int height) const {
  const Eigen::Vector4f clip = view_projection(width, height) * world.homogeneous();
  if (clip.w() <= 1e-4f) return std::nullopt;
  const float x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Eigen::Vector2f((x + 1) * 0.5f * width, (1 - y) * 0.5f * height);
}

Eigen::Vector2f Camera::unproject_bev(const Eigen::Vector2f& pixel, int width, int height) const {
  const float dx = (pixel.x() - 0.5f * width) / pixels_per_metre;
  const float dy = (0.5f * height - pixel.y()) / pixels_per_metre;
  // Screen +y is up_heading, screen +x is up_heading - 90°.
  const float c = std::cos(up_heading), s = std::sin(up_heading);
  return centre + Eigen::Vector2f(dx * s + dy * c, -dx * c + dy * s);
}

}  // namespace gw::viewer
