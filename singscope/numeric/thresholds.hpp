// The numeric thresholds of the numeric backend, named and documented in one place so that the
// reports can print the values they used and the tests can refer to them by name. Each says what
// it is relative to. Two normalisations make them independent of the arm's units:
// - the task Jacobian's translational rows are divided by the arm's reach (the sum of its link
//   lengths, offsets and prismatic strokes, NumericChain::reach), so sigma ratios are unitless;
// - joint-space distances are measured in normalised coordinates: radians for a revolute joint,
//   length / reach for a prismatic one (numeric::coordinate_scales()), so 0.3 means 0.3 rad or
//   30% of the arm's size, whether the arm is given in metres or millimetres.
#pragma once

namespace singscope::numeric::thresholds {

/// A sample is near-singular when its normalised smallest singular value sigma_min / sigma_max
/// (of the task Jacobian with translational rows divided by the reach and prismatic columns
/// multiplied by it) is below this value.
/// 1e-3 means the tool can move a thousand times less easily in its worst direction than in its
/// best: a condition number above 1000.
inline constexpr double near_singular = 1e-3;

/// A point has a rank drop (it is numerically singular) when sigma_min / sigma_max (as above) is
/// below this.
/// Points Newton-projected onto a factor's zero set reach |s| ~ 1e-15, where a true singularity
/// function leaves sigma_min / sigma_max ~ 1e-14; a fake factor leaves O(1e-2) or more.
inline constexpr double rank_drop = 1e-8;

/// A near-singular sample is explained by a singularity function s when its first-order distance
/// |s(q)| / |grad s(q)| to the zero set of s is below this, in the normalised coordinates above
/// (grad taken with respect to q_j / scale_j: rad, or length / reach). Away
/// from other factors sigma_min grows linearly with that distance, but near the intersection of
/// two factors' zero sets it grows with the product of the two distances, so a sample with
/// sigma_min / sigma_max < 1e-3 can lie 0.2 rad from both (measured: PUMA 560, 1e6 samples,
/// worst 0.20). 0.3 leaves margin and still leaves most samples near a dropped factor
/// unexplained (quasi-random samples lie ~1 rad from an unrelated surface).
inline constexpr double explained_distance = 0.3;

/// A non-square arm's near-singular sample may be explained by a path through the near-singular
/// region to a rank drop (numeric::explain_non_square): the rank drop must lie within this
/// normalised max-norm distance of the sample (the path's every point within explained_distance
/// of the near-singular region). Panda's thin slab of condition number > 1000 about the stretched
/// elbow reaches 1.2 to 1.3 rad from the singular set (measured: 4000 and 10000 samples); 1.6
/// leaves margin, where the projection used to be allowed pi.
inline constexpr double slab_path_length = 1.6;

/// Newton projection onto s = 0 has converged when |s| <= this * (sum of |coefficients| of s)
/// (relative to the polynomial's own coefficient scale).
inline constexpr double projection_residual = 1e-14;

/// Witness search (Gauss-Newton on det = 0, grad det = 0) reports a candidate when the scaled
/// residual |(det, grad det)| / scale is below this, scale being the product over the factors of
/// (sum of |coefficients|)^multiplicity (unitless: the factors' own size).
inline constexpr double witness_residual = 1e-9;

/// Two witness candidates closer than this (max-norm in the normalised coordinates above) are the
/// same point.
inline constexpr double witness_merge_distance = 1e-6;

/// One-sided Jacobi: a column pair counts as orthogonal when |a_p . a_q| <= this * length *
/// epsilon * |a_p| |a_q| (length = rows of the orthogonalised matrix).
inline constexpr double jacobi_orthogonality_factor = 1.0;

/// One-sided Jacobi gives up after this many sweeps (6x6 Jacobians need 4 to 7, the last finding
/// every pair orthogonal).
inline constexpr int jacobi_max_sweeps = 40;

}  // namespace singscope::numeric::thresholds
