# limbic::planning — planners and the co-design loop; uses geometry and control.
add_library(limbic_planning INTERFACE)
add_library(limbic::planning ALIAS limbic_planning)
target_include_directories(limbic_planning INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(limbic_planning INTERFACE limbic::geometry limbic::control)
