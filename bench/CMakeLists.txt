# Google Benchmark programs (figures go to BENCHMARKS.md, with the command that produced them).

# bench_numeric: J(q) + singular values per sample, against the baseline a user would write.
add_executable(bench_numeric numeric_bench.cpp)
target_link_libraries(bench_numeric PRIVATE singscope::numeric benchmark::benchmark singscope::warnings)
target_include_directories(bench_numeric PRIVATE ${PROJECT_SOURCE_DIR})
# Optional baseline: KDL ChainJntToJacSolver + Eigen JacobiSVD (Debian liborocos-kdl-dev). KDL's
# Eigen types need 16-byte alignment whatever the target flags, or they crash.
pkg_check_modules(OROCOS_KDL QUIET IMPORTED_TARGET orocos-kdl)
if(OROCOS_KDL_FOUND)
  target_link_libraries(bench_numeric PRIVATE PkgConfig::OROCOS_KDL)
  target_compile_definitions(bench_numeric PRIVATE SINGSCOPE_BENCH_KDL EIGEN_MAX_ALIGN_BYTES=16)
else()
  message(STATUS "bench_numeric: liborocos-kdl-dev not found, the KDL baseline is left out")
endif()

# bench_genericity: Pai & Leu's Theorem 2 test (PUMA 560 both halves: target <= 20 ms).
add_executable(bench_genericity genericity_bench.cpp)
target_link_libraries(bench_genericity PRIVATE singscope::symbolic benchmark::benchmark singscope::warnings)
target_include_directories(bench_genericity PRIVATE ${PROJECT_SOURCE_DIR})

# bench_symbolic: Jacobian + det J + factors + classification (PUMA 560 symbolic <= 5 ms, UR5
# numeric <= 20 ms, a seeded random rational 6R <= 10 s).
add_executable(bench_symbolic symbolic_bench.cpp)
target_link_libraries(bench_symbolic PRIVATE singscope::symbolic benchmark::benchmark singscope::warnings)
target_include_directories(bench_symbolic PRIVATE ${PROJECT_SOURCE_DIR})

# bench_singular_set: singular set of non-square J (LBR iiwa <= 1 s, 5-joint arm <= 1 s, Panda
# and Gen3 <= 10 s or complete = false).
add_executable(bench_singular_set singular_set_bench.cpp)
target_link_libraries(bench_singular_set PRIVATE singscope::symbolic benchmark::benchmark singscope::warnings)
target_include_directories(bench_singular_set PRIVATE ${PROJECT_SOURCE_DIR})
