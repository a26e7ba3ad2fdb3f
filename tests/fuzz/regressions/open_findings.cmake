# Regression inputs (paths relative to this folder) that still fail because the bug they found
# is not fixed yet. Each is a disabled ctest test (open_finding_<path>) until it is removed
# from this list; the replay tests skip them. See tests/fuzz/CMakeLists.txt.
set(LIMBIC_FUZZ_OPEN_FINDINGS
  # Binary PLY whose faces 2 and 3 have 0 indices: assimp's TriangulateProcess asserts
  # (ai_assert -> abort) inside loadMeshFile (geometry/mesh_loader.cpp), so `limbic world`
  # on a world using it dies with SIGABRT instead of exit 2.
  fuzz_mesh_ply/face_with_under_3_indices_aborts_in_triangulate.ply
  # The same in ASCII PLY, detected by content (no extension): pillar.ply with its vertex
  # lines repeated where the faces are, so faces read "0 0 0" (a face of 0 indices).
  fuzz_mesh_any/ascii_ply_face_with_0_indices_aborts_in_triangulate
)
