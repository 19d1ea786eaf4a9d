# One Google Benchmark executable for the kernels; each topic adds its own bench/<topic>_bench.cpp.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(lumis_bench_kernels ${bench_sources})
target_link_libraries(lumis_bench_kernels PRIVATE lumis benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(lumis_bench_kernels PRIVATE LUMIS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")

# The benchmarks are not timed in CTest, but they must start: every registration (some run in
# static initializers) and the list of what they measure.
add_test(NAME BenchKernels.ListsEveryBenchmark COMMAND lumis_bench_kernels --benchmark_list_tests)
set_tests_properties(BenchKernels.ListsEveryBenchmark PROPERTIES LABELS unit TIMEOUT 60)
