// Genericity of a 3-joint arm with a 3-D task space, decided exactly (DESIGN.md item 5).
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

#include <optional>
#include <string>
#include <vector>

#include "manipulators/kinds.hpp"
#include "symbolic/ideal.hpp"

namespace singscope::symbolic {

/// A joint variable of the arm under test: the ring pair (cos, sin) of a revolute joint, or the
/// plain variable of a prismatic one.
struct GenericityJoint {
  std::string name;  ///< e.g. "q2", used for witnesses
  JointType type = JointType::revolute;
  GiNaC::symbol cos, sin;  ///< revolute
  GiNaC::symbol variable;  ///< prismatic

  static GenericityJoint revolute(std::string name, const GiNaC::symbol& cos, const GiNaC::symbol& sin);
  static GenericityJoint prismatic(std::string name, const GiNaC::symbol& variable);
};

/// A named constant of the design: a plain symbol (a length) or an angle held as its ring pair
/// (cos, sin) with cos^2 + sin^2 = 1. With `value` the design's own verdict is decided: a
/// rational for a plain parameter, an exact angle with rational cosine and sine (0, pi/2,
/// atan(3/4), ...) for an angle; without it the parameter stays free.
struct GenericityParameter {
  std::string name;
  bool angle = false;
  GiNaC::symbol symbol;    ///< plain
  GiNaC::symbol cos, sin;  ///< angle
  std::optional<GiNaC::ex> value;

  static GenericityParameter plain(std::string name, const GiNaC::symbol& variable,
                                   std::optional<GiNaC::ex> value = {});
  static GenericityParameter angle_pair(std::string name, const GiNaC::symbol& cos, const GiNaC::symbol& sin,
                                        std::optional<GiNaC::ex> value = {});
};

/// One factor of D = constant * prod factor^multiplicity, when the factorisation is known.
struct DeterminantFactor {
  GiNaC::ex factor;
  int multiplicity = 1;
};

struct GenericityOptions {
  Deadline deadline;         ///< past it, the verdict is `undecided` ("time limit")
  int slice_budget = 64;     ///< Groebner computations allowed for the slicing witness search
};

enum class VerdictKind { generic, non_generic, conditional, undecided };

/// "generic", "non-generic", "conditional", "undecided" (the CONTRACT 5 spelling).
std::string to_string(VerdictKind kind);

/// The value of one joint variable at a witness.
struct WitnessValue {
  std::string joint;
  std::string text;  ///< exact ("pi/2", "atan2(4/5, 3/5)", "3/2") or >= 17 significant digits
  bool exact = false;
};

struct Verdict {
  VerdictKind kind = VerdictKind::undecided;
  std::string method;       ///< one sentence: how the verdict was reached, or why not
  std::string certificate;  ///< e.g. "reduced Groebner basis {1}" or the polynomial without real roots
  std::vector<WitnessValue> witness;  ///< non_generic: a configuration with D = 0 and grad D = 0
  /// The witness as values of the ring symbols (cos/sin pairs, prismatic variables): exact
  /// rationals when `witness_exact`, else rational approximations within 1e-40.
  GiNaC::exmap witness_point;
  bool witness_exact = false;
  std::vector<std::string> conditions;     ///< equations on the parameters ("a2 = 0"), conjunction
  std::vector<std::string> degenerate_if;  ///< parameter conditions under which D vanishes identically
};

/// Pai & Leu 1992, Thm 2, on D = det J given in the ring (pairs cos(q)/sin(q), prismatic
/// variables, parameters). `factors`, when given, is a factorisation of D used first for quick
/// witnesses (a repeated factor with a real zero, two factors with a common real zero); every
/// witness is verified by substituting into D and grad D. Parameters with values are substituted;
/// with free parameters the verdict is generic/non_generic when it holds for all of their values
/// (non_generic only with a witness valid for all values), else `conditional` with the equations
/// of the elimination ideal (I + <1 - y h>) ∩ Q[parameters], h the joint-free content of D, whose
/// vanishing, like that of all coefficients of D/h, makes the arm degenerate (`degenerate_if`).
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
