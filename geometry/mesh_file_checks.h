#pragma once
/// \file
/// Internal to geometry/: checks of Collada and glTF files before assimp reads them. Debian's
/// assimp 5.2 trusts what a file declares (counts, buffer sizes, buffer paths, node graphs);
/// these checks hold every declaration to what the file (and its folder) really contains.

#include <cstdint>
#include <optional>
#include <string>

namespace limbic {

/// Largest DAE, glTF or GLB file, and largest glTF buffer, that limbic reads.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{256} << 20;

/// Why a .dae file must not be given to assimp, or nullopt: larger than kMaxMeshFileBytes, no
/// XML document with a COLLADA element, elements nested deeper than assimp's recursive
/// readers can take, or a count or stride attribute that is no number or exceeds the file's
/// size (assimp reserves what a count says), XML that libxml2 finds malformed, a DTD, or a
/// primitive list (<triangles>, <polylist>, ...) whose <p> indices are not as many as its
/// count, <vcount> and inputs declare (assimp reads past them), a data array not holding as
/// many values as its count, an <accessor> reading past its array, or nodes that instance
/// themselves through <instance_node> or place more than 2^20 geometries in all.
std::optional<std::string> daeDefect(const std::string& path);

/// Why a .gltf (JSON) or .glb (binary) file must not be given to assimp, or nullopt: larger
/// than kMaxMeshFileBytes, no glTF 2.0 JSON, nesting deeper than a recursive JSON reader can
/// take, a buffer that is missing, smaller than it declares, larger than kMaxMeshFileBytes or
/// outside the file's folder, a buffer view or accessor that reaches past its data, an
/// accessor count out of range, a mesh without a float VEC3 POSITION accessor, an index into
/// an array out of range, sparse accessors, morph targets, required extensions, or a node
/// graph that is no forest. Index values inside buffers are left to assimp, which drops a
/// triangle whose vertex index is out of range.
std::optional<std::string> gltfDefect(const std::string& path);
std::optional<std::string> glbDefect(const std::string& path);

}  // namespace limbic
