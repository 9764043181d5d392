// The sampler's hot loop: J(q) and its singular values for batch_width configurations at once,
// one configuration per SIMD lane, compiled for AVX-512, AVX2 and baseline x86-64 and chosen at
// run time. Results are bit-identical across these (no fused multiply-add: the library is built
// with -ffp-contract=off; sin/cos are our own, sqrt and division are correctly rounded).
#pragma once

#include "singscope/numeric/chain_evaluator.hpp"

namespace singscope::numeric::detail {

inline constexpr int batch_width = 8;
/// Chains with more joints than this are sampled one configuration at a time.
inline constexpr int max_batch_joints = 12;

/// Per lane: smallest and largest singular value and their product over all min(rows, cols)
/// values (Yoshikawa's manipulability sqrt(det(J J^T)) for rows <= cols).
struct BatchSingularValues {
  double sigma_min[batch_width];
  double sigma_max[batch_width];
  double manipulability[batch_width];
};

/// q[i * batch_width + lane] is joint i of configuration `lane`; chain.joint_count() must be in
/// 1 .. max_batch_joints.
void evaluate_batch(const CompiledChain& chain, const double* q, BatchSingularValues& out);

/// Jacobians only (for tests and benchmarks): jac[(col * rows + row) * batch_width + lane].
void jacobian_batch(const CompiledChain& chain, const double* q, double* jac);

/// "avx512", "avx2" or "baseline": the variant evaluate_batch() runs on this machine.
const char* batch_instruction_set();

/// The compiled variants of evaluate_batch(), for tests that check they give the same bits.
enum class BatchVariant { avx512, avx2, baseline };

/// evaluate_batch() on the given variant; false (out untouched) when this CPU cannot run it.
bool evaluate_batch_variant(BatchVariant variant, const CompiledChain& chain, const double* q,
                            BatchSingularValues& out);

}  // namespace singscope::numeric::detail
