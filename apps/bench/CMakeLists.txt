# Benchmark programs (Google Benchmark); they print figures, they assert nothing.
add_executable(limbic_bench_control bench_control.cpp)
target_link_libraries(limbic_bench_control PRIVATE limbic::control benchmark::benchmark)
