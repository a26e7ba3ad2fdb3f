# limbic::control — quadrotor model, BEL unit, controllers, scenarios. Uses neither geometry
# nor planning.
add_library(limbic_control
  quadrotor_model.cpp
  reference.cpp
  cascade.cpp
  pid_controller.cpp
  belbic_controller.cpp
  geometric_controller.cpp
  controller.cpp
  simulator.cpp
  scenario.cpp
  yaml_fields.cpp
  data_dir.cpp
  flocking.cpp
  neighbor_grid.cpp
  flock_controllers.cpp
  flock_simulation.cpp
  flock_scenarios.cpp
  flock_quadrotor.cpp
  worker_pool.cpp
)
add_library(limbic::control ALIAS limbic_control)
target_link_libraries(limbic_control PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads)
# The shipped parameter and gain files (os4_params.yaml, *_gains.yaml) are the defaults; they
# are looked up at run time (data_dir.cpp), relative to the running executable.
target_compile_definitions(limbic_control PRIVATE
  LIMBIC_DATA_DIR_FROM_BINDIR="${LIMBIC_DATA_DIR_FROM_BINDIR}")
limbic_library(limbic_control control)

# The fuzz build needs the loaders only.
if(LIMBIC_FUZZ)
  return()
endif()

# limbic::control_tuning — offline gain fitting with Ceres, the optional integration of control.
add_library(limbic_control_tuning gain_tuning.cpp)
add_library(limbic::control_tuning ALIAS limbic_control_tuning)
target_link_libraries(limbic_control_tuning PUBLIC limbic::control PRIVATE Ceres::ceres)
# gain_tuning.h is installed with control's headers; its include directories come from control.
set_target_properties(limbic_control_tuning PROPERTIES EXPORT_NAME control_tuning)
install(TARGETS limbic_control_tuning EXPORT limbic-control_tuning-targets)
install(EXPORT limbic-control_tuning-targets NAMESPACE limbic:: DESTINATION ${LIMBIC_INSTALL_CMAKEDIR})
