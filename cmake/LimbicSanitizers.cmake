# Compiler flags of the LIMBIC_SANITIZE and LIMBIC_FUZZ builds (options in the top-level
# CMakeLists.txt). Both instrument every limbic target with ASan + UBSan; third-party
# libraries are Debian's uninstrumented builds.
#
# Run-time options (leak suppressions for third-party code, halt on UB): cmake/sanitizers/env.sh
# for shells (.ci/run sources it), LIMBIC_SANITIZER_TEST_ENV (the same) for ctest tests that
# set their ENVIRONMENT, e.g. tests/fuzz. README: "Fuzzing and sanitizers".

if(LIMBIC_SANITIZE OR LIMBIC_FUZZ)
  set(LIMBIC_SANITIZER_FLAGS
      -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${LIMBIC_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # CMake's Debug is -O0; -O1 keeps the simulation-heavy tests fast without losing asserts.
  add_compile_options($<$<CONFIG:Debug>:-O1>)
  set(LIMBIC_SANITIZER_TEST_ENV
      "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1"
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/cmake/sanitizers/lsan.supp:print_suppressions=0"
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:report_error_type=1")
endif()

if(LIMBIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LIMBIC_FUZZ=ON needs clang (libFuzzer), e.g. "
                        "-DCMAKE_CXX_COMPILER=clang++; this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage instrumentation for everything compiled here; the fuzz targets themselves link
  # with -fsanitize=fuzzer (libFuzzer's main), see tests/fuzz/CMakeLists.txt.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
