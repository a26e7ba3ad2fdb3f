# Tests of limbic::control; one file per concept.
foreach(concept
    bel_unit
    quadrotor_model
    mixer
    simulator
    config_yaml
    takeoff
    square_tracking
    disturbance_rejection
    parameter_uncertainty
    divergence)
  limbic_add_test(control_${concept}_test SOURCES ${concept}_test.cpp LIBS limbic::control)
endforeach()

# The optional Ceres integration has its own tests.
foreach(concept gain_tuning shipped_pid_gains)
  limbic_add_test(control_${concept}_test SOURCES ${concept}_test.cpp LIBS limbic::control_tuning)
endforeach()

# The co-design loop (planning/codesign.*) on a diverging plant and a colliding flight.
limbic_add_test(control_codesign_divergence_test SOURCES codesign_divergence_test.cpp LIBS limbic::planning)

# The fly and tune commands' output and bad-input contract, through the built executable.
limbic_add_test(fly_outputs_test SOURCES ${PROJECT_SOURCE_DIR}/tests/apps/fly_outputs_test.cpp LIBS)
target_compile_definitions(fly_outputs_test PRIVATE LIMBIC_EXECUTABLE="$<TARGET_FILE:limbic>")
add_dependencies(fly_outputs_test limbic)
