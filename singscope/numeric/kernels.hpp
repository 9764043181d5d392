// The arithmetic of J(q) and of the one-sided Jacobi SVD written once, generic over the lane type
// (double, or detail::Lanes<W> for W configurations at a time), shared by the scalar API
// (chain_evaluator.cpp, singular_values.cpp) and the batch kernel of the sampler.
#pragma once

#include <limits>

#include "singscope/numeric/chain_evaluator.hpp"
#include "singscope/numeric/lanes.hpp"
#include "singscope/numeric/thresholds.hpp"

namespace singscope::numeric::detail {

/// A frame during the recursion: rotation columns x, y, z and origin p, each 3 lanes.
template <class V>
struct Frame {
  V x[3], y[3], z[3], p[3];
};

template <class V>
SINGSCOPE_INLINE void identity_frame(Frame<V>& f, const V& like) {
  const V zero = broadcast_as(like, 0.0), one = broadcast_as(like, 1.0);
  for (int k = 0; k < 3; ++k) f.x[k] = f.y[k] = f.z[k] = f.p[k] = zero;
  f.x[0] = one;
  f.y[1] = one;
  f.z[2] = one;
}

/// f <- f * Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha), with ct, st = cos, sin of theta.
template <class V>
SINGSCOPE_INLINE void apply_standard(Frame<V>& f, const V& ct, const V& st, const V& d, double a,
                                     double ca, double sa) {
  for (int k = 0; k < 3; ++k) {
    const V u = ct * f.x[k] + st * f.y[k];  // x after Rot_z
    const V w = ct * f.y[k] - st * f.x[k];  // y after Rot_z
    f.p[k] = f.p[k] + d * f.z[k] + a * u;
    const V z = f.z[k];
    f.x[k] = u;
    f.y[k] = ca * w + sa * z;
    f.z[k] = ca * z - sa * w;
  }
}

/// f <- f * Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d).
template <class V>
SINGSCOPE_INLINE void apply_modified(Frame<V>& f, const V& ct, const V& st, const V& d, double a,
                                     double ca, double sa) {
  for (int k = 0; k < 3; ++k) {
    const V y1 = ca * f.y[k] + sa * f.z[k];
    const V z1 = ca * f.z[k] - sa * f.y[k];
    const V x = f.x[k];
    f.p[k] = f.p[k] + a * x + d * z1;
    f.x[k] = ct * x + st * y1;
    f.y[k] = ct * y1 - st * x;
    f.z[k] = z1;
  }
}

/// f <- f * [R | p] for a constant transform (R row-major).
template <class V>
SINGSCOPE_INLINE void apply_fixed(Frame<V>& f, const double* R, const double* p) {
  for (int k = 0; k < 3; ++k) {
    const V x = f.x[k], y = f.y[k], z = f.z[k];
    f.p[k] = f.p[k] + p[0] * x + p[1] * y + p[2] * z;
    f.x[k] = R[0] * x + R[3] * y + R[6] * z;
    f.y[k] = R[1] * x + R[4] * y + R[7] * z;
    f.z[k] = R[2] * x + R[5] * y + R[8] * z;
  }
}

/// f <- f * Rot(axis, q) with c, s = cos q, sin q (Rodrigues: c I + s [k]x + (1 - c) k k^T).
template <class V>
SINGSCOPE_INLINE void apply_axis_rotation(Frame<V>& f, const double* k, const V& c, const V& s) {
  const V one = broadcast_as(c, 1.0);
  const V omc = one - c;
  V m[3][3];
  const double K[3][3] = {{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      m[i][j] = K[i][j] * s + (k[i] * k[j]) * omc;
      if (i == j) m[i][j] = m[i][j] + c;
    }
  for (int r = 0; r < 3; ++r) {
    const V x = f.x[r], y = f.y[r], z = f.z[r];
    f.x[r] = x * m[0][0] + y * m[1][0] + z * m[2][0];
    f.y[r] = x * m[0][1] + y * m[1][1] + z * m[2][1];
    f.z[r] = x * m[0][2] + y * m[1][2] + z * m[2][2];
  }
}

/// A URDF joint: origin, then the motion; records the axis (after the origin) and its point.
template <class V>
SINGSCOPE_INLINE void apply_origin_axis(Frame<V>& f, const CompiledJoint& j, const V& ct,
                                        const V& st, const V& q, V* axis) {
  apply_fixed(f, j.origin_rotation, j.origin_position);
  const double* k = j.axis;
  V w[3];
  for (int r = 0; r < 3; ++r) w[r] = k[0] * f.x[r] + k[1] * f.y[r] + k[2] * f.z[r];
  if (axis != nullptr)
    for (int r = 0; r < 3; ++r) axis[r] = w[r], axis[3 + r] = f.p[r];
  if (j.type == JointType::revolute)
    apply_axis_rotation(f, k, ct, st);
  else
    for (int r = 0; r < 3; ++r) f.p[r] = f.p[r] + q * w[r];
}

/// Forward recursion. ct[i], st[i]: cos, sin of the joint's full theta; q[i]: the joint variable
/// (used for prismatic joints). Writes each joint's axis and axis point into axes[6 i .. 6 i + 5]
/// when axes is not null, and the end frame (after the tool) into `end`.
/// `n` is c.joint_count(), passed so that a caller with a compile-time count gets unrolled loops.
template <class V>
SINGSCOPE_INLINE void forward_kernel(const CompiledChain& c, const V* ct, const V* st, const V* q,
                                     V* axes, Frame<V>& end, int n) {
  identity_frame(end, q[0]);
  const bool modified = c.convention == Convention::modified;
  for (int i = 0; i < n; ++i) {
    const CompiledJoint& j = c.joints[i];
    if (j.origin_axis) {
      apply_origin_axis(end, j, ct[i], st[i], q[i], axes != nullptr ? axes + 6 * i : nullptr);
      continue;
    }
    const V d = j.type == JointType::prismatic ? q[i] + j.d : broadcast_as(q[0], j.d);
    if (!modified && axes != nullptr)
      for (int k = 0; k < 3; ++k) axes[6 * i + k] = end.z[k], axes[6 * i + 3 + k] = end.p[k];
    if (modified)
      apply_modified(end, ct[i], st[i], d, j.a, j.cos_alpha, j.sin_alpha);
    else
      apply_standard(end, ct[i], st[i], d, j.a, j.cos_alpha, j.sin_alpha);
    if (modified && axes != nullptr)
      for (int k = 0; k < 3; ++k) axes[6 * i + k] = end.z[k], axes[6 * i + 3 + k] = end.p[k];
  }
  if (c.has_tool) {
    const CompiledJoint& t = c.tool;
    apply_standard(end, broadcast_as(q[0], t.cos_theta), broadcast_as(q[0], t.sin_theta),
                   broadcast_as(q[0], t.d), t.a, t.cos_alpha, t.sin_alpha);
  }
  if (c.has_tool_origin)
    apply_fixed(end, c.tool_origin.origin_rotation, c.tool_origin.origin_position);
}

/// Selected, scaled Jacobian rows (translational rows / reach, prismatic columns * reach) into jac
/// (column-major, row_count() x joint_count()); n and m are c.joint_count() and c.row_count().
template <class V>
SINGSCOPE_INLINE void jacobian_kernel(const CompiledChain& c, const V* ct, const V* st, const V* q,
                                      V* axes, V* jac, int n, int m) {
  Frame<V> end;
  forward_kernel(c, ct, st, q, axes, end, n);
  const double inv_reach = 1.0 / c.reach;
  const V zero = broadcast_as(q[0], 0.0);
  for (int i = 0; i < n; ++i) {
    const V* z = axes + 6 * i;
    const V* o = axes + 6 * i + 3;
    V col[6];
    if (c.joints[i].type == JointType::revolute) {
      const V r0 = end.p[0] - o[0], r1 = end.p[1] - o[1], r2 = end.p[2] - o[2];
      col[0] = (z[1] * r2 - z[2] * r1) * inv_reach;
      col[1] = (z[2] * r0 - z[0] * r2) * inv_reach;
      col[2] = (z[0] * r1 - z[1] * r0) * inv_reach;
      col[3] = z[0];
      col[4] = z[1];
      col[5] = z[2];
    } else {  // d p / d (q / reach): the reach cancels
      col[0] = z[0];
      col[1] = z[1];
      col[2] = z[2];
      col[3] = col[4] = col[5] = zero;
    }
    for (int r = 0; r < m; ++r) jac[i * m + r] = col[c.rows[r]];
  }
}

/// x . y over n >= 1 entries, the products added in pairs: ((x0 y0 + x1 y1) + (x2 y2 + x3 y3)) +
/// ..., half the chain of dependent additions of a running sum.
template <class V>
SINGSCOPE_INLINE V pair_dot(const V* x, const V* y, int n) {
  if (n == 1) return x[0] * y[0];
  V s = x[0] * y[0] + x[1] * y[1];
  int r = 2;
  for (; r + 1 < n; r += 2) s = s + (x[r] * y[r] + x[r + 1] * y[r + 1]);
  if (r < n) s = s + x[r] * y[r];
  return s;
}

/// Pair `slot` of round `round` of the round-robin ordering of `players` (even) columns (the
/// circle method: column 0 fixed, the others in a ring turning by one place a round, slot i pairs
/// ring places i and players - 1 - i): every pair once in players - 1 rounds, the pairs of a round
/// disjoint; p < q.
SINGSCOPE_INLINE void round_robin_pair(int round, int slot, int players, int& p, int& q) {
  const int ring = players - 1;
  const auto place = [&](int i) { return i == 0 ? 0 : 1 + (i - 1 - round % ring + ring) % ring; };
  p = place(slot);
  q = place(players - 1 - slot);
  if (p > q) {
    const int t = p;
    p = q;
    q = t;
  }
}

/// One-sided (Hestenes) Jacobi on the columns of A (`length` x `count`, column-major, count <=
/// length): sweeps of plane rotations making every column pair orthogonal; afterwards the column
/// norms are the singular values of A (Demmel & Veselic 1992: high relative accuracy; backward
/// error O(epsilon) |A| in any case). A sweep visits the pairs in the round-robin ordering
/// (round_robin_pair; a bye for odd count): the pairs of a round share no column, so their
/// rotations are independent and run side by side (the cyclic row ordering chains every pair to
/// the one before), and it needs fewer sweeps here (PUMA 560: most batches of 8 take 5 sweeps with
/// rotations instead of 6). Per pair: alpha = |a_p|^2, beta = |a_q|^2, gamma = a_p . a_q,
/// zeta = (beta - alpha) / (2 gamma), t = sign(zeta) / (|zeta| + sqrt(1 + zeta^2)), c = 1 /
/// sqrt(1 + t^2), s = c t (Rutishauser's rotation, evaluated without forming zeta); a pair already
/// orthogonal to working precision (gamma^2 <= tol^2 alpha beta) gets the exact identity (c = 1,
/// s = 0), so the result of one lane does not depend on the others, nor on which pairs of a round
/// are skipped together. The squared norms are kept in norm2 (count entries; each recomputed by
/// pair_dot from its column after the column changes, so on return norm2[p] = |a_p|^2 exactly as
/// pair_dot gives it). Entries must be of moderate size (|a| < 1e75) so that squares of squared
/// norms stay finite. If v is not null, the rotations are accumulated into v (count x count,
/// column-major, which the caller initialises, normally to the identity). Returns the number of
/// sweeps that rotated.
template <class V>
SINGSCOPE_INLINE int hestenes_kernel(V* a, int length, int count, V* v, V* norm2) {
  const double tol =
      thresholds::jacobi_orthogonality_factor * length * std::numeric_limits<double>::epsilon();
  const V one = broadcast_as(a[0], 1.0), zero = broadcast_as(a[0], 0.0);
  for (int p = 0; p < count; ++p) norm2[p] = pair_dot(a + p * length, a + p * length, length);
  const int players = count + count % 2;
  constexpr int group = 4;  // pairs of a round whose rotations are computed before any is applied
  int sweep = 0;
  for (; sweep < thresholds::jacobi_max_sweeps; ++sweep) {
    bool rotated = false;
    for (int round = 0; round < players - 1; ++round) {
      for (int first = 0; first < players / 2; first += group) {
        const int slots = players / 2 - first < group ? players / 2 - first : group;
        int ps[group], qs[group];
        V cs[group], ss[group];
        bool any = false;
        for (int k = 0; k < slots; ++k) {
          int p, q;
          round_robin_pair(round, first + k, players, p, q);
          ps[k] = p;
          qs[k] = q;
          if (q >= count) continue;  // the bye
          const V alpha = norm2[p], beta = norm2[q];
          const V gamma = pair_dot(a + p * length, a + q * length, length);
          // Rotate when gamma^2 > tol^2 alpha beta (no square roots for the test).
          const V gamma2 = gamma * gamma;
          const V bound2 = (tol * tol) * alpha * beta;
          // t = num / den = sign(beta - alpha) 2 gamma / (|beta - alpha| + sqrt((beta - alpha)^2 +
          // 4 gamma^2)), the smaller root of t^2 + 2 zeta t - 1 = 0; then c = den / h, s = num / h
          // with h = sqrt(den^2 + num^2): two square roots and one division per pair.
          const V diff = beta - alpha;
          const V root = vsqrt(diff * diff + 4.0 * gamma2);
          const V den = vabs(diff) + root;
          const V num = vcopysign(one, diff) * (2.0 * gamma);
          const V inv = one / vsqrt(den * den + num * num);
          cs[k] = select_gt(gamma2, bound2, den * inv, one);
          ss[k] = select_gt(gamma2, bound2, num * inv, zero);
          any |= any_gt(gamma2, bound2);
        }
        if (!any) continue;
        rotated = true;
        for (int k = 0; k < slots; ++k) {
          if (qs[k] >= count) continue;
          const V c = cs[k], s = ss[k];
          V* ap = a + ps[k] * length;
          V* aq = a + qs[k] * length;
          // The new squared norms as pair_dot() adds them (zero + first pair is the pair: >= 0).
          V np = zero, nq = zero;
          int r = 0;
          for (; r + 1 < length; r += 2) {
            const V x0 = ap[r], y0 = aq[r], x1 = ap[r + 1], y1 = aq[r + 1];
            const V u0 = c * x0 - s * y0, w0 = s * x0 + c * y0;
            const V u1 = c * x1 - s * y1, w1 = s * x1 + c * y1;
            ap[r] = u0;
            aq[r] = w0;
            ap[r + 1] = u1;
            aq[r + 1] = w1;
            np = np + (u0 * u0 + u1 * u1);
            nq = nq + (w0 * w0 + w1 * w1);
          }
          if (r < length) {
            const V x = ap[r], y = aq[r];
            const V u = c * x - s * y, w = s * x + c * y;
            ap[r] = u;
            aq[r] = w;
            np = np + u * u;
            nq = nq + w * w;
          }
          norm2[ps[k]] = np;
          norm2[qs[k]] = nq;
          if (v != nullptr) {
            V* vp = v + ps[k] * count;
            V* vq = v + qs[k] * count;
            for (int i = 0; i < count; ++i) {
              const V x = vp[i], y = vq[i];
              vp[i] = c * x - s * y;
              vq[i] = s * x + c * y;
            }
          }
        }
      }
    }
    if (!rotated) break;
  }
  return sweep;
}

}  // namespace singscope::numeric::detail
