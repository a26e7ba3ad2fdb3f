# Fuzz targets of the world and mesh loaders (issue 9).
#
# Every build (Release, LIMBIC_SANITIZE): each target is linked with replay_main.cpp and a
# ctest test <target>_replay runs it once on its seeds and on regressions/<target>/.
# LIMBIC_FUZZ=ON (clang): each target is a libFuzzer binary; <target>_replay replays the same
# inputs and <target>_fuzz is a bounded fuzz run (LIMBIC_FUZZ_RUNS executions, at most
# LIMBIC_FUZZ_MAX_TOTAL_TIME s, LIMBIC_FUZZ_TIMEOUT s per input). New inputs go to
# <build>/tests/fuzz/corpus/<target>/, crashing ones to <build>/tests/fuzz/artifacts/.
#
# A fuzzer-found input that once failed goes to regressions/<target>/ (README: "Fuzzing and
# sanitizers"). Inputs that still fail, because the bug is not fixed yet, are listed in
# LIMBIC_FUZZ_OPEN_FINDINGS (regressions/open_findings.cmake): each becomes its own ctest test,
# disabled, so ctest names it under "did not run" until its owner fixes the bug and removes it
# from that list; the replay tests skip them meanwhile.

set(LIMBIC_FUZZ_RUNS 30000 CACHE STRING "Executions per bounded fuzz run (LIMBIC_FUZZ)")
set(LIMBIC_FUZZ_MAX_TOTAL_TIME 120 CACHE STRING "Wall-time cap [s] per bounded fuzz run")
set(LIMBIC_FUZZ_TIMEOUT 60 CACHE STRING "Per-input time limit [s]; slower is a finding (a hang)")
set(LIMBIC_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed of the bounded runs (0: random)")

set(_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
include(${_regressions}/open_findings.cmake)

# limbic_add_fuzzer(<target> SEEDS <files...> [DICT <file>] [DEFINITIONS <defs...>])
function(limbic_add_fuzzer name)
  cmake_parse_arguments(ARG "" "DICT" "SOURCES;SEEDS;DEFINITIONS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE limbic::geometry)
  target_compile_definitions(${name} PRIVATE LIMBIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             ${ARG_DEFINITIONS})
  if(LIMBIC_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  endif()

  # Seeds are copied into one folder per target (libFuzzer reads corpus folders whole).
  set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  file(REMOVE_RECURSE ${seeds})
  file(MAKE_DIRECTORY ${seeds} ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}
                      ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  file(COPY ${ARG_SEEDS} DESTINATION ${seeds})

  # Regression inputs, minus the open findings (those get a disabled test each).
  set(replay ${seeds})
  file(GLOB regression_inputs CONFIGURE_DEPENDS ${_regressions}/${name}/*)
  foreach(input IN LISTS regression_inputs)
    file(RELATIVE_PATH rel ${_regressions} ${input})
    if(rel IN_LIST LIMBIC_FUZZ_OPEN_FINDINGS)
      string(MAKE_C_IDENTIFIER ${rel} id)
      add_test(NAME open_finding_${id} COMMAND ${name} ${input})
      set_tests_properties(open_finding_${id} PROPERTIES DISABLED TRUE LABELS fuzz)
    else()
      list(APPEND replay ${input})
    endif()
  endforeach()

  if(LIMBIC_FUZZ)
    set(dict "")
    if(ARG_DICT)
      set(dict -dict=${ARG_DICT})
    endif()
    # -runs=0: execute every given input once, no mutation. libFuzzer takes either folders
    # or files, so the regression files are replayed by a second command.
    add_test(NAME ${name}_replay
             COMMAND sh -c "\"$0\" -runs=0 \"$1\" && shift && for f; do \"$0\" \"$f\" || exit 1; done"
                     $<TARGET_FILE:${name}> ${replay})
    math(EXPR ctest_timeout "${LIMBIC_FUZZ_MAX_TOTAL_TIME} + 120")
    add_test(NAME ${name}_fuzz
             COMMAND ${name} -runs=${LIMBIC_FUZZ_RUNS} -max_total_time=${LIMBIC_FUZZ_MAX_TOTAL_TIME}
                     -timeout=${LIMBIC_FUZZ_TIMEOUT} -seed=${LIMBIC_FUZZ_SEED} -rss_limit_mb=2048
                     -print_final_stats=1 ${dict}
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                     ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} ${seeds})
    set_tests_properties(${name}_fuzz PROPERTIES TIMEOUT ${ctest_timeout} LABELS fuzz)
  else()
    add_test(NAME ${name}_replay COMMAND ${name} ${replay})
  endif()
  set_tests_properties(${name}_replay PROPERTIES LABELS fuzz)
  if(LIMBIC_SANITIZER_TEST_ENV)
    set_property(TEST ${name}_replay PROPERTY ENVIRONMENT ${LIMBIC_SANITIZER_TEST_ENV})
    if(LIMBIC_FUZZ)
      set_property(TEST ${name}_fuzz PROPERTY ENVIRONMENT ${LIMBIC_SANITIZER_TEST_ENV})
    endif()
  endif()
endfunction()

file(GLOB _shipped_worlds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/*.yaml)
file(GLOB _extra_worlds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/world/*)
limbic_add_fuzzer(fuzz_world SOURCES fuzz_world.cpp
                  SEEDS ${_shipped_worlds} ${_extra_worlds}
                  DICT ${CMAKE_CURRENT_SOURCE_DIR}/world.dict)

# One mesh target per file type limbic reads; the extension picks assimp's reader (limbic
# refuses files of any other extension before assimp sees them).
foreach(ext obj stl ply dae gltf glb)
  file(GLOB seeds CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/meshes/*.${ext}
                                    ${PROJECT_SOURCE_DIR}/tests/data/meshes/*.${ext}
                                    ${CMAKE_CURRENT_SOURCE_DIR}/seeds/mesh/*.${ext})
  limbic_add_fuzzer(fuzz_mesh_${ext} SOURCES fuzz_mesh_loader.cpp SEEDS ${seeds}
                    DICT ${CMAKE_CURRENT_SOURCE_DIR}/mesh.dict
                    DEFINITIONS LIMBIC_FUZZ_MESH_EXTENSION=".${ext}")
endforeach()
