find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_assembly bench_assembly.cpp)
  target_link_libraries(bench_assembly PRIVATE slipscale benchmark::benchmark)
else()
  message(STATUS "slipscale: Google Benchmark not found, perf/ benchmarks skipped")
endif()

# Time per linear solve of the sliding test's mechanical system (perf/linear_crossover.py
# --per-solve); a plain driver, built with or without Google Benchmark.
add_executable(bench_linear bench_linear.cpp)
target_link_libraries(bench_linear PRIVATE slipscale)
