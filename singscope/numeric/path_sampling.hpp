// The closest approach of a straight joint-space segment to the singular set, in doubles: the
// smallest first-order distance |s_i| / |grad s_i| to each singularity function (for a family
// given by several equations, the largest of its equations' distances: the family lies in each
// equation's zero set, so to first order it is at least that far) and the smallest
// sigma_min / sigma_max of J along the segment, found by sampling the segment (a sample at least
// every 0.05 rad of the fastest joint) and refining around the best sample (golden-section search
// for the distances, successive parabolic steps for sigma).
// These are measurements, not proofs; the certified crossing test lives in symbolic/.
#pragma once

#include <span>
#include <vector>

#include "singscope/numeric/chain_evaluator.hpp"
#include "singscope/vocabulary/numeric_trig_polynomial.hpp"

namespace singscope::numeric {

struct SegmentApproach {
  int factor = -1;  ///< function of smallest distance (-1: no function)
  double s = 0;     ///< where, in [0, 1]
  double distance =
      0;  ///< |s_i| / |grad s_i| there (radians, or the length unit for prismatic joints)
  double sigma_s = 0;      ///< where sigma_min / sigma_max is smallest
  double sigma_ratio = 0;  ///< that value
  /// Per function: its smallest distance on the segment (refined for the functions sampled within
  /// twice the smallest distance, sampled for the others).
  std::vector<double> factor_distance;
  double start_sigma_ratio = 0;        ///< at s = 0
  std::vector<double> start_distance;  ///< per function, at s = 0
};

/// Reusable buffers for closest_approach (one per thread).
struct PathWorkspace {
  explicit PathWorkspace(const CompiledChain& chain);
  JacobianWorkspace jacobian;
  Eigen::MatrixXd j;  ///< rows x joints (a redundant arm has more than 6 joints)
  std::vector<double> q, gradient, sigma;
};

/// |f(q)| / |grad f(q)| (0 where f = 0; +infinity where the gradient vanishes and f does not).
double first_order_distance(const NumericTrigPolynomial& f, std::span<const double> q,
                            std::span<double> gradient);

/// A singularity function, or a family of the singular set given by several equations that
/// vanish together on it.
using SingularEquations = std::vector<NumericTrigPolynomial>;

/// max_k |e_k(q)| / |grad e_k(q)| over the equations (first_order_distance for one): a first-order
/// lower bound on the distance from q to their common zero set.
double family_distance(const SingularEquations& equations, std::span<const double> q,
                       std::span<double> gradient);

/// The closest approach of q(s) = a + s (b - a), s in [0, 1], to each entry of `functions`.
SegmentApproach closest_approach(const CompiledChain& chain,
                                 const std::vector<SingularEquations>& functions,
                                 std::span<const double> a, std::span<const double> b,
                                 PathWorkspace& workspace);

/// sigma_min / sigma_max of J at q.
double sigma_ratio_at(const CompiledChain& chain, std::span<const double> q,
                      PathWorkspace& workspace);

}  // namespace singscope::numeric
