// Agreement, both ways, between the symbolic singularity functions and the numeric SVD
// (the numeric backend): near-singular samples must lie near some factor's zero set, and
// every factor's zero set must be singular; plus the numeric side of genericity (|grad det| on
// the singular set and a witness search for det = 0, grad det = 0).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "singscope/numeric/chain_evaluator.hpp"
#include "singscope/numeric/svd_sampling.hpp"
#include "singscope/numeric/thresholds.hpp"
#include "singscope/vocabulary/numeric_trig_polynomial.hpp"

namespace singscope::numeric {

/// Options of check_agreement(), with defaults; validate() throws std::invalid_argument.
struct AgreementOptions {
  double explained_distance = thresholds::explained_distance;
  double rank_drop = thresholds::rank_drop;
  int projection_starts = 32;  ///< Newton projections per factor
  int newton_iterations = 80;  ///< per projection
  /// Levenberg-Marquardt iterations per projection onto a non-square J's minors or a family's
  /// equations (project_onto_equations): from Baxter's stretched-elbow slab it takes up to ~100.
  int projection_iterations = 200;
  std::uint64_t seed = 1;  ///< of the projections' starting points
  /// Multiplicity of each factor in det J (empty: all 1); used for grad det and the witnesses.
  std::vector<int> multiplicities;
  int segment_points = 32;  ///< non-square: points checked on the path sample -> rank drop
  int witness_starts = 64;  ///< Gauss-Newton starts (projected points), over all factors
  int witness_iterations = 60;
  std::size_t max_witnesses = 16;
  /// Per factor (empty: none): proved to have no real zero, so it explains no sample in (a).
  std::vector<bool> never_zero;
  void validate(std::size_t factor_count) const;
};

/// What the Newton projections found for one factor s.
struct FactorCheck {
  int starts = 0;
  int projected = 0;                ///< projections that reached |s| <= projection_residual * scale
  int rank_drops = 0;               ///< of those, how many have sigma_min / sigma_max < rank_drop
  double max_normalised_sigma = 0;  ///< worst sigma_min / sigma_max over the projected points
  bool spurious = false;            ///< some projected point has no rank drop
  bool no_real_zeros = false;       ///< no projection converged (the zero set may be empty)
  /// A representative singular point (the first projected one) and, there, the degenerate
  /// direction (left singular vector of sigma_min, task rows) and the self-motion (right
  /// singular vector, joints); empty if nothing was projected.
  std::vector<double> representative;
  double representative_sigma = 0;  ///< sigma_min / sigma_max there
  Eigen::VectorXd degenerate_direction, self_motion;
  /// min over projected points of |grad det| / prod_j scale_j^m_j (scale_j = sum |coefficients|).
  double min_gradient_scaled = 0;
};

/// A candidate non-genericity witness: det = 0 and grad det = 0 to within witness_residual,
/// for the symbolic side to confirm exactly.
struct Witness {
  std::vector<double> q;
  double residual = 0;  ///< |(det, grad det)| / scale at q
  bool inside_limits = false;
};

struct AgreementResult {
  std::uint64_t near_singular_checked = 0;  ///< the sampled near-singular configurations
  std::uint64_t unexplained_near_singular = 0;
  std::vector<double> first_unexplained;  ///< a configuration to replay, if any
  double max_explained_distance = 0;      ///< worst first-order distance that was explained
  int spurious_factors = 0;
  std::vector<FactorCheck> factors;
  double min_gradient_scaled = 0;  ///< min over all factors' projected points
  std::vector<Witness> witnesses;
};

/// Both-way agreement of `factors` (det J = const * prod factors_i^m_i) with the SVD of J:
/// (a) each near-singular sample q of `samples` is explained when min_i |s_i(q)| / |grad s_i(q)|
/// <= explained_distance (gradient in the normalised coordinates of coordinate_scales()), else
/// counted unexplained; (b) each factor is Newton-projected onto
/// s = 0 (q <- q - s grad s / |grad s|^2) from projection_starts quasi-random starts in the limits,
/// and is spurious when a projected point has sigma_min / sigma_max >= rank_drop; (c) on the
/// projected points |grad det| / scale, and a Levenberg-Marquardt-damped Gauss-Newton search for
/// F(q) = (det, grad det) / scale = 0 started from them. `samples` must come from the same chain.
AgreementResult check_agreement(const CompiledChain& chain,
                                std::span<const NumericTrigPolynomial> factors,
                                const SamplingResult& samples, const AgreementOptions& options);

/// The near-singular samples of a non-square J (rows < joints, redundant; or rows > joints, a
/// 4- or 5-joint arm in a 6-D task) against its maximal minors.
/// One family of the singular set: the equations whose common zero set it is.
struct FamilyEquations {
  std::vector<NumericTrigPolynomial> equations;
};

struct NonSquareExplanation {
  std::uint64_t checked = 0, unexplained = 0;
  std::vector<double> first_unexplained;  ///< a configuration to replay, if any
  std::uint64_t by_projection = 0;        ///< explained by (b) below
  std::uint64_t by_family = 0;            ///< of those, on a family's equations (not the minors)
  std::uint64_t by_descent = 0;           ///< of those, on the minors after a walk down sigma (d)
  double max_distance = 0;                ///< worst normalised |q* - q|_inf among those
  double max_relaxation =
      0;  ///< worst normalised move of a segment point to the near-singular region
};

/// The unit of each joint coordinate in the agreement tests' distances: 1 for a revolute joint
/// (radians) and the chain's reach for a prismatic one, so that a distance means the same for an
/// arm in metres or in millimetres and a prismatic stroke of the arm's size counts like one radian.
std::vector<double> coordinate_scales(const CompiledChain& chain);

/// For a non-square J the singular set is where every maximal minor vanishes: codimension
/// |joints - rows| + 1 at a corank-1 point, and its two normal gains can differ 100x (Panda: a thin
/// slab of condition number > 1000 about the stretched elbow reaches 1.3 rad from the set). A
/// near-singular sample q is explained when (a) some factor's first-order distance is at most
/// explained_distance, or (b) the Levenberg-Marquardt projection project_onto_equations() on the
/// minors (each divided by its coefficient scale, all of them, projection_iterations at most)
/// reaches q* with sigma_min / sigma_max < rank_drop (of the reach-normalised J) within
/// thresholds::slab_path_length, and either |q* - q|_inf <= explained_distance or every one of
/// segment_points points of the segment q -> q* lies within explained_distance of a point below
/// samples.threshold (found by at most 100 steepest-descent steps of sigma_min / sigma_max): a
/// path inside the near-singular region. All distances are in the normalised coordinates of
/// coordinate_scales().
/// When (b) fails on the minors it is tried on each of `families` (all of a family's equations,
/// same test): a family's own equations can reach the set where the minors' projection does not.
/// (d) Last, (b) on the minors is started from the end of up to 200 steepest-descent steps of
/// sigma_min / sigma_max from q (within slab_path_length), distances still measured from q, and
/// the point reached must also zero every minor (|minor| <= 1e-10 of its coefficient scale):
/// Newton from q itself can stall between the seven minors of an arm with offsets at every joint.
/// `minors` are the nonzero ones; throws std::invalid_argument for a square J.
NonSquareExplanation explain_non_square(const CompiledChain& chain,
                                        std::span<const NumericTrigPolynomial> factors,
                                        std::span<const NumericTrigPolynomial> minors,
                                        const SamplingResult& samples,
                                        const AgreementOptions& options,
                                        std::span<const FamilyEquations> families = {});

/// Levenberg-Marquardt from q towards the common zero set of `equations`: F = (e_i / scale_i),
/// each equation divided by its coefficient scale (sum of |coefficients|), with its Jacobian
/// taken in the normalised coordinates u_j = q_j / w_j (w from coordinate_scales()). Every
/// equation takes part and no singular direction is dropped: the damping lambda (diag(J^T J) + I)
/// rather than a truncation keeps the steps short where the Jacobian has small singular values
/// (off the set they need not be separated from the normal ones by any gap: Baxter's
/// stretched-elbow slab has 0.105, 0.028, 0.0017 for a codimension-2 family, where steps on the
/// two largest stall at |F| ~ 1e-3). lambda starts at 1e-3 and shrinks 0.3x per accepted step
/// (down to 1e-12). Each step is at most
/// 0.5 long (normalised 2-norm) and must decrease |F|_2, else lambda grows tenfold (at most 12
/// tries per iteration). Stops at |F|_inf <= thresholds::projection_residual, when no step
/// decreases |F|, after `iterations` iterations, or beyond `max_distance` from the start
/// (normalised max-norm). Deterministic: no clock, only these counts. Returns |F|_inf at q.
double project_onto_equations(std::span<const NumericTrigPolynomial> equations,
                              std::span<const double> w, std::vector<double>& q, int iterations,
                              double max_distance);

/// det(q) = prod_i s_i(q)^m_i and its gradient (chain rule over the factors) into `gradient`.
double product_with_gradient(std::span<const NumericTrigPolynomial> factors,
                             std::span<const int> multiplicities, std::span<const double> q,
                             std::span<double> gradient);

}  // namespace singscope::numeric
