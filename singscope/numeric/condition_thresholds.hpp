// Condition numbers at a given joint-space distance from a singularity function's zero set, for
// choosing a servo's condition-number thresholds from geometry (`analyze --thresholds`). At real
// points p of {s = 0} (Newton projections of quasi-random configurations within the limits) the
// arm is stepped along the unit normal, q = p +- delta grad s(p) / |grad s(p)|, and
// kappa(q) = sigma_max / sigma_min of J(q) is taken. A stepped point counts only when it lies
// within the joint limits and every other function's first-order distance |s_j| / |grad s_j| is
// at least `isolation` there, so the numbers describe this singularity alone. Measurements in
// doubles, not bounds: the minimum is over the points found, not over the whole zero set.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "singscope/numeric/chain_evaluator.hpp"
#include "singscope/vocabulary/numeric_trig_polynomial.hpp"

namespace singscope::numeric {

struct ConditionThresholdOptions {
  std::vector<double> distances;  ///< the steps delta (radians), positive
  int starts = 256;               ///< projection starts per function
  int newton_iterations = 60;
  double isolation = 0.17453292519943295;  ///< 10 degrees
  std::uint64_t seed = 1;
};

/// kappa over the stepped points at one distance.
struct ConditionAtDistance {
  double distance = 0;
  int points = 0;  ///< stepped points used (both sides of each zero-set point)
  double min = 0, median = 0, max = 0;
  std::vector<double> worst;  ///< the stepped configuration of the smallest kappa (empty: none)
};

struct FunctionConditions {
  int zero_points = 0;                  ///< distinct projected points of {s = 0} within the limits
  std::vector<ConditionAtDistance> at;  ///< one per distance, in the given order
};

/// `chain` should be compiled without translational scaling (reach 1) when the numbers are to be
/// compared with a controller's condition number of J in the same length unit and radians.
std::vector<FunctionConditions> condition_thresholds(
    const CompiledChain& chain, std::span<const NumericTrigPolynomial> functions,
    const ConditionThresholdOptions& options);

/// sigma_max / sigma_min of J(q) (+infinity where sigma_min = 0).
double condition_number(const CompiledChain& chain, std::span<const double> q);

}  // namespace singscope::numeric
