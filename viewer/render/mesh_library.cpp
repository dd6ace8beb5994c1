#include "render/mesh_library.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>

#include <assimp/Importer.hpp>

namespace gw::viewer {

AgentMesh load_agent_mesh(const std::string& path, std::string& problem) {
  AgentMesh mesh;
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (!scene || !scene->mMeshes || scene->mNumMeshes == 0) {
    problem = path + ": " + importer.GetErrorString();
    return mesh;
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    float shade = 1;
    if (am->mMaterialIndex < scene->mNumMaterials) {
      aiColor3D kd(1, 1, 1);
      scene->mMaterials[am->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, kd);
      shade = (kd.r + kd.g + kd.b) / 3.0f;
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      AgentMesh::Triangle t;
      for (int k = 0; k < 3; ++k) {
        const aiVector3D& v = am->mVertices[face.mIndices[k]];
        t.p[static_cast<std::size_t>(k)] = Eigen::Vector3f(v.x, v.y, v.z);
      }
      const Eigen::Vector3f n = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);
      if (n.norm() < 1e-9f) continue;
      t.normal = n.normalized();
      t.shade = shade;
      mesh.triangles.push_back(t);
    }
  }
  if (mesh.empty()) problem = path + ": no triangles";
  return mesh;
}

void MeshLibrary::load(const std::string& dir) {
  const char* names[kKinds] = {"car", "truck", "bus", "cyclist", "pedestrian"};
  problems_.clear();
  for (int k = 0; k < kKinds; ++k) {
    std::string problem;
    meshes_[static_cast<std::size_t>(k)] = load_agent_mesh(dir + "/" + names[k] + ".obj", problem);
    if (!problem.empty()) problems_ += (problems_.empty() ? "" : "; ") + problem;
  }
}

const AgentMesh& MeshLibrary::for_class(AgentClass c) const {
  switch (c) {
    case AgentClass::Car:
      return meshes_[kCar];
    case AgentClass::Truck:
    case AgentClass::Trailer:
    case AgentClass::ConstructionVehicle:
      return meshes_[kTruck];
    case AgentClass::Bus:
      return meshes_[kBus];
    case AgentClass::Bicycle:
    case AgentClass::Motorcycle:
      return meshes_[kCyclist];
    case AgentClass::Pedestrian:
      return meshes_[kPedestrian];
    default:
      return none_;
  }
}

}  // namespace gw::viewer
