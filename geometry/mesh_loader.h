#pragma once
/// \file
/// Mesh files (.obj, .stl, .ply, read by assimp) to a TriangleMesh.

#include <optional>
#include <stdexcept>
#include <string>

#include "geometry/triangle_mesh.h"

namespace limbic {

/// Why a mesh file could not be used; the world loader adds the file and field it came from.
class MeshLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Why `path` cannot be read as a file ("no such file", "is a directory", "is not a regular
/// file"), or nullopt when it is a regular file.
std::optional<std::string> notARegularFile(const std::string& path);

/// Loads every triangle of every mesh in the file, with the file's node transforms applied
/// (one soup in the file's frame). Points and lines are dropped. Only .obj, .stl and .ply
/// files are read (by extension, in any letter case); a PLY file's header and body are
/// checked before assimp reads it. Throws MeshLoadError if the file cannot be read, or if the mesh has a vertex that
/// is not finite or no triangle of non-zero area (see meshDefect()): such a mesh is rejected
/// whole, never loaded with holes.
TriangleMesh loadMeshFile(const std::string& path);

}  // namespace limbic
