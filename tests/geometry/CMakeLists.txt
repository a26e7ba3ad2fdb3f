# Tests of limbic::geometry; one file per concept.
limbic_add_test(test_collision_checker SOURCES test_collision_checker.cpp LIBS limbic::geometry)
limbic_add_test(test_world_loading SOURCES test_world_loading.cpp LIBS limbic::geometry)
limbic_add_test(test_obstacle_index SOURCES test_obstacle_index.cpp LIBS limbic::geometry)
limbic_add_test(test_world_trust SOURCES test_world_trust.cpp LIBS limbic::geometry)
limbic_add_test(test_world_errors SOURCES test_world_errors.cpp LIBS limbic::geometry)
limbic_add_test(test_motion SOURCES test_motion.cpp LIBS limbic::geometry)
limbic_add_test(test_triangle_mesh SOURCES test_triangle_mesh.cpp LIBS limbic::geometry)

if(LIMBIC_BUILD_BENCHMARKS)
  add_executable(bench_collision_checker bench_collision_checker.cpp)
  target_link_libraries(bench_collision_checker PRIVATE limbic::geometry benchmark::benchmark)
  target_compile_definitions(bench_collision_checker PRIVATE LIMBIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
