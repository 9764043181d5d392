// Genericity of a whole analysed arm: the sub-manipulators Pai & Leu's test applies to
// (decoupling.hpp), each decided exactly for the design (parameters at their values) and for
// the family (parameters free: the conditions under which it is non-generic), with the exact
// rank of J at the witness. The result is typed; the pipeline copies it into the report and the
// renderers spell it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singscope/manipulators/chain.hpp"
#include "singscope/symbolic/decoupling.hpp"
#include "singscope/symbolic/genericity.hpp"
#include "singscope/symbolic/ideal.hpp"

namespace singscope::symbolic {

struct PartGenericity {
  SubManipulator sub;
  /// The design's verdict; its method already says how the joint limits were settled and, for
  /// the corank-1 test, what budget it had.
  Verdict design;
  /// The family's (parameters free) conditions for non-genericity and for det J = 0 identically.
  std::vector<std::string> conditions, degenerate_if;
  /// The entries of degenerate_if proved false at the design's values (every parameter with a
  /// value): some generator of the alternative is a nonzero rational after exact substitution, or
  /// its outward-rounded interval enclosure excludes 0 (a transcendental angle's cos and sin).
  std::vector<std::string> degenerate_if_false;
  /// Rank of the sub-manipulator's Jacobian at the witness (non_generic only): exact at an exact
  /// witness; at an approximate one only when the certified bounds meet.
  std::optional<int> witness_rank;
  /// Approximate witness: certified lower and upper bounds on that rank.
  std::optional<std::pair<int, int>> witness_rank_bounds;
  std::string witness_rank_method;  ///< how the rank (or its bounds) was obtained
  bool witness_exact = false;
  /// A limit (--timeout or an expression-size limit) stopped this part; the verdict is undecided.
  bool limit_reached = false;
};

struct GenericityAnalysis {
  std::vector<PartGenericity> parts;
  /// The whole arm fell back to the corank-1 test (neither a 3-joint arm with a 3-D task nor a
  /// spherical-wrist 6R).
  bool corank1 = false;
  /// Both halves of a decoupled 6R have singular configurations: where they meet, the 6-joint
  /// map det J = det A det D has zero gradient (Pai & Leu, Appendix B).
  bool halves_meet = false;
  bool complete = true;  ///< false when some part hit a limit
};

/// Work limit of the corank-1 test on arms Theorem 2 does not cover (its ideal has up to 2n
/// variables): the Groebner stage is attempted when det J has at most this many terms (the
/// catalogue's corank-1 arms have 1 to 10; an unstructured random 6R has about 190, where one
/// basis runs for minutes). Counted on the input, so the verdict never depends on the clock.
inline constexpr std::size_t kCorank1MaxTerms = 48;

/// Decides every sub-manipulator of `det` (empty when J is non-square or degenerate).
GenericityAnalysis analyze_genericity(const manipulators::Chain& chain, const TrigRing& ring,
                                      const Kinematics& kin, const DeterminantAnalysis& det,
                                      const Deadline& deadline);

}  // namespace singscope::symbolic
