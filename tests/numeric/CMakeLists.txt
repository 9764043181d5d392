# tests/numeric/: the numeric backend against independent oracles (finite differences, a
# long-double SVD, the published PUMA factors).
singscope_add_test(numeric_chain_evaluator SOURCES test_chain_evaluator.cpp LIBS singscope::numeric)
# It compares lane arithmetic (lanes.hpp) compiled here with the library's, so it needs the
# library's floating-point options (no multiply-add contraction, singscope/numeric/CMakeLists.txt).
target_compile_options(test_numeric_chain_evaluator PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno -ffp-contract=off>)
singscope_add_test(numeric_singular_values SOURCES test_singular_values.cpp LIBS singscope::numeric)
singscope_add_test(numeric_svd_sampling SOURCES test_svd_sampling.cpp LIBS singscope::numeric)
singscope_add_test(numeric_agreement SOURCES test_agreement.cpp LIBS singscope::numeric)
singscope_add_test(numeric_chain_equivalence SOURCES test_chain_equivalence.cpp LIBS singscope::numeric)
