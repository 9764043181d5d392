#include "singscope/symbolic/genericity_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/manipulators/symbols.hpp"
#include "singscope/manipulators/to_numeric.hpp"
#include "singscope/symbolic/certified_rank.hpp"
#include "singscope/symbolic/corank_two_witness.hpp"
#include "singscope/symbolic/enclosures.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/interval_polynomial.hpp"
#include "singscope/symbolic/trig_factorization.hpp"
#include "singscope/symbolic/witness_limits.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::symbolic {

using GiNaC::ex;

namespace {

/// The work limit of each verdict's Groebner computations (GroebnerWorkLimit): bytes of
/// big-integer coefficients allocated in all. The catalogue's arms use at most 0.2 MB (PUMA 560:
/// 170 kB); a 3R arm with 0.3 rad twists and general lengths, whose coefficients explode,
/// allocates 200 MB a second and ran for minutes without it.
constexpr std::uint64_t kGroebnerCoefficientBytes = 1'000'000'000ULL;
/// The same limit for the family verdict (parameters free), which gives the conditions only:
/// still 500 times what the catalogue's families use, and it ends the family test of a 3R with a
/// free length whose elimination runs away (about 100 MB of coefficients a second) in a tenth of
/// the time the design's limit would take.
constexpr std::uint64_t kFamilyCoefficientBytes = 100'000'000ULL;

std::vector<GenericityJoint> genericity_joints(const SubManipulator& p,
                                               const manipulators::Chain& chain,
                                               const TrigRing& ring) {
  std::vector<GenericityJoint> out;
  for (int j : p.joints) {
    const manipulators::Joint& joint = chain.joints[static_cast<std::size_t>(j)];
    if (const auto* pair = ring.joint_pair(j))
      out.push_back(GenericityJoint::revolute(joint.variable, pair->cos, pair->sin));
    else
      out.push_back(GenericityJoint::prismatic(joint.variable, *ring.joint_plain(j)));
    out.back().limits = std::pair{manipulators::to_double(joint.limits.lo, chain),
                                  manipulators::to_double(joint.limits.hi, chain)};
  }
  return out;
}

/// The design's constants in D as genericity parameters, with their values or free.
std::vector<GenericityParameter> genericity_parameters(const ex& D,
                                                       const manipulators::Chain& chain,
                                                       const TrigRing& ring, bool with_values) {
  std::vector<GenericityParameter> out;
  for (const TrigVariable& t : ring.trig_variables()) {
    if (t.joint >= 0 || !(D.has(t.cos) || D.has(t.sin))) continue;
    std::optional<ex> value;
    std::string name = to_text(t.angle);
    if (GiNaC::is_a<GiNaC::symbol>(t.angle)) {
      const manipulators::Parameter* p = chain.find_parameter(name);
      if (with_values && p && p->value) value = *p->value;
    } else if (GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(t.angle))) {
      value = t.angle;  // a constant angle of the design (pi/3, 0.3), in the family test too
    }
    out.push_back(GenericityParameter::angle_pair(name, t.cos, t.sin, value));
  }
  for (const auto& r : ring.radical_constants())
    if (D.has(r.symbol))
      out.push_back(GenericityParameter::plain(to_text(r.value), r.symbol, r.value));
  for (const manipulators::Parameter& p : chain.parameters) {
    const GiNaC::symbol& s = manipulators::symbol_named(p.name);
    if (!D.has(s)) continue;
    out.push_back(GenericityParameter::plain(p.name, s, with_values ? p.value : std::nullopt));
  }
  return out;
}

/// The design's constants by ring symbol: exact values where they are algebraic (parameter values,
/// the cosine of pi/3, square roots), and an enclosure of every one (the only form of a
/// transcendental angle's cosine and sine). A parameter without a value is in neither.
struct DesignConstants {
  GiNaC::exmap exact;
  std::map<ex, Interval, GiNaC::ex_is_less> enclosed;
};

DesignConstants design_constants(const manipulators::Chain& chain, const TrigRing& ring) {
  DesignConstants v;
  const GiNaC::exmap values = chain.parameter_values();
  auto add = [&](const ex& symbol, const ex& value, bool exact) {
    try {
      v.enclosed[symbol] = enclose(value);
      if (exact) v.exact[symbol] = value;
    } catch (const std::invalid_argument&) {  // not a real number: a free parameter in it
    }
  };
  for (const manipulators::Parameter& p : chain.parameters)
    if (p.value) add(manipulators::symbol_named(p.name), p.value->subs(values), true);
  for (const TrigVariable& t : ring.trig_variables()) {
    if (t.joint >= 0) continue;
    if (t.algebraic) {
      add(t.cos, t.algebraic->first.subs(values), true);
      add(t.sin, t.algebraic->second.subs(values), true);
    } else {
      const ex angle = t.angle.subs(values);
      add(t.cos, GiNaC::cos(angle), false);
      add(t.sin, GiNaC::sin(angle), false);
    }
  }
  for (const auto& r : ring.radical_constants()) add(r.symbol, r.value.subs(values), true);
  return v;
}

/// Whether the alternative `piece` (all its generators zero) is proved false at the design: some
/// generator is a nonzero rational after exact substitution, or its enclosure excludes 0.
bool false_at_design(const std::vector<ex>& piece, const DesignConstants& v) {
  for (const ex& g : piece) {
    const ex e = g.subs(v.exact).expand();
    if (e.info(GiNaC::info_flags::rational)) {
      if (!e.is_zero()) return true;
      continue;
    }
    try {
      Interval sum = point(0);
      for (const auto& t : compile_interval_polynomial(g, {}, v.enclosed).terms)
        sum = sum + t.coefficient;
      if (!sum.contains_zero()) return true;
    } catch (const std::invalid_argument&) {  // a symbol without a value
    }
  }
  return false;
}

/// An undecided design whose det J involves exactly four revolute joints: a real configuration
/// of rank <= n - 2, proved by interval arithmetic (corank_two_witness.hpp), makes it non-generic.
/// Returns true when the verdict was replaced; otherwise the method says what the search did.
bool try_corank_two(Verdict& verdict, const SubManipulator& p, const manipulators::Chain& chain,
                    const TrigRing& ring, const std::vector<GenericityJoint>& joints) {
  std::vector<AnglePair> solved, fixed;
  CorankTwoOptions options;
  for (const auto& j : joints) {
    if (j.type != JointType::revolute) return false;
    const AnglePair pair{j.cos, j.sin};
    if (p.determinant.has(j.cos) || p.determinant.has(j.sin)) {
      solved.push_back(pair);
      options.limits.push_back(j.limits);
    } else {
      fixed.push_back(pair);
    }
  }
  if (solved.size() != 4) return false;
  // The design's constants: parameter values substituted, constant angles and roots enclosed.
  const GiNaC::exmap values = chain.parameter_values();
  ExMatrix block = p.block;
  for (auto& row : block)
    for (auto& e : row) e = e.subs(values);
  for (const manipulators::Parameter& q :
       chain.parameters)  // a free parameter: the family, not a design
    for (const auto& row : block)
      for (const auto& e : row)
        if (e.has(manipulators::symbol_named(q.name))) return false;
  // Enclosures of the constant angles' pairs and the roots (those of the parameters go unused).
  const auto constants = design_constants(chain, ring).enclosed;
  try {
    const CorankTwoWitness w = find_corank_two_witness(block, solved, fixed, constants, options);
    if (!w.found) {
      verdict.method +=
          "; a configuration of rank <= n - 2 (which would make the arm non-generic) was "
          "not proved either: " +
          w.reason;
      return false;
    }
    const std::string n = std::to_string(p.block.size());
    std::string box;
    for (std::size_t i = 0, s = 0; i < joints.size(); ++i) {
      if (!(p.determinant.has(joints[i].cos) || p.determinant.has(joints[i].sin))) continue;
      box += (box.empty() ? "" : ", ") + joints[i].name + " in [" +
             manipulators::short_number(w.box[s].lo, 17) + ", " +
             manipulators::short_number(w.box[s].hi, 17) + "]";
      ++s;
    }
    const std::string undecided = verdict.method;
    verdict.kind = VerdictKind::non_generic;
    verdict.method = "J has rank <= " + std::to_string(p.block.size() - 2) +
                     " at a real configuration, proved by the Krawczyk test "
                     "(outward-rounded interval arithmetic) on J v = 0, J w = 0 with independent "
                     "kernel vectors v, w; every " +
                     std::to_string(p.block.size() - 1) +
                     "-minor of J vanishes there, so D = 0 and grad D = 0 (dD/dq = "
                     "trace(adj J dJ/dq), adj J = 0); found after " +
                     std::to_string(w.evaluations) + " evaluations of J from " +
                     std::to_string(w.starts) +
                     " starting point(s), a count of work; the exact test before it: " + undecided;
    verdict.certificate = "Krawczyk box of the " + n + " x " + n + " kernel system: " + box;
    set_witness(verdict, w.point, joints);
    verdict.witness_inside_limits = w.inside_limits;
    verdict.limits_method =
        !w.inside_limits ? ""
        : *w.inside_limits
            ? "the proved box lies inside the joint limits"
            : "whether a configuration of rank <= n - 2 lies inside the joint limits is undecided: "
              "the proved ones found lie outside";
    return true;
  } catch (const std::invalid_argument& e) {
    verdict.method +=
        std::string("; the certified rank <= n - 2 search does not apply: ") + e.what();
    return false;
  }
}

PartGenericity decide(const SubManipulator& p, const manipulators::Chain& chain,
                      const TrigRing& ring, const Deadline& deadline,
                      std::optional<std::size_t> max_groebner_terms) {
  std::vector<DeterminantFactor> factors;
  for (const auto& t : factor_trig(p.determinant, ring).factors)
    factors.push_back({t.expression, t.multiplicity});
  const auto joints = genericity_joints(p, chain, ring);
  GenericityOptions opts;
  opts.deadline = deadline;
  opts.max_groebner_terms = max_groebner_terms;
  opts.max_coefficient_bytes = kGroebnerCoefficientBytes;
  const auto with_values = genericity_parameters(p.determinant, chain, ring, true);
  const bool any_value = std::any_of(
      chain.parameters.begin(), chain.parameters.end(), [&](const manipulators::Parameter& q) {
        return q.value && p.determinant.has(manipulators::symbol_named(q.name));
      });
  PartGenericity out;
  out.sub = p;
  out.design = decide_genericity(p.determinant, joints, with_values, factors, opts);
  // Past --timeout the caller stops anyway: the search (a fixed budget of work) is not started.
  const bool in_time = !deadline || std::chrono::steady_clock::now() < *deadline;
  const bool corank_two = in_time && out.design.kind == VerdictKind::undecided &&
                          !p.block.empty() && p.block.size() == p.block[0].size() &&
                          try_corank_two(out.design, p, chain, ring, joints);
  // The family verdict (parameters left symbolic) gives the conditions only; its witnesses go
  // unused, so it skips the joint-limit search.
  GenericityOptions family_opts = opts;
  family_opts.settle_limits = false;
  family_opts.max_coefficient_bytes = kFamilyCoefficientBytes;
  const Verdict family =
      any_value ? decide_genericity(p.determinant, joints,
                                    genericity_parameters(p.determinant, chain, ring, false),
                                    factors, family_opts)
                : out.design;
  out.conditions = family.conditions;
  // An undecided family test leaves `conditions` empty: say so, so that empty does not read as
  // "no condition".
  if (any_value && family.kind == VerdictKind::undecided)
    out.design.method +=
        "; the family's conditions (the parameters left free) were not decided: " + family.method;
  out.degenerate_if = family.degenerate_if;
  if (family.degenerate_pieces.size() == family.degenerate_if.size()) {
    const DesignConstants values = design_constants(chain, ring);
    for (std::size_t i = 0; i < family.degenerate_if.size(); ++i)
      if (false_at_design(family.degenerate_pieces[i], values))
        out.degenerate_if_false.push_back(family.degenerate_if[i]);
  }
  if (!out.design.limits_method.empty())
    out.design.method += "; joint limits: " + out.design.limits_method;
  if (!out.design.field.empty())
    out.design.method +=
        "; decided over the number field " + out.design.field +
        " of the design's constants, each square root r written y^2 with y real so that only "
        "this real embedding counts";
  if (!out.design.named_constants.empty()) {
    std::string names;
    for (const auto& n : out.design.named_constants) names += (names.empty() ? "" : ", ") + n;
    out.design.method +=
        "; the angle(s) " + names +
        " have no algebraic cosine and sine: both are kept as named constants with cos^2 + sin^2 = "
        "1, so this verdict is the family's over that angle";
  }
  // The rank at the witness: exact at an exact witness; at an approximate one the rank of the
  // rational approximation proves nothing, so a lower bound is certified (certified_rank.hpp)
  // and det J = 0 at the true witness bounds it by size - 1; the rank is given when they meet.
  if (out.design.kind == VerdictKind::non_generic && !out.design.witness_point.empty()) {
    const auto size = static_cast<unsigned>(p.block.size());
    GiNaC::matrix M(size, size);
    const GiNaC::exmap values = chain.parameter_values();
    for (unsigned r = 0; r < size; ++r)
      for (unsigned c = 0; c < size; ++c) M(r, c) = p.block[r][c].subs(values);
    out.witness_exact = out.design.witness_exact;
    if (out.design.witness_exact) {
      out.witness_rank = exact_rank_at(M, out.design.witness_point);
      if (out.witness_rank) out.witness_rank_method = "exact rank of J at the exact witness";
    } else if (out.design.witness_distance <= 0) {
      out.witness_rank_method =
          "rank not certified: the approximate witness has no proved distance bound";
    } else if (const auto b = certified_rank_lower_bound(M, out.design.witness_point,
                                                         out.design.witness_distance)) {
      const int upper = static_cast<int>(size) - (corank_two ? 2 : 1);
      out.witness_rank_bounds = std::pair{std::min(b->lower, upper), upper};
      out.witness_rank_method = b->method + "; rank <= " + std::to_string(upper) +
                                (corank_two ? " proved at the true witness (the Krawczyk box)"
                                            : " because det J = 0 at the exact witness");
      if (b->lower >= upper) out.witness_rank = upper;
    } else {
      out.witness_rank_method =
          "rank not certified: J has constants that are not rational at the witness";
    }
  }
  return out;
}

}  // namespace

GenericityAnalysis analyze_genericity(const manipulators::Chain& chain, const TrigRing& ring,
                                      const Kinematics& kin, const DeterminantAnalysis& det,
                                      const Deadline& deadline) {
  GenericityAnalysis out;
  const std::vector<SubManipulator> parts = genericity_parts(kin, det, ring);
  out.corank1 = parts.size() == 1 && parts[0].part == GenericityPart::whole_arm_corank1;
  for (const SubManipulator& p : parts) {
    try {
      out.parts.push_back(
          decide(p, chain, ring, deadline,
                 out.corank1 ? std::optional<std::size_t>(kCorank1MaxTerms) : std::nullopt));
    } catch (const LimitError& e) {
      PartGenericity g;
      g.sub = p;
      g.design.kind = VerdictKind::undecided;
      g.design.method = std::string("limit reached: ") + e.what();
      g.limit_reached = true;
      out.parts.push_back(std::move(g));
      out.complete = false;
    }
  }
  // Both halves have singularities when both determinants involve joint variables (a non-zero
  // joint-free determinant has no zero set).
  out.halves_meet = parts.size() == 2 && !ring.is_joint_free(parts[0].determinant) &&
                    !ring.is_joint_free(parts[1].determinant);
  return out;
}

}  // namespace singscope::symbolic
