# Compiler flags of the LIMBIC_SANITIZE and LIMBIC_FUZZ builds (options in the top-level
# CMakeLists.txt). LIMBIC_SANITIZE names the sanitizers of every limbic target:
#   ON (or address)  AddressSanitizer + UndefinedBehaviorSanitizer
#   undefined        UndefinedBehaviorSanitizer alone: no run-time library to preload, so the
#                    Python module is built and its tests run under it too
#   thread           ThreadSanitizer (the worker pool, the threaded flock step, compare --jobs)
# LIMBIC_FUZZ adds libFuzzer's coverage to ASan + UBSan. Third-party libraries are Debian's
# uninstrumented builds.
#
# Run-time options (leak suppressions for third-party code, halt on UB): cmake/sanitizers/env.sh
# for shells (.ci/run sources it), LIMBIC_SANITIZER_TEST_ENV (the same) for ctest tests that
# set their ENVIRONMENT, e.g. tests/fuzz. README: "Fuzzing and sanitizers".

string(TOLOWER "${LIMBIC_SANITIZE}" _limbic_sanitize)
if(_limbic_sanitize MATCHES "^(on|yes|true|1|address)$" OR LIMBIC_FUZZ)
  set(LIMBIC_SANITIZER address)
  set(_limbic_sanitizers address,undefined)
elseif(_limbic_sanitize STREQUAL "undefined")
  set(LIMBIC_SANITIZER undefined)
  set(_limbic_sanitizers undefined)
elseif(_limbic_sanitize STREQUAL "thread")
  set(LIMBIC_SANITIZER thread)
  set(_limbic_sanitizers thread)
elseif(_limbic_sanitize MATCHES "^(off|no|false|0|)$")
  set(LIMBIC_SANITIZER "")
else()
  message(FATAL_ERROR "LIMBIC_SANITIZE=${LIMBIC_SANITIZE}: expected OFF, ON (address), undefined or thread")
endif()

if(LIMBIC_SANITIZER)
  set(LIMBIC_SANITIZER_FLAGS -fsanitize=${_limbic_sanitizers} -fno-omit-frame-pointer)
  if(NOT LIMBIC_SANITIZER STREQUAL "thread")
    list(APPEND LIMBIC_SANITIZER_FLAGS -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${LIMBIC_SANITIZER_FLAGS})
  add_link_options(-fsanitize=${_limbic_sanitizers})
  # CMake's Debug is -O0; -O1 keeps the simulation-heavy tests fast without losing asserts.
  add_compile_options($<$<CONFIG:Debug>:-O1>)
  set(LIMBIC_SANITIZER_TEST_ENV
      "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1"
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/cmake/sanitizers/lsan.supp:print_suppressions=0"
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:report_error_type=1"
      "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${PROJECT_SOURCE_DIR}/cmake/sanitizers/tsan.supp")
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
