# Regression inputs (paths relative to this folder) that still fail because the bug they found
# is not fixed yet. Each is a disabled ctest test (open_finding_<path>) until it is removed
# from this list; the replay tests skip them. See tests/fuzz/CMakeLists.txt.
set(LIMBIC_FUZZ_OPEN_FINDINGS
  # none: every input in fuzz_mesh_ply/ is refused by loadMeshFile (faces checked before
  # assimp's triangulation, PLY header and body walked before its reader) and is replayed
)
