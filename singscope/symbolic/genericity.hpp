// Genericity of a 3-joint arm with a 3-D task space, decided exactly.
// Pai & Leu 1992 (IEEE T-RA 8(5)), Theorem 2: the arm is generic iff det J = 0 implies
// grad_q det J != 0, i.e. iff the ideal
//     I = < D, dD/dq_1, dD/dq_2, dD/dq_3, c_i^2 + s_i^2 - 1 >   (dc/dq = -s, ds/dq = c)
// has no real zero. Every verdict carries its reason: a Groebner basis {1}, a polynomial of I
// without real roots, a real rational univariate representation without real roots, or a witness
// configuration checked by substitution; otherwise the verdict is `undecided`, never a guess.
// With free parameters the joint variables are eliminated and the verdict is the set of parameter
// conditions under which the family is non-generic.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singscope/symbolic/ideal.hpp"
#include "singscope/vocabulary/kinds.hpp"
#include "singscope/vocabulary/outcomes.hpp"

namespace singscope::symbolic {

/// A joint variable of the arm under test: the ring pair (cos, sin) of a revolute joint, or the
/// plain variable of a prismatic one.
struct GenericityJoint {
  std::string name;  ///< e.g. "q2", used for witnesses
  JointType type = JointType::revolute;
  GiNaC::symbol cos, sin;  ///< revolute
  GiNaC::symbol variable;  ///< prismatic
  /// Joint limits [lo, hi] (radians for revolute joints, compared modulo 2 pi; lengths for
  /// prismatic ones); nullopt: unlimited. Only used to place witnesses
  /// (Verdict::witness_inside_limits).
  std::optional<std::pair<double, double>> limits;

  static GenericityJoint revolute(std::string name, const GiNaC::symbol& cos,
                                  const GiNaC::symbol& sin);
  static GenericityJoint prismatic(std::string name, const GiNaC::symbol& variable);
};

/// A named constant of the design: a plain symbol (a length) or an angle held as its ring pair
/// (cos, sin) with cos^2 + sin^2 = 1. With `value` the design's own verdict is decided: an
/// algebraic number in square roots for a plain parameter (3/2, sqrt(2)), an angle whose cosine
/// and sine are algebraic (pi/3, pi - atan(12/5); number_field.hpp) for an angle, decided over
/// the number field they generate; an angle without algebraic cosine (0.3 rad) stays a named
/// constant tied by cos^2 + sin^2 = 1 (Verdict::named_constants); without a value the parameter
/// stays free.
struct GenericityParameter {
  std::string name;
  bool angle = false;
  GiNaC::symbol symbol;    ///< plain
  GiNaC::symbol cos, sin;  ///< angle
  std::optional<GiNaC::ex> value;

  static GenericityParameter plain(std::string name, const GiNaC::symbol& variable,
                                   std::optional<GiNaC::ex> value = {});
  static GenericityParameter angle_pair(std::string name, const GiNaC::symbol& cos,
                                        const GiNaC::symbol& sin,
                                        std::optional<GiNaC::ex> value = {});
};

/// One factor of D = constant * prod factor^multiplicity, when the factorisation is known.
struct DeterminantFactor {
  GiNaC::ex factor;
  int multiplicity = 1;
};

struct GenericityOptions {
  Deadline deadline;      ///< past it, the verdict is `undecided` ("time limit")
  int slice_budget = 64;  ///< Groebner computations allowed for the slicing witness search
  /// Whether to decide if a witness lies within the joint limits (and move it inside); a caller
  /// that reads only the parameter conditions of a verdict can skip that search.
  bool settle_limits = true;
  /// Work limit of the Groebner stage: when D has more terms than this (in the expanded ring
  /// normal form), the test stops after the factor-structure witnesses with an `undecided`
  /// verdict saying so. A count of the input, never a time, so the verdict is the same on any
  /// machine; nullopt: no limit (only `deadline`).
  std::optional<std::size_t> max_groebner_terms;
  /// Work limit of all Groebner computations of one call (GroebnerWorkLimit, ideal.hpp): bytes
  /// of big-integer coefficients; past it the verdict is `undecided` and says so. nullopt: none.
  std::optional<std::uint64_t> max_coefficient_bytes;
};

/// The value of one joint variable at a witness.
struct WitnessValue {
  std::string joint;
  std::string text;  ///< exact ("pi/2", "atan2(4/5, 3/5)", "3/2") or >= 17 significant digits
  bool exact = false;
  double value = 0;  ///< the same value rounded to double (radians or length), for numeric use
};

struct Verdict {
  VerdictKind kind = VerdictKind::undecided;
  std::string method;  ///< one sentence: how the verdict was reached, or why not
  std::string
      certificate;  ///< e.g. "reduced Groebner basis {1}" or the polynomial without real roots
  std::vector<WitnessValue> witness;  ///< non_generic: a configuration with D = 0 and grad D = 0
  /// The witness as values of the ring symbols (cos/sin pairs, prismatic variables): exact
  /// rationals when `witness_exact`, else rational approximations within 1e-40.
  GiNaC::exmap witness_point;
  bool witness_exact = false;
  /// Not exact: a proved bound on the distance of every coordinate of witness_point from the
  /// true witness's (from the isolating interval of the root it was computed from); negative:
  /// not bounded.
  GiNaC::numeric witness_distance = -1;
  /// Parameter conditions under which the family is non-generic, as alternatives: each entry
  /// one equation ("a2 = 0") or a conjunction ("a3 = 0 and d4 = 0"), one per piece of the zero
  /// set of the elimination ideal (zero_set_pieces), in docs/dh-files.md expression syntax.
  std::vector<std::string> conditions;
  /// Parameter conditions under which D vanishes identically, as alternatives in the same form:
  /// each irreducible factor of the joint-free content, then the pieces of the zero set of the
  /// coefficients of D / content.
  std::vector<std::string> degenerate_if;
  /// The same alternatives as polynomials in the ring's parameter symbols, entry by entry: each
  /// entry's generators, all zero where that alternative holds (empty for "always").
  std::vector<std::vector<GiNaC::ex>> degenerate_pieces;
  /// non_generic with joint limits given: true when the witness lies inside every joint's limits
  /// (decide_genericity then prefers such a witness), false when no real point of the
  /// non-generic set lies inside them (every branch found was checked), nullopt when that could
  /// not be decided; `limits_method` says how it was decided, or why not.
  std::optional<bool> witness_inside_limits;
  std::string limits_method;
  /// The number field the test was decided over ("Q(sqrt(3))"); empty: Q.
  std::string field;
  /// Angles with a value whose cosine is not algebraic (0.3 rad): kept as named constants with
  /// cos^2 + sin^2 = 1, so the verdict is the family's over them.
  std::vector<std::string> named_constants;
};

/// Pai & Leu 1992, Thm 2, on D = det J given in the ring (pairs cos(q)/sin(q), prismatic
/// variables, parameters). `factors`, when given, is a factorisation of D used first for quick
/// witnesses (a repeated factor with a real zero, two factors with a common real zero); every
/// witness is verified by substituting into D and grad D. Parameters with values are substituted;
/// with free parameters the verdict is generic/non_generic when it holds for all of their values
/// (non_generic only with a witness valid for all values), else `conditional` with the equations
/// of the elimination ideal (I + <1 - y h>) ∩ Q[parameters], h the joint-free content of D, whose
/// vanishing, like that of all coefficients of D/h, makes the arm degenerate (`degenerate_if`).
/// The test itself is the corank-1 test "grad D != 0 on D = 0" and is sound for any number of
/// joints (Pai & Leu's Theorem 2 for 3 joints and a 3-D task). When some joint has limits and
/// the verdict is non_generic, the witness is moved inside the limits if any real point of
/// V(D, grad D) lies there, and `witness_inside_limits` records the outcome.
Verdict decide_genericity(const GiNaC::ex& determinant, const std::vector<GenericityJoint>& joints,
                          const std::vector<GenericityParameter>& parameters = {},
                          const std::vector<DeterminantFactor>& factors = {},
                          const GenericityOptions& options = {});

/// d e / d q for the joint: -s de/dc + c de/ds (revolute), de/dd (prismatic); expanded.
GiNaC::ex trig_derivative(const GiNaC::ex& e, const GenericityJoint& joint);

/// The exact rank of `jacobian` with `at` substituted (e.g. Verdict::witness_point), or nullopt
/// when an entry is not then a rational number.
std::optional<int> exact_rank_at(const GiNaC::matrix& jacobian, const GiNaC::exmap& at);

}  // namespace singscope::symbolic
