# Run-time options of the LIMBIC_SANITIZE and LIMBIC_FUZZ builds. From the repository root,
# before building (gtest discovery runs the test binaries) and running their tests:
#   . cmake/sanitizers/env.sh
# Suppressions cover third-party code only (cmake/sanitizers/lsan.supp).
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1"
export LSAN_OPTIONS="suppressions=$PWD/cmake/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:report_error_type=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/cmake/sanitizers/tsan.supp"
