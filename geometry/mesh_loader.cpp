#include "geometry/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <filesystem>
#include <limits>

namespace limbic {

std::optional<std::string> notARegularFile(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) return "no such file";
  if (error) return error.message();
  if (std::filesystem::is_directory(status)) return "is a directory";
  if (!std::filesystem::is_regular_file(status)) return "is not a regular file";
  return std::nullopt;
}

namespace {

void requireIndexedFaces(const aiScene& scene, const std::string& path) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& part = *scene.mMeshes[m];
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      const bool indices_valid = std::all_of(face.mIndices, face.mIndices + face.mNumIndices,
                                             [&part](unsigned i) { return i < part.mNumVertices; });
      if (face.mNumIndices == 0 || face.mIndices == nullptr || !indices_valid) {
        throw MeshLoadError("mesh '" + path + "': face " + std::to_string(f) + " of part " +
                            std::to_string(m) + " has no valid vertex indices");
      }
    }
  }
}

}  // namespace

TriangleMesh loadMeshFile(const std::string& path) {
  if (const std::optional<std::string> why = notARegularFile(path)) {
    throw MeshLoadError("mesh '" + path + "': " + *why);
  }
  Assimp::Importer importer;
  // Meshes are geometry only: drop points and lines so that only triangles remain.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Read first and post-process after checking the faces: assimp's triangulation aborts the
  // process (ai_assert) on a face without indices, which some malformed files declare.
  if (importer.ReadFile(path, 0) == nullptr) {
    throw MeshLoadError("cannot read mesh '" + path + "': " + importer.GetErrorString());
  }
  requireIndexedFaces(*importer.GetScene(), path);
  const aiScene* scene =
      importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                   aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr) {
    throw MeshLoadError("cannot read mesh '" + path + "': " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& part = *scene->mMeshes[m];
    const int offset = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < part.mNumFaces; ++f) {
      const aiFace& face = part.mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                  offset + static_cast<int>(face.mIndices[1]),
                                  offset + static_cast<int>(face.mIndices[2]));
    }
  }
  // Coordinates are checked against the world's range once scale and pose are applied.
  if (const std::optional<std::string> why =
          meshDefect(mesh, std::numeric_limits<double>::max())) {
    throw MeshLoadError("mesh '" + path + "': " + *why);
  }
  return mesh;
}

}  // namespace limbic
