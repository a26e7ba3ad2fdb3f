add_library(limbic_geometry
  triangle_mesh.cpp
  mesh_loader.cpp
  mesh_file_checks.cpp
  motion.cpp
  solid_geometry.cpp
  segment_distance.cpp
  world.cpp
  collision_checker.cpp
)
add_library(limbic::geometry ALIAS limbic_geometry)
# Not installed: solid_geometry.h and world_impl.h hold the FCL objects behind World's pimpl,
# box_index.h is their obstacle index (Eigen's unsupported BVH).
limbic_library(limbic_geometry geometry
  INTERNAL_HEADERS solid_geometry.h world_impl.h box_index.h mesh_file_checks.h)
target_link_libraries(limbic_geometry
  PUBLIC Eigen3::Eigen
  PRIVATE fcl assimp::assimp yaml-cpp LibXml2::LibXml2 $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
