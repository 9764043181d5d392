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

# bench_codegen: the header `singscope codegen puma560` writes (J + s_i + gradients + distances,
# target <= 200 ns per call) next to KDL's Jacobian and Eigen's SVD, the per-cycle cost it replaces.
set(puma_generated ${CMAKE_CURRENT_BINARY_DIR}/generated/puma560_generated.hpp)
add_custom_command(OUTPUT ${puma_generated}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0  # as in scripts/sanitize.sh
          $<TARGET_FILE:singscope> codegen puma560 --lang cpp --namespace puma560_generated -o ${puma_generated}
  DEPENDS singscope
  COMMENT "Generating the PUMA 560 header (singscope codegen)"
  VERBATIM)
add_executable(bench_codegen codegen_bench.cpp ${puma_generated})
target_include_directories(bench_codegen PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(bench_codegen PRIVATE benchmark::benchmark Eigen3::Eigen singscope::warnings)
if(OROCOS_KDL_FOUND)
  target_link_libraries(bench_codegen PRIVATE PkgConfig::OROCOS_KDL)
  target_compile_definitions(bench_codegen PRIVATE SINGSCOPE_BENCH_KDL EIGEN_MAX_ALIGN_BYTES=16)
endif()
