# limbic::planning — planners and the co-design loop; uses geometry and control.
# OMPL is a private detail: no public header of this module includes it.
add_library(limbic_planning
  # --- planner family: one source per planner, one registry line each ---
  planner.cpp
  stop_condition.cpp
  planner_registry.cpp
  ompl_planner.cpp
  ompl_checker.cpp
  bel_planner.cpp
  navigation_grid.cpp
  path_shortcut.cpp
  codesign.cpp
  # --- metrics, comparison harness, benchmark logs, regression suite ---
  path_metrics.cpp
  output_format.cpp
  plan_output.cpp
  benchmark_log.cpp
  compare.cpp
  regress.cpp
)
add_library(limbic::planning ALIAS limbic_planning)
target_include_directories(limbic_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(limbic_planning
  PUBLIC limbic::geometry limbic::control
  PRIVATE limbic::ompl nlohmann_json::nlohmann_json Threads::Threads)
