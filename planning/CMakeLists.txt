# limbic::planning — planners and the co-design loop; uses geometry and control.
# OMPL is a private detail: no public header of this module includes it.
add_library(limbic_planning
  # --- planner family: one source per planner, one registry line each ---
  planner.cpp
  stop_condition.cpp
  planner_registry.cpp
  ompl_planner.cpp
  ompl_checker.cpp
  ompl_console.cpp
  bel_planner.cpp
  bel_core.cpp
  navigation_grid.cpp
  path_shortcut.cpp
  path_clearance.cpp
  codesign.cpp
  flock_obstacles.cpp
  # --- evaluation/: the harness that measures the planners (metrics, output formats,
  #     comparison, benchmark logs, regression suite); no planner depends on it ---
  evaluation/path_metrics.cpp
  evaluation/output_format.cpp
  evaluation/output_file.cpp
  evaluation/plan_output.cpp
  evaluation/path_csv.cpp
  evaluation/benchmark_log.cpp
  evaluation/compare.cpp
  evaluation/compare_shard.cpp
  evaluation/compare_shard_json.cpp
  evaluation/compare_config_json.cpp
  evaluation/strict_json.cpp
  evaluation/golden_json.cpp
  evaluation/world_digest.cpp
  evaluation/build_info.cpp
  evaluation/regress.cpp
)
add_library(limbic::planning ALIAS limbic_planning)
# nlohmann_json is header-only and used in .cpp files only: BUILD_INTERFACE keeps it out of the
# exported link interface, so consumers need not find it.
target_link_libraries(limbic_planning
  PUBLIC limbic::geometry limbic::control
  PRIVATE limbic::ompl $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> Threads::Threads
          OpenSSL::Crypto)
# The build's version and git commit (evaluation/build_info.h), refreshed on every build; the
# header changes only with the commit, so only build_info.cpp recompiles.
set(_limbic_build_info_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
file(MAKE_DIRECTORY "${_limbic_build_info_dir}")
add_custom_target(limbic_build_info
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${_limbic_build_info_dir}/limbic_build_info.h -DVERSION=${PROJECT_VERSION}
          -P "${PROJECT_SOURCE_DIR}/cmake/LimbicBuildInfo.cmake"
  BYPRODUCTS "${_limbic_build_info_dir}/limbic_build_info.h"
  VERBATIM)
add_dependencies(limbic_planning limbic_build_info)
# Only build_info.cpp sees the generated folder: the other sources keep their flags (and ccache).
set_source_files_properties(evaluation/build_info.cpp PROPERTIES
                            INCLUDE_DIRECTORIES "${_limbic_build_info_dir}")
# Not installed: ompl_checker.h is the OMPL validity/motion checker bridge (includes OMPL);
# The readers and writers of JSON files (compare_config_json.h, compare_shard_json.h,
# golden_json.h, strict_json.h) include nlohmann/json.
limbic_library(limbic_planning planning
               INTERNAL_HEADERS ompl_checker.h evaluation/compare_config_json.h
                                evaluation/compare_shard_json.h evaluation/golden_json.h
                                evaluation/strict_json.h)
