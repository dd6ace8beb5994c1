#include <gtest/gtest.h>

#include <fstream>

#include "../support/source_dir.hpp"
#include "../support/test_support.hpp"
#include "render/mesh_library.hpp"

namespace gw::viewer {

TEST(MeshLibrary, ShippedMeshesLoadInsideTheUnitBox) {
  MeshLibrary lib;
  lib.load(std::string(GW_SOURCE_DIR) + "/assets/meshes");
  EXPECT_EQ(lib.problems(), "");
  for (AgentClass c : {AgentClass::Car, AgentClass::Truck, AgentClass::Bus, AgentClass::Bicycle,
                       AgentClass::Pedestrian}) {
    const AgentMesh& m = lib.for_class(c);
    ASSERT_FALSE(m.empty()) << to_string(c);
    bool has_tinted = false, has_dark = false;
    for (const auto& t : m.triangles) {
      for (const auto& p : t.p) {
        EXPECT_GE(p.x(), -0.5f - 1e-4f);
        EXPECT_LE(p.x(), 0.5f + 1e-4f);
        EXPECT_GE(p.y(), -0.5f - 1e-4f);
        EXPECT_LE(p.y(), 0.5f + 1e-4f);
        EXPECT_GE(p.z(), -1e-4f);
        EXPECT_LE(p.z(), 1.0f + 1e-4f);
      }
      has_tinted |= t.shade > 0.99f;
      has_dark |= t.shade < 0.5f;
    }
    EXPECT_TRUE(has_tinted && has_dark) << to_string(c) << ": both materials";
  }
  EXPECT_TRUE(lib.for_class(AgentClass::TrafficCone).empty());  // drawn as a disc
}

TEST(MeshLibrary, MissingOrBrokenFilesAreReportedNotFatal) {
  MeshLibrary lib;
  lib.load("/nonexistent/meshes");
  EXPECT_NE(lib.problems().find("/nonexistent/meshes/car.obj"), std::string::npos);
  EXPECT_TRUE(lib.for_class(AgentClass::Car).empty());
  const test::TempDir dir;
  const std::string bad = dir.file("broken.obj");
  std::ofstream(bad) << "v 0 0 0\nf 1 2 3\nthis is not obj\n";
  std::string problem;
  const AgentMesh m = load_agent_mesh(bad, problem);
  EXPECT_TRUE(m.empty());
  EXPECT_NE(problem.find("broken.obj"), std::string::npos);
}

}  // namespace gw::viewer
