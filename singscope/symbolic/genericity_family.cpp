// Pai & Leu's test on a family (free parameters): the designs where det J vanishes identically,
// then the elimination ideal (I + <1 - y h>) ∩ Q[parameters] and its real pieces, which are the
// conditions under which the family is non-generic (corank_one_system.hpp).
#include <algorithm>
#include <map>
#include <utility>

#include "singscope/symbolic/corank_one_system.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/witness_limits.hpp"

namespace singscope::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::numeric;
using GiNaC::symbol;

/// One piece of a parameter zero set as text: its generators minus those implied by the others
/// and the angle relations, each "g = 0", joined by " and ".
std::string piece_text(const std::vector<ex>& piece, const std::vector<ex>& circles,
                       const std::vector<symbol>& variables, Deadline deadline) {
  std::vector<ex> kept = piece;
  // Try to drop the longest generators first, so that "cos(alpha2) = 0" stays rather than
  // "sin(alpha2)^2 - 1 = 0".
  std::stable_sort(kept.begin(), kept.end(), [](const ex& a, const ex& b) {
    return a.nops() != b.nops() ? a.nops() > b.nops() : to_text(a).size() > to_text(b).size();
  });
  for (std::size_t i = 0; i < kept.size();) {
    std::vector<ex> others = circles;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      if (k != i) others.push_back(kept[k]);
    }
    if (in_radical(kept[i], others, variables, deadline)) {
      kept.erase(kept.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
  std::string text;
  for (const auto& g : kept)
    text += (text.empty() ? "" : " and ") + to_text(GiNaC::factor(g)) + " = 0";
  return text;
}

/// The pieces of V(generators) (zero_set_pieces, angle pairs kept whole), each with the angle
/// relations added back.
std::vector<std::vector<ex>> parameter_pieces(const std::vector<ex>& generators,
                                              const std::vector<ex>& circles,
                                              const std::vector<symbol>& variables,
                                              const std::vector<AnglePair>& angle_pairs,
                                              Deadline deadline) {
  std::vector<ex> all = generators;
  all.insert(all.end(), circles.begin(), circles.end());
  std::vector<std::vector<symbol>> keep;
  for (const auto& p : angle_pairs) keep.push_back({p.cos, p.sin});
  return zero_set_pieces(all, variables, keep, deadline);
}

/// The distinct non-constant irreducible factors of e.
std::vector<ex> distinct_factors(const ex& e) {
  const ex f = GiNaC::factor(e.expand());
  std::vector<ex> operands;
  if (GiNaC::is_a<GiNaC::mul>(f)) {
    for (const auto& op : f) operands.push_back(op);
  } else {
    operands.push_back(f);
  }
  std::vector<ex> out;
  for (auto op : operands) {
    if (GiNaC::is_a<GiNaC::power>(op)) op = op.op(0);
    if (!GiNaC::is_a<numeric>(op)) out.push_back(op);
  }
  // GiNaC's operand order changes from one process to the next; the printed order does not.
  std::sort(out.begin(), out.end(),
            [](const ex& a, const ex& b) { return to_text(a) < to_text(b); });
  return out;
}

/// Coefficients of e as a polynomial in the joint symbols (monomial -> coefficient).
std::vector<ex> joint_coefficients(const ex& e, const std::vector<symbol>& joint_symbols) {
  std::map<ex, ex, GiNaC::ex_is_less> by_monomial;
  const ex expanded = e.expand();
  std::vector<ex> terms;
  if (GiNaC::is_a<GiNaC::add>(expanded)) {
    for (const auto& t : expanded) terms.push_back(t);
  } else if (!expanded.is_zero()) {
    terms.push_back(expanded);
  }
  for (const auto& term : terms) {
    ex monomial = 1, rest = term;
    for (const auto& x : joint_symbols) {
      const int d = rest.degree(x);
      if (d > 0) {
        monomial *= GiNaC::pow(x, d);
        rest = rest.coeff(x, d);
      }
    }
    by_monomial[monomial] += rest;
  }
  std::vector<ex> result;
  for (const auto& [m, c] : by_monomial) {
    if (!c.expand().is_zero()) result.push_back(c.expand());
  }
  return result;
}

}  // namespace

Verdict decide_family(const CorankOneSystem& s, const std::vector<GenericityJoint>& joints,
                      const std::vector<GenericityParameter>& parameters,
                      const GenericityOptions& options, Verdict verdict) {
  // Free parameters: degenerate values, then eliminate the joint variables.
  const auto coefficients = joint_coefficients(s.d, s.joint_symbols);
  ex content = 0;
  for (const auto& c : coefficients) content = GiNaC::gcd(content, c);
  const bool content_constant = GiNaC::is_a<numeric>(content);
  // Degenerate designs, as alternatives: each factor of the content, then each piece of the
  // zero set of the coefficients of D/h not already inside V(content).
  const std::vector<ex> content_factors =
      content_constant ? std::vector<ex>{} : distinct_factors(content);
  // Each alternative as its text and its generators (degenerate_if, degenerate_pieces).
  std::vector<std::pair<std::string, std::vector<ex>>> degenerate;
  for (const auto& f : content_factors) degenerate.push_back({to_text(f) + " = 0", {f}});
  std::vector<ex> rest_coefficients;
  for (const auto& c : coefficients)
    rest_coefficients.push_back(GiNaC::normal(c / content).expand());
  for (const auto& piece : parameter_pieces(rest_coefficients, s.parameter_circles,
                                            s.free_parameters, s.angle_pairs, options.deadline)) {
    bool covered = false;
    for (const auto& f : content_factors)
      covered = covered || in_radical(f, piece, s.free_parameters, options.deadline);
    if (!covered)
      degenerate.push_back(
          {piece_text(piece, s.parameter_circles, s.free_parameters, options.deadline), piece});
  }
  // Sorted by text, as the conditions below.
  std::stable_sort(degenerate.begin(), degenerate.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [text, generators] : degenerate) {
    verdict.degenerate_if.push_back(std::move(text));
    verdict.degenerate_pieces.push_back(std::move(generators));
  }
  if (const auto too_big = groebner_work_limit(s.d, options)) {
    verdict.kind = VerdictKind::undecided;
    verdict.method = *too_big;
    return verdict;
  }
  const symbol y("y");
  std::vector<ex> saturated = s.system;
  if (!content_constant) saturated.push_back(1 - y * content);
  std::vector<symbol> eliminated = s.joint_symbols;
  if (!content_constant) eliminated.push_back(y);
  const auto elimination = eliminate(saturated, eliminated, s.free_parameters, options.deadline);
  if (elimination.size() == 1 && elimination.front().is_equal(1)) {
    verdict.kind = VerdictKind::generic;
    verdict.method =
        "eliminating the joint variables from <D, grad D, circle relations> (content of D assumed "
        "nonzero) gives <1>: generic for every parameter value";
    verdict.certificate = "elimination ideal <1>";
    return verdict;
  }
  // An elimination ideal inside the angle relations is the zero ideal on the parameter circles.
  bool only_circles = !elimination.empty() && !s.angle_pairs.empty();
  for (const auto& g : elimination)
    only_circles = only_circles && reduce_circles(g, s.angle_pairs).is_zero();
  if (elimination.empty() || only_circles) {
    // Non-generic points for every parameter value (over C): look for a witness valid for all.
    std::vector<std::vector<std::pair<symbol, numeric>>> grid{{}};
    for (const auto& j : s.present) {
      std::vector<std::vector<std::pair<symbol, numeric>>> next;
      for (const auto& g : grid) {
        if (j.type == JointType::revolute) {
          for (const auto& [c, sn] : special_angles()) {
            auto h = g;
            h.emplace_back(j.cos, c);
            h.emplace_back(j.sin, sn);
            next.push_back(h);
          }
        } else {
          for (const auto& v : special_lengths()) {
            auto h = g;
            h.emplace_back(j.variable, v);
            next.push_back(h);
          }
        }
      }
      grid = std::move(next);
    }
    for (const auto& g : grid) {
      exmap at;
      for (const auto& [x, v] : g) at[x] = v;
      bool all_zero = true;
      for (const auto& e : s.equations)
        all_zero = all_zero && reduce_circles(e.subs(at), s.pairs).is_zero();
      if (!all_zero) continue;
      verdict.kind = VerdictKind::non_generic;
      verdict.method =
          "eliminating the joint variables gives the zero ideal, and a configuration with D = 0 "
          "and grad D = 0 for every parameter value exists (checked by substitution)";
      verdict.certificate = "elimination ideal <0>";
      const RealSearch point = found_at(at, true);
      set_witness(verdict, point, joints);
      if (options.settle_limits)
        settle_limits(verdict, s.system, s.equations, s.joint_symbols, s.present, joints, false,
                      options.deadline);
      return verdict;
    }
    verdict.method =
        "undecided: eliminating the joint variables gives the zero ideal (complex non-generic "
        "points for every parameter value), but no configuration valid for all parameter values "
        "was found";
    verdict.certificate = "elimination ideal <0>";
    return verdict;
  }
  // The pieces of V(E): a piece on which every coefficient of D/h vanishes holds degenerate
  // designs only (k ∈ rad P for every coefficient k, Rabinowitsch), and a piece without real
  // points holds no real design; the others are the conditions.
  verdict.certificate = "elimination ideal " + list_text(elimination);
  std::vector<SliceVariable> parameter_slices;
  for (const auto& p : parameters) {
    if (p.value) continue;
    SliceVariable sv;
    if (p.angle) {
      sv.pair = true;
      sv.cos = p.cos;
      sv.sin = p.sin;
    } else {
      sv.plain = p.symbol;
    }
    parameter_slices.push_back(sv);
  }
  int degenerate_pieces = 0, unreal_pieces = 0;
  std::string unreal_reason;
  for (const auto& piece : parameter_pieces(elimination, s.parameter_circles, s.free_parameters,
                                            s.angle_pairs, options.deadline)) {
    bool degenerate = true;
    for (const auto& k : rest_coefficients)
      degenerate = degenerate && in_radical(k, piece, s.free_parameters, options.deadline);
    if (degenerate) {
      ++degenerate_pieces;
      continue;
    }
    int budget = options.slice_budget;
    const auto real =
        find_real_point(piece, s.free_parameters, parameter_slices, budget, options.deadline);
    if (real.status == RealSearch::Status::none) {
      ++unreal_pieces;
      unreal_reason = real.reason;
      continue;
    }
    verdict.conditions.push_back(
        piece_text(piece, s.parameter_circles, s.free_parameters, options.deadline));
  }
  // The pieces come in an order that follows GiNaC's hash values, which vary between runs.
  std::sort(verdict.conditions.begin(), verdict.conditions.end());
  if (verdict.conditions.empty()) {
    verdict.kind = VerdictKind::generic;
    verdict.method =
        std::string(
            "eliminating the joint variables from <D, grad D, circle relations> leaves parameter "
            "values ") +
        (unreal_pieces == 0
             ? "under which det J vanishes identically only"
             : (degenerate_pieces == 0
                    ? "without real solutions only (" + unreal_reason + ")"
                    : "that are degenerate or not real only (" + unreal_reason + ")")) +
        ": every non-degenerate real design is generic";
    return verdict;
  }
  verdict.kind = VerdictKind::conditional;
  verdict.method =
      "eliminating the joint variables from <D, grad D, circle relations> (content of D assumed "
      "nonzero) leaves equations on the parameters: the family is non-generic only where they hold "
      "(Pai & Leu Thm 2)";
  // One angle only: two rational angles (0.3, 0.7) have algebraically dependent cosines.
  if (s.lindemann && s.transcendental.size() == 1) {
    std::string names;
    for (const auto& n : s.transcendental) names += (names.empty() ? "" : ", ") + n;
    verdict.kind = VerdictKind::generic;
    verdict.method +=
        "; the angle(s) " + names +
        " are algebraic numbers of radians, so their cosines are transcendental "
        "(Lindemann-Weierstrass) and satisfy none of these equations, nor those of degenerate_if: "
        "the design is generic";
    verdict.certificate = "family " + verdict.certificate + "; Lindemann-Weierstrass for " + names;
  }
  return verdict;
}

}  // namespace singscope::symbolic
