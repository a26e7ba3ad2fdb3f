# Tests of limbic::geometry; one file per concept.
limbic_add_test(test_collision_checker SOURCES test_collision_checker.cpp LIBS limbic::geometry)
limbic_add_test(test_world_loading SOURCES test_world_loading.cpp LIBS limbic::geometry)
limbic_add_test(test_world_errors SOURCES test_world_errors.cpp LIBS limbic::geometry)
limbic_add_test(test_motion SOURCES test_motion.cpp LIBS limbic::geometry)
limbic_add_test(test_triangle_mesh SOURCES test_triangle_mesh.cpp LIBS limbic::geometry)
