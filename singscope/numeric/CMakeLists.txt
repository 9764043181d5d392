# numeric/: compiled J(q), SVD sampling, agreement checks. Never depends on GiNaC.
add_library(singscope_numeric
  chain_evaluator.cpp
  singular_values.cpp
  batch_kernel.cpp
  svd_sampling.cpp
  trig_polynomial_eval.cpp
  agreement.cpp
  path_sampling.cpp
  condition_thresholds.cpp
  chain_equivalence.cpp
)
add_library(singscope::numeric ALIAS singscope_numeric)
target_link_libraries(singscope_numeric
  PUBLIC singscope::vocabulary Eigen3::Eigen
  PRIVATE singscope::warnings)
# sqrt without errno lets the lane loops vectorise; the kernels never take sqrt of a negative.
# No contraction of a * b + c into fused multiply-adds: GCC contracts in C++ even with -std=c++20
# (ISO mode turns it off only for C), and the AVX-512 variant of the batch kernel has FMA while
# AVX2 (as compiled here) and baseline x86-64 have not, so the variants gave different bits.
target_compile_options(singscope_numeric PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -ffp-contract=off>)
find_package(Threads REQUIRED)
target_link_libraries(singscope_numeric PRIVATE Threads::Threads)
