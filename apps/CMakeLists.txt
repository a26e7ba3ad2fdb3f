add_executable(limbic
  main.cpp
  cmd_world.cpp
  cmd_plan.cpp
  cmd_compare.cpp
  cmd_regress.cpp
  cmd_fly.cpp
  cmd_tune.cpp
  codesign_flight.cpp
  plotting.cpp
  cli_options.cpp
)
target_link_libraries(limbic PRIVATE
  limbic::geometry limbic::control limbic::control_tuning limbic::planning
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(limbic PRIVATE LIMBIC_VERSION="${PROJECT_VERSION}")
target_compile_definitions(limbic PRIVATE LIMBIC_PLOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plot")
if(LIMBIC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
