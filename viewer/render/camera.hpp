#pragma once

#include <Eigen/Core>
#include <optional>

namespace gw::viewer {

// Bird's-eye (orthographic, heading `up` pointing to the top of the picture) or a chase view
// (perspective, behind and above a pose). World units are metres, z up.
struct Camera {
  enum class Mode { Bev, Chase };
  Mode mode = Mode::Bev;
  Eigen::Vector2f centre{0, 0};  // BEV: world point at the centre; chase: the followed point
  float up_heading = 1.5708f;    // BEV: world heading shown pointing up (radians)
  float pixels_per_metre = 9.0f;
  float chase_heading = 0;  // chase: the followed heading
  float chase_distance = 14.0f, chase_height = 7.0f;

  Eigen::Matrix4f view_projection(int width, int height) const;
  // Pixel position (origin top-left) of a world point; empty when behind the camera.
  std::optional<Eigen::Vector2f> project(const Eigen::Vector3f& world, int width, int height) const;
  // BEV only: the ground point under a pixel.
  Eigen::Vector2f unproject_bev(const Eigen::Vector2f& pixel, int width, int height) const;
};

}  // namespace gw::viewer
