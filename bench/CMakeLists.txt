# Google Benchmark programs (figures go to BENCHMARKS.md, with the command that produced them).

# bench_genericity: Pai & Leu's Theorem 2 test (PUMA 560 both halves: target <= 20 ms).
add_executable(bench_genericity genericity_bench.cpp)
target_link_libraries(bench_genericity PRIVATE singscope::symbolic benchmark::benchmark singscope::warnings)
target_include_directories(bench_genericity PRIVATE ${PROJECT_SOURCE_DIR})
