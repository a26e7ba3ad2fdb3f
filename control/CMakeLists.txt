# limbic::control — quadrotor model, BEL unit, controllers, scenarios. Uses neither geometry
# nor planning.
add_library(limbic_control
  quadrotor_model.cpp
  reference.cpp
  cascade.cpp
  pid_controller.cpp
  belbic_controller.cpp
  controller.cpp
  simulator.cpp
  scenario.cpp
  yaml_fields.cpp
)
add_library(limbic::control ALIAS limbic_control)
target_include_directories(limbic_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(limbic_control PUBLIC Eigen3::Eigen yaml-cpp)
# The shipped parameter and gain files (os4_params.yaml, *_gains.yaml) are the defaults.
target_compile_definitions(limbic_control PRIVATE
  LIMBIC_CONTROL_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")

# limbic::control_tuning — offline gain fitting with Ceres, the optional integration of control.
add_library(limbic_control_tuning gain_tuning.cpp)
add_library(limbic::control_tuning ALIAS limbic_control_tuning)
target_link_libraries(limbic_control_tuning PUBLIC limbic::control PRIVATE Ceres::ceres)
