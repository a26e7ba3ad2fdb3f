# Tests of limbic::planning; one file per concept.
limbic_add_test(test_bel_planner SOURCES test_bel_planner.cpp LIBS limbic::planning)
limbic_add_test(test_ompl_planner SOURCES test_ompl_planner.cpp LIBS limbic::planning)
limbic_add_test(test_ompl_checker SOURCES test_ompl_checker.cpp LIBS limbic::planning limbic::ompl)
limbic_add_test(test_path_metrics SOURCES test_path_metrics.cpp LIBS limbic::planning)
limbic_add_test(test_benchmark_log SOURCES test_benchmark_log.cpp LIBS limbic::planning)
limbic_add_test(test_compare SOURCES test_compare.cpp LIBS limbic::planning)
limbic_add_test(test_regress SOURCES test_regress.cpp LIBS limbic::planning nlohmann_json::nlohmann_json)
# The shipped expectations, through the CLI: exits 3 naming the case when a planner regresses.
add_test(NAME regress_golden
         COMMAND limbic regress --golden ${PROJECT_SOURCE_DIR}/tests/golden --jobs 2)
