// Instantiates the lane-generic kernels for Lanes<batch_width> in three instruction sets and
// dispatches once per process on what the CPU supports (GCC function-target attributes, so the
// build stays portable: no -march flag).
#include "singscope/numeric/batch_kernel.hpp"

#include <cstring>
#include <initializer_list>

#include "singscope/numeric/kernels.hpp"

namespace singscope::numeric::detail {

namespace {

using V = Lanes<batch_width>;

SINGSCOPE_INLINE void load_trig(const CompiledChain& c, const double* q, V* qv, V* ct, V* st,
                                int n) {
  for (int i = 0; i < n; ++i) {
    for (int l = 0; l < batch_width; ++l) qv[i].v[l] = q[i * batch_width + l];
    const CompiledJoint& j = c.joints[i];
    if (j.type == JointType::revolute) {
      sincos_lanes(qv[i] + j.theta, st[i], ct[i]);
    } else {
      ct[i] = V::broadcast(j.cos_theta);
      st[i] = V::broadcast(j.sin_theta);
    }
  }
}

/// The whole evaluation for n joints and m rows; called with literal sizes for the common shapes
/// so that every loop is unrolled.
SINGSCOPE_INLINE void evaluate_sized(const CompiledChain& c, const double* q,
                                     BatchSingularValues& out, int n, int m) {
  V qv[max_batch_joints], ct[max_batch_joints], st[max_batch_joints];
  V axes[6 * max_batch_joints], jac[6 * max_batch_joints], at[6 * max_batch_joints];
  load_trig(c, q, qv, ct, st, n);
  jacobian_kernel(c, ct, st, qv, axes, jac, n, m);
  V* a = jac;
  int length = m, count = n;
  if (m < n) {
    for (int col = 0; col < n; ++col)
      for (int r = 0; r < m; ++r) at[r * n + col] = jac[col * m + r];
    a = at;
    length = n;
    count = m;
  }
  V norms[6];
  hestenes_kernel(a, length, count, static_cast<V*>(nullptr), norms);
  for (int k = 0; k < count; ++k) norms[k] = vsqrt(norms[k]);
  V lo = norms[0], hi = norms[0], prod = norms[0];
  for (int k = 1; k < count; ++k) {
    lo = vmin(lo, norms[k]);
    hi = vmax(hi, norms[k]);
    prod = prod * norms[k];
  }
  for (int l = 0; l < batch_width; ++l) {
    out.sigma_min[l] = lo.v[l];
    out.sigma_max[l] = hi.v[l];
    out.manipulability[l] = prod.v[l];
  }
}

SINGSCOPE_INLINE void evaluate_impl(const CompiledChain& c, const double* q,
                                    BatchSingularValues& out) {
  const int n = c.joint_count(), m = c.row_count();
  if (n == 6 && m == 6)
    evaluate_sized(c, q, out, 6, 6);
  else if (n == 3 && m == 3)
    evaluate_sized(c, q, out, 3, 3);
  else if (n == 7 && m == 6)
    evaluate_sized(c, q, out, 7, 6);
  else if (n == 2 && m == 2)
    evaluate_sized(c, q, out, 2, 2);
  else
    evaluate_sized(c, q, out, n, m);
}

SINGSCOPE_INLINE void jacobian_impl(const CompiledChain& c, const double* q, double* out) {
  V qv[max_batch_joints], ct[max_batch_joints], st[max_batch_joints];
  V axes[6 * max_batch_joints], jac[6 * max_batch_joints];
  load_trig(c, q, qv, ct, st, c.joint_count());
  jacobian_kernel(c, ct, st, qv, axes, jac, c.joint_count(), c.row_count());
  std::memcpy(out, static_cast<const void*>(jac),
              sizeof(double) * batch_width * c.row_count() * c.joint_count());
}

[[gnu::target("avx512f,prefer-vector-width=512")]] void evaluate_avx512(const CompiledChain& c,
                                                                        const double* q,
                                                                        BatchSingularValues& out) {
  evaluate_impl(c, q, out);
}
[[gnu::target("avx2")]] void evaluate_avx2(const CompiledChain& c, const double* q,
                                           BatchSingularValues& out) {
  evaluate_impl(c, q, out);
}
void evaluate_baseline(const CompiledChain& c, const double* q, BatchSingularValues& out) {
  evaluate_impl(c, q, out);
}
[[gnu::target("avx512f,prefer-vector-width=512")]] void jacobian_avx512(const CompiledChain& c,
                                                                        const double* q,
                                                                        double* out) {
  jacobian_impl(c, q, out);
}
[[gnu::target("avx2")]] void jacobian_avx2(const CompiledChain& c, const double* q, double* out) {
  jacobian_impl(c, q, out);
}
void jacobian_baseline(const CompiledChain& c, const double* q, double* out) {
  jacobian_impl(c, q, out);
}

bool supported(BatchVariant variant) {
  __builtin_cpu_init();
  switch (variant) {
    case BatchVariant::avx512:
      return __builtin_cpu_supports("avx512f");
    case BatchVariant::avx2:
      return __builtin_cpu_supports("avx2");
    case BatchVariant::baseline:
      return true;
  }
  return false;
}

BatchVariant detect() {
  for (const BatchVariant v : {BatchVariant::avx512, BatchVariant::avx2})
    if (supported(v)) return v;
  return BatchVariant::baseline;
}

BatchVariant isa() {
  static const BatchVariant chosen = detect();
  return chosen;
}

void evaluate_on(BatchVariant variant, const CompiledChain& chain, const double* q,
                 BatchSingularValues& out) {
  switch (variant) {
    case BatchVariant::avx512:
      evaluate_avx512(chain, q, out);
      return;
    case BatchVariant::avx2:
      evaluate_avx2(chain, q, out);
      return;
    case BatchVariant::baseline:
      evaluate_baseline(chain, q, out);
      return;
  }
}

}  // namespace

void evaluate_batch(const CompiledChain& chain, const double* q, BatchSingularValues& out) {
  evaluate_on(isa(), chain, q, out);
}

void jacobian_batch(const CompiledChain& chain, const double* q, double* jac) {
  switch (isa()) {
    case BatchVariant::avx512:
      jacobian_avx512(chain, q, jac);
      return;
    case BatchVariant::avx2:
      jacobian_avx2(chain, q, jac);
      return;
    case BatchVariant::baseline:
      jacobian_baseline(chain, q, jac);
      return;
  }
}

bool evaluate_batch_variant(BatchVariant variant, const CompiledChain& chain, const double* q,
                            BatchSingularValues& out) {
  if (!supported(variant)) return false;
  evaluate_on(variant, chain, q, out);
  return true;
}

const char* batch_instruction_set() {
  switch (isa()) {
    case BatchVariant::avx512:
      return "avx512";
    case BatchVariant::avx2:
      return "avx2";
    case BatchVariant::baseline:
      return "baseline";
  }
  return "baseline";
}

}  // namespace singscope::numeric::detail
