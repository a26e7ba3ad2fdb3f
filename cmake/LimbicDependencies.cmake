# Every dependency is a Debian 12 package; see setup.sh.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Ceres 2 REQUIRED)
find_package(Threads REQUIRED)

# Debian's OMPL 1.5.2 config only sets variables; wrap them in an imported target so the
# rest of the build links targets only.
find_package(ompl 1.5 REQUIRED)
if(NOT TARGET limbic::ompl)
  add_library(limbic::ompl INTERFACE IMPORTED)
  # OMPL_LIBRARIES lists a bare "ode" that Debian's libompl does not need; keep real files.
  set(_limbic_ompl_libs "")
  foreach(_lib IN LISTS OMPL_LIBRARIES)
    if(EXISTS "${_lib}")
      list(APPEND _limbic_ompl_libs "${_lib}")
    endif()
  endforeach()
  target_include_directories(limbic::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(limbic::ompl INTERFACE ${_limbic_ompl_libs})
endif()

if(LIMBIC_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(LIMBIC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
