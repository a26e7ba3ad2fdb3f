#pragma once
/// \file
/// Mesh files (OBJ, STL, PLY, DAE, ... anything assimp reads) to a TriangleMesh.

#include <stdexcept>
#include <string>

#include "geometry/triangle_mesh.h"

namespace limbic {

/// Why a mesh file could not be used; the world loader adds the file and field it came from.
class MeshLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads every triangle of every mesh in the file, with the file's node transforms applied
/// (so a DAE scene graph comes out as one soup in the file's frame). Points and lines are
/// dropped. Throws MeshLoadError if the file cannot be read or holds no triangle.
TriangleMesh loadMeshFile(const std::string& path);

}  // namespace limbic
