# Benchmarks print figures; they are not pass/fail tests and are not part of ctest.
find_package(benchmark REQUIRED)
add_executable(fpi_bench_core bench_core.cpp)
target_link_libraries(fpi_bench_core PRIVATE fpi_core benchmark::benchmark)
