// The numeric thresholds of the numeric backend, named and documented in one place so that the
// reports can print the values they used and the tests can refer to them by name.
#pragma once

namespace singscope::numeric::thresholds {

/// A sample is near-singular when its normalised smallest singular value sigma_min / sigma_max
/// (of the task Jacobian with translational rows divided by the reach) is below this value.
/// 1e-3 means the tool can move a thousand times less easily in its worst direction than in its
/// best: a condition number above 1000.
inline constexpr double near_singular = 1e-3;

/// A point has a rank drop (it is numerically singular) when sigma_min / sigma_max is below this.
/// Points Newton-projected onto a factor's zero set reach |s| ~ 1e-15, where a true singularity
/// function leaves sigma_min / sigma_max ~ 1e-14; a fake factor leaves O(1e-2) or more.
inline constexpr double rank_drop = 1e-8;

/// A near-singular sample is explained by a singularity function s when its first-order distance
/// |s(q)| / |grad s(q)| to the zero set of s is below this (joint-space units: rad or m). A sample
/// with sigma_min / sigma_max < 1e-3 lies within ~1e-3 .. 1e-2 of the singular set for the
/// catalogue's arms; 0.05 leaves margin without explaining random points (quasi-random samples are
/// typically ~0.5 away from a given surface).
inline constexpr double explained_distance = 0.05;

/// Newton projection onto s = 0 has converged when |s| <= this * (sum of |coefficients| of s).
inline constexpr double projection_residual = 1e-14;

/// Witness search (Gauss-Newton on det = 0, grad det = 0) reports a candidate when the scaled
/// residual |(det, grad det)| / scale is below this.
inline constexpr double witness_residual = 1e-9;

/// Two witness candidates closer than this (max-norm, joint units) are the same point.
inline constexpr double witness_merge_distance = 1e-6;

/// One-sided Jacobi: a column pair counts as orthogonal when |a_p . a_q| <= this * length *
/// epsilon * |a_p| |a_q| (length = rows of the orthogonalised matrix).
inline constexpr double jacobi_orthogonality_factor = 1.0;

/// One-sided Jacobi gives up after this many sweeps (6x6 Jacobians need 5 to 8).
inline constexpr int jacobi_max_sweeps = 40;

}  // namespace singscope::numeric::thresholds
