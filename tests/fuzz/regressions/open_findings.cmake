# Regression inputs (paths relative to this folder) that still fail because the bug they found
# is not fixed yet. Each is a disabled ctest test (open_finding_<path>) until it is removed
# from this list; the replay tests skip them. See tests/fuzz/CMakeLists.txt.
set(LIMBIC_FUZZ_OPEN_FINDINGS
  # none: the PLY files with faces of 0 indices (fuzz_mesh_ply/, fuzz_mesh_any/) are refused by
  # loadMeshFile before assimp's triangulation since the fix in geometry/mesh_loader.cpp, and
  # are replayed as regressions
)
