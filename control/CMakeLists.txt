# limbic::control — quadrotor model, BEL unit, controllers. Uses neither geometry nor planning.
add_library(limbic_control INTERFACE)
add_library(limbic::control ALIAS limbic_control)
target_include_directories(limbic_control INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(limbic_control INTERFACE Eigen3::Eigen)
