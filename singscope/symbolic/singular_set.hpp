// The singular set of a Jacobian with more columns than rows (a redundant arm) or more rows than
// columns (fewer joints than task rows): {q : rank J(q) < min(rows, cols)}, the common zero set
// of the maximal minors, as a list of families with short defining equations, dimension, the
// rank on the family and a checked real witness (issue 14).
//
// Method, in the trig ring (cos/sin pairs with c^2 + s^2 = 1, so q = pi needs no extra chart):
//  1. the maximal minors (computed by the caller in a frame that keeps them small);
//  2. their common factors: the codimension-one families;
//  3. the rest of the set, away from those factors (saturation by their product g with a fresh
//     variable z, z * g = 1), split by a factorising Groebner decomposition: whenever an element
//     of a reduced basis factors, the set splits into the parts where each factor vanishes.
//     Elements in one joint's pair (sin q2 = 0 gives c2^2 = 1) are kept whole at first, so that
//     pieces read like the published families (sin q2 = cos q3 = 0). When every component has
//     codimension at most 2 (6 x 7, 6 x 5) and this passes a tenth of the coefficient limit
//     (arms with offsets at every joint: Baxter, Sawyer, YuMi), the decomposition runs in
//     half-angle charts instead, where the circle relations are gone (families_in_charts in
//     singular_set.cpp: libSingular's kStdfac in the main chart; pieces mapped back to cos/sin as
//     fixed angles times a hypersurface, else by elimination up to a size bound, beyond which the
//     result is incomplete), and those families get numeric witnesses;
//  4. pieces of codimension above |rows - cols| + 1 are dropped (Eagon-Northcott: no component
//     of a rank-drop set is that small, so they lie in the others); each remaining piece is split
//     once more, now along single-joint factors too (q2 = 0 or q2 = pi), and those finer pieces
//     are compared: one inside another is dropped (tested exactly, V(A) in V(B) iff B lies in
//     the radical of A, after a cheap refusal at A's witness). A piece all of whose finer pieces
//     survive with one dimension and one rank is a family; otherwise its finer pieces are;
//  5. per family: the Krull dimension, equations reduced to an irredundant short set, and a real
//     witness found by fixing the free joints at random angles with rational cosine and sine and
//     solving the rest exactly (rational half-angle tangents), else numerically (Gauss-Newton,
//     angles near multiples of pi/2 snapped to exact); the rank of J there is computed exactly
//     (exact witness) or from singular values, and must be below full (else std::logic_error).
//     A family with a one-joint equation without real root (Sturm count) is real = false.
//  6. per family, when joint limits are given: a real point inside them (the witness if it lies
//     inside; else the exact search of real_zero_in_limits.hpp, which also proves that none lies
//     inside, e.g. when an eliminant's real roots are all outside a joint's range; else
//     Gauss-Newton from starts inside the limits), checked by the equations and the rank of J.
//  7. per family, irreducibility over Q in the trig ring (Irreducibility): proved prime, or split
//     into its prime components (sin q4 = 0 is q4 = 0 and q4 = pi), in the 2^k half-angle charts
//     of its k revolute joints (each set of them at pi, the others in t = tan(q/2)), by
//     univariate factors or minAssGTZ (minimal_primes.hpp), mapped back by elimination; bounded
//     per family (charts, S-polynomial reductions, coefficient bytes), else not_proved. A family
//     with too many charts and a one-joint equation such as sin q6 = 0 (zeros at multiples of
//     pi/2 only) is split into its slices at those values first, each with a joint fewer;
//  8. when the decomposition is complete and no family is thinner than its expected
//     codimension or fails transversality at its exact witness: the proof of transversality at
//     every point of every family with real points (transversality.hpp), in its own work limits.
// A family is the zero set of its equations, kept as the published unit; its prime components,
// when it has several, are listed under it.
// The work is bounded by a count of Groebner bases (never by time, so a verdict does not depend
// on the machine's load): a decomposition stopped by that count gives complete = false with the
// families found so far. A Deadline may additionally end the run (LimitError).
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singscope/symbolic/determinant.hpp"
#include "singscope/symbolic/genericity.hpp"
#include "singscope/symbolic/ideal.hpp"
#include "singscope/symbolic/jacobian.hpp"
#include "singscope/symbolic/transversality.hpp"
#include "singscope/symbolic/trig_factorization.hpp"
#include "singscope/symbolic/trig_ring.hpp"

namespace singscope::symbolic {

/// A real point of a family.
struct SingularWitness {
  /// Values of the ring symbols (cos/sin pairs, prismatic variables): exact rationals when
  /// `exact`, else rational approximations of a numerically found point.
  GiNaC::exmap point;
  std::vector<WitnessValue> values;  ///< per joint: "0", "pi/2", "atan2(4/5, 3/5)", or digits
  std::vector<double> q;             ///< per joint, radians (or lengths)
  bool exact = false;
};

/// Whether a family is one irreducible component. Irreducible means prime in the trig ring over
/// Q: the ideal of the family's equations with the circle relations c^2 + s^2 = 1, radical, is
/// prime in Q[cos, sin, lengths], i.e. its complex points on the torus form one variety that does
/// not split over Q. sin q4 = 0 is therefore reducible: q4 = 0 and q4 = pi.
enum class Irreducibility {
  not_proved,  ///< the work limit stopped the decomposition (SingularComponent::irreducible_reason)
  proved,      ///< the family is one prime component
  reducible,   ///< proved to be the union of SingularComponent::primes, each prime
};

/// One irreducible component of a reducible family.
struct PrimeComponent {
  std::vector<GiNaC::ex> equations;  ///< ring elements whose common zero set is the component
  int dimension = 0;                 ///< in joint space
};

struct SingularComponent {
  /// Ring elements whose common zero set is the family (irredundant; normal forms).
  std::vector<GiNaC::ex> equations;
  int dimension = 0;    ///< in joint space
  int codimension = 0;  ///< joints - dimension
  /// (rows - r)(cols - r), r = rank_on_component (Pai & Leu's count; 0 without a witness); a
  /// codimension below it makes the arm non-generic.
  int expected_codimension = 0;
  /// Rank of J at the witness (< full rank, checked): the larger of two random witnesses' ranks,
  /// so the family's generic rank unless both fell on a special subset. -1 without a witness.
  int rank_on_component = 0;
  /// true: the witness is a real point; false: proved to have no real point; nullopt: no real
  /// point was found and none is excluded.
  std::optional<bool> real;
  std::optional<SingularWitness> witness;
  bool witness_exact = false;
  /// Pai & Leu's transversality of J to its rank stratum at the exact witness (transversality.hpp);
  /// nullopt without an exact witness. Not transversal there: the arm is non-generic.
  std::optional<StratumTransversality> transversality;
  std::vector<int> joints;       ///< 0-based joints the equations involve
  bool codimension_one = false;  ///< a common factor of all maximal minors
  /// Whether the family meets the joint limits (SingularSetOptions::limits): true with
  /// `limits_point`, a checked real point of the family inside them; false: proved that no real
  /// point lies inside (or none at all); nullopt: not known, or no limits were given.
  std::optional<bool> within_limits;
  std::string limits_method;  ///< how within_limits was decided, or why it was not
  std::optional<SingularWitness> limits_point;
  int limits_point_rank = -1;  ///< rank of J at limits_point (exact where it is exact)
  Irreducibility irreducible = Irreducibility::not_proved;
  std::string irreducible_reason;      ///< how irreducible was decided, or why it was not
  std::vector<PrimeComponent> primes;  ///< when reducible: its components (none contains another)
};

struct SingularSet {
  int rows = 0, cols = 0;
  int rank = 0;             ///< full rank min(rows, cols)
  bool degenerate = false;  ///< every maximal minor is identically zero
  bool complete = true;     ///< false when a work limit or max_decomposition_terms stopped it
  std::string method;       ///< what was done (and, if incomplete, where it stopped)
  std::vector<SingularComponent> components;  ///< codimension-one families first
  int groebner_bases = 0;                     ///< work spent, in Groebner bases
  std::uint64_t coefficient_bytes = 0;        ///< and in bytes of coefficients (GroebnerWorkLimit)
  double minors_seconds = 0;                  ///< time spent on the maximal minors (for --timings)
  /// Pai & Leu's transversality on every point of every family with real points
  /// (transversal_everywhere), tried when the decomposition is complete, every family has at
  /// least its expected codimension and J is transversal at every exact witness; nullopt when
  /// not tried (`transversality_skipped` says why). Its `family` indexes `components`. A deadline
  /// passing during the proof gives limit_reached (the families found are kept).
  std::optional<TransversalityProof> transversality;
  std::string transversality_skipped;
  /// When the proof is not_proved: a real point of the set it left, exact, where J is not
  /// transversal to its rank stratum (transversality_at, in `non_transversal_test`): the arm is
  /// non-generic there. nullopt when none was found (the set may have complex points only).
  std::optional<SingularWitness> non_transversal_point;
  std::optional<StratumTransversality> non_transversal_test;
};

struct SingularSetOptions {
  /// Substituted into J first (parameter values); afterwards J may contain only joint variables.
  GiNaC::exmap values;
  /// Most Groebner bases the decomposition may compute (the work budget).
  int max_groebner_bases = 3000;
  /// Most bytes of big-integer coefficients those bases may allocate in all (GroebnerWorkLimit):
  /// a few bases of a general 5- or 7-joint arm explode in their coefficients long before the
  /// count runs out. The catalogue's redundant arms use a small fraction of it (BENCHMARKS.md).
  std::uint64_t max_coefficient_bytes = 1'000'000'000;
  /// Most terms the maximal minors may have in all (ring normal forms) for the decomposition
  /// away from their common factors to be attempted; above it that decomposition is skipped and
  /// the set is incomplete (the common factors' families are still given). A bound on the input,
  /// the same on every machine, for arms whose decomposition would only run into
  /// max_coefficient_bytes: the catalogue's redundant arms have 16-876 terms (the YuMi the most,
  /// decomposed in half-angle charts); a general 7R has 4 347, whose main chart the Singular
  /// program decomposes in about a minute, far past that limit (BENCHMARKS.md).
  std::size_t max_decomposition_terms = 2000;
  Deadline deadline;
  unsigned seed = 1;  ///< for the random slices of the witness search
  /// Per joint [lo, hi] (radians, compared modulo 2 pi, or lengths): each family is tested for a
  /// real point inside (SingularComponent::within_limits). Empty: not tested.
  std::vector<std::pair<double, double>> limits;
  /// Most slices the exact search for a point inside the limits may try per family.
  int limits_budget = 48;
  /// Per family, the work its prime decomposition may do (minimal_primes.hpp): S-polynomial
  /// reductions per chart and bytes of coefficients in all. Past either, the family's
  /// irreducibility is not_proved.
  std::uint64_t max_prime_steps = 200'000;
  std::uint64_t max_prime_coefficient_bytes = 200'000'000;
  /// Most half-angle charts per family (2^k for k revolute joints in its equations).
  unsigned max_prime_charts = 16;
  /// Whether to try the proof of transversality everywhere (SingularSet::transversality), and
  /// its work limits (its own, besides the decomposition's).
  bool prove_transversality = true;
  TransversalityProofOptions transversality;
  /// The maximal minors of J (after `values`) when the caller has them already, in the order
  /// maximal_minors() gives; nullptr: computed here. They are exact normal forms, so passing them
  /// changes nothing but the time.
  const std::vector<GiNaC::ex>* minors = nullptr;
  /// common_factors() of those minors when the caller has it; nullptr: computed here.
  const TrigFactorization* common_factors = nullptr;
};

/// The singular set of J (rows x cols ring elements of `ring`, rows != cols or square).
/// Throws std::invalid_argument when J (after `values`) holds symbols other than joint
/// variables, LimitError when the deadline passes, std::logic_error when a check fails.
SingularSet singular_set(const ExMatrix& J, const TrigRing& ring,
                         const SingularSetOptions& options = {});

/// The task rows of the chain's Jacobian in the frame that keeps the maximal minors small: the
/// middle frame when the rows are whole v/w blocks (the minors do not depend on the frame),
/// else the base frame.
ExMatrix minors_jacobian(const Kinematics& kin, const std::vector<TaskRow>& rows);

}  // namespace singscope::symbolic
