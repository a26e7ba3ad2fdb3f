add_library(limbic_geometry
  triangle_mesh.cpp
  mesh_loader.cpp
  motion.cpp
  solid_geometry.cpp
  world.cpp
  collision_checker.cpp
)
add_library(limbic::geometry ALIAS limbic_geometry)
target_include_directories(limbic_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(limbic_geometry
  PUBLIC Eigen3::Eigen
  PRIVATE fcl assimp::assimp yaml-cpp)
