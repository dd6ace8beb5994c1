#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "gw/scene.hpp"

namespace gw::viewer {

// A triangle soup in the unit box (x forward, y left in [-0.5, 0.5], z up in [0, 1]), each
// triangle with its face normal and a material shade that multiplies the class colour.
struct AgentMesh {
  struct Triangle {
    std::array<Eigen::Vector3f, 3> p;
    Eigen::Vector3f normal;
    float shade = 1;
  };
  std::vector<Triangle> triangles;
  bool empty() const { return triangles.empty(); }
};

// The project's agent meshes from assets/meshes (car, truck, bus, cyclist, pedestrian), loaded
// with assimp. A missing or unreadable file leaves that kind empty: agents are drawn as boxes.
class MeshLibrary {
 public:
  void load(const std::string& dir);
  const AgentMesh& for_class(AgentClass c) const;  // empty when the class has no mesh
  const std::string& problems() const { return problems_; }

 private:
  enum Kind { kCar, kTruck, kBus, kCyclist, kPedestrian, kKinds };
  std::array<AgentMesh, kKinds> meshes_;
  AgentMesh none_;
  std::string problems_;
};

AgentMesh load_agent_mesh(const std::string& path, std::string& problem);

}  // namespace gw::viewer
