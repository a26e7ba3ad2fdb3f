add_executable(limbic
  main.cpp
  cmd_world.cpp
)
target_link_libraries(limbic PRIVATE
  limbic::geometry limbic::control limbic::planning
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(limbic PRIVATE LIMBIC_VERSION="${PROJECT_VERSION}")
