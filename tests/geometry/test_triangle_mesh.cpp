// Closed-solid detection and the point-in-solid test that makes obstacles solid.
#include "geometry/triangle_mesh.h"

#include <gtest/gtest.h>

#include "geometry/mesh_loader.h"
#include "temp_world.h"

namespace limbic {
namespace {

using Eigen::Vector3d;

TEST(TriangleMesh, TessellatedPrimitivesAreClosedAndContainTheirCentre) {
  for (const TriangleMesh& mesh : {boxMesh(Vector3d(1, 2, 3)), sphereMesh(1.0), cylinderMesh(0.5, 2.0)}) {
    const std::vector<ClosedSolid> solids = closedSolids(mesh);
    ASSERT_EQ(solids.size(), 1u);
    EXPECT_GT(solids[0].signedVolume(), 0.0);  // outward-facing
    EXPECT_TRUE(insideClosedSolids(solids, Vector3d(0.01, 0.02, 0.03)));
    EXPECT_FALSE(insideClosedSolids(solids, Vector3d(0.0, 0.0, 3.5)));
  }
  EXPECT_NEAR(closedSolids(boxMesh(Vector3d(1, 2, 3)))[0].signedVolume(), 48.0, 1e-12);
}

TEST(TriangleMesh, AnOpenSheetHasNoInterior) {
  TriangleMesh sheet = boxMesh(Vector3d(1, 1, 1));
  sheet.triangles.resize(10);  // drop one face: no longer watertight
  EXPECT_TRUE(closedSolids(sheet).empty());
}

TEST(TriangleMesh, OverlappingBodiesAreSolidAndACavityIsNot) {
  TriangleMesh overlapping = boxMesh(Vector3d(1, 1, 1));
  overlapping.append(boxMesh(Vector3d(1, 1, 1)).transformed(Eigen::Affine3d(Eigen::Translation3d(1, 0, 0))));
  const auto two = closedSolids(overlapping);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_TRUE(insideClosedSolids(two, Vector3d(0.5, 0.1, 0.1)));  // inside both boxes

  TriangleMesh shell = boxMesh(Vector3d(2, 2, 2));
  TriangleMesh cavity = boxMesh(Vector3d(1.5, 1.5, 1.5));
  for (Eigen::Vector3i& t : cavity.triangles) std::swap(t[1], t[2]);  // facing inwards
  shell.append(cavity);
  const auto hollow = closedSolids(shell);
  EXPECT_FALSE(insideClosedSolids(hollow, Vector3d(0.1, 0.2, 0.3)));  // in the cavity
  EXPECT_TRUE(insideClosedSolids(hollow, Vector3d(1.75, 0.2, 0.3)));  // in the wall
  EXPECT_FALSE(insideClosedSolids(hollow, Vector3d(2.5, 0.2, 0.3)));  // outside

  TriangleMesh inside_out = boxMesh(Vector3d(1, 1, 1));
  for (Eigen::Vector3i& t : inside_out.triangles) std::swap(t[1], t[2]);
  EXPECT_TRUE(insideClosedSolids(closedSolids(inside_out), Vector3d::Zero()));  // file flipped
}

TEST(TriangleMesh, ShippedIrregularRockLoadsThroughAssimpAsOneClosedSolid) {
  const TriangleMesh rock = loadMeshFile(std::string(LIMBIC_SOURCE_DIR) + "/worlds/meshes/rock.stl");
  EXPECT_EQ(rock.triangles.size(), 80u);
  const auto solids = closedSolids(rock);  // STL repeats vertices; they are welded
  ASSERT_EQ(solids.size(), 1u);
  EXPECT_TRUE(insideClosedSolids(solids, Vector3d(0.05, -0.02, 0.03)));
  EXPECT_FALSE(insideClosedSolids(solids, Vector3d(1.5, 0.0, 0.0)));
}

TEST(TriangleMesh, ForestTrunksAreSeventySeparateSolids) {
  const TriangleMesh trees =
      loadMeshFile(std::string(LIMBIC_SOURCE_DIR) + "/worlds/meshes/forest_trees.obj");
  EXPECT_EQ(closedSolids(trees).size(), 70u);
}

TEST(TriangleMesh, UnreadableFilesAreMeshLoadErrors) {
  testing::TempWorldDir dir;
  EXPECT_THROW(loadMeshFile(dir.write("garbage.stl", "this is not a mesh")), MeshLoadError);
  EXPECT_THROW(loadMeshFile(dir.write("none.obj", "")), MeshLoadError);
}

}  // namespace
}  // namespace limbic
