include(GoogleTest)

# limbic_add_test(<name> SOURCES <files...> LIBS <targets...>)
# One executable per concept; LIMBIC_SOURCE_DIR lets fixtures load the shipped worlds.
function(limbic_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LIMBIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             LIMBIC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

add_subdirectory(geometry)
add_subdirectory(control)
add_subdirectory(planning)
add_subdirectory(apps)
add_subdirectory(fuzz)
