add_executable(lumis_bench_kernels kernels_bench.cpp)
target_link_libraries(lumis_bench_kernels PRIVATE lumis benchmark::benchmark benchmark::benchmark_main)
