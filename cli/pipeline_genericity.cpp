// Genericity section of the analysis: which sub-manipulators Pai & Leu's Theorem 2 applies to,
// the calls into symbolic/genericity, and the report entries (verdict, witness, rank, strata).
#include <chrono>
#include <utility>

#include "cli/pipeline_detail.hpp"
#include "manipulators/errors.hpp"
#include "manipulators/symbols.hpp"
#include "manipulators/to_numeric.hpp"
#include "symbolic/determinant.hpp"
#include "symbolic/expression_text.hpp"
#include "symbolic/genericity.hpp"

namespace singscope::pipeline::detail {

using GiNaC::ex;

namespace {

/// Time given to the corank-1 test of an arm Pai & Leu's theorem does not cover.
constexpr int kCorank1Seconds = 5;

struct Part {
  std::string part, task;
  std::vector<int> joints;
  symbolic::ExMatrix block;  ///< the sub-manipulator's square Jacobian
  ex D;                      ///< its determinant
};

std::vector<symbolic::GenericityJoint> genericity_joints(const Part& p, const Chain& chain, const symbolic::TrigRing& ring) {
  std::vector<symbolic::GenericityJoint> out;
  for (int j : p.joints) {
    const std::string& name = chain.joints[static_cast<std::size_t>(j)].variable;
    if (const auto* pair = ring.joint_pair(j)) out.push_back(symbolic::GenericityJoint::revolute(name, pair->cos, pair->sin));
    else out.push_back(symbolic::GenericityJoint::prismatic(name, *ring.joint_plain(j)));
    const Joint& joint = chain.joints[static_cast<std::size_t>(j)];
    out.back().limits = std::pair{to_double(joint.limits.lo, chain), to_double(joint.limits.hi, chain)};
  }
  return out;
}

/// The design's constants as genericity parameters, with their values or free.
std::vector<symbolic::GenericityParameter> genericity_parameters(const ex& D, const Chain& chain,
                                                                 const symbolic::TrigRing& ring, bool with_values) {
  std::vector<symbolic::GenericityParameter> out;
  for (const symbolic::TrigVariable& t : ring.trig_variables()) {
    if (t.joint >= 0 || !(D.has(t.cos) || D.has(t.sin))) continue;
    std::optional<ex> value;
    std::string name = symbolic::to_text(t.angle);
    if (GiNaC::is_a<GiNaC::symbol>(t.angle)) {
      const Parameter* p = chain.find_parameter(name);
      if (with_values && p && p->value) value = *p->value;
    }
    out.push_back(symbolic::GenericityParameter::angle_pair(name, t.cos, t.sin, value));
  }
  for (const Parameter& p : chain.parameters) {
    const GiNaC::symbol& s = symbol_named(p.name);
    if (!D.has(s)) continue;
    out.push_back(symbolic::GenericityParameter::plain(p.name, s, with_values ? p.value : std::nullopt));
  }
  return out;
}

std::vector<RankStratum> strata(int j, int k, std::optional<int> witness_rank) {
  std::vector<RankStratum> out;
  for (int r = std::min(j, k) - 1; r >= 0; --r) {
    RankStratum s;
    s.rank = r;
    s.codimension = (j - r) * (k - r);
    s.dimension = j - s.codimension;
    s.must_be_empty = s.dimension < 0;
    if (witness_rank && *witness_rank == r)
      s.found = s.must_be_empty ? "witness of rank " + std::to_string(r) + " (a generic arm never reaches this stratum)"
                                : "witness of rank " + std::to_string(r);
    out.push_back(s);
  }
  return out;
}

std::string explain(const GenericityReport& g) {
  const std::string who = "The " + g.part + " (" + [&] {
    std::string s;
    for (const auto& v : g.joints) s += (s.empty() ? "" : ", ") + v;
    return s;
  }() + ")";
  if (g.verdict == "generic")
    return who + " is generic: wherever det J = 0 its gradient is non-zero, so the singular set is a smooth " +
           (g.joints.size() == 3 ? "surface." : "hypersurface of the joint space.");
  if (g.verdict == "non-generic")
    return who + " is non-generic: at the witness det J and its gradient vanish together" +
           (g.witness_rank ? ", and the rank of J drops to " + std::to_string(*g.witness_rank) : std::string()) +
           (g.witness_inside_limits ? (*g.witness_inside_limits ? "; this happens inside the joint limits"
                                                                : "; no such configuration lies inside the joint limits")
                                    : std::string()) +
           ".";
  if (g.verdict == "conditional")
    return who + " is generic except when its parameters satisfy the listed conditions.";
  return who + ": genericity could not be decided (" + g.method + ").";
}

GenericityReport decide(const Part& p, const Chain& chain, const symbolic::TrigRing& ring, const symbolic::Deadline& deadline) {
  std::vector<symbolic::DeterminantFactor> factors;
  const symbolic::TrigFactorization f = symbolic::factor_trig(p.D, ring);
  for (const auto& t : f.factors) factors.push_back({t.expression, t.multiplicity});
  const auto joints = genericity_joints(p, chain, ring);
  symbolic::GenericityOptions opts;
  opts.deadline = deadline;
  const auto with_values = genericity_parameters(p.D, chain, ring, true);
  const bool any_value = std::any_of(with_values.begin(), with_values.end(), [](const auto& q) { return q.value.has_value(); });
  const symbolic::Verdict design = symbolic::decide_genericity(p.D, joints, with_values, factors, opts);
  // The family verdict (parameters left symbolic) gives the conditions only; its witnesses go unused.
  symbolic::GenericityOptions family_opts = opts;
  family_opts.settle_limits = false;
  const symbolic::Verdict family =
      any_value ? symbolic::decide_genericity(p.D, joints, genericity_parameters(p.D, chain, ring, false), factors, family_opts)
                : design;

  GenericityReport g;
  g.part = p.part;
  g.task = p.task;
  for (int j : p.joints) g.joints.push_back(chain.joints[static_cast<std::size_t>(j)].variable);
  g.verdict = symbolic::to_string(design.kind);
  g.method = design.method;
  if (!design.limits_method.empty()) g.method += "; joint limits: " + design.limits_method;
  g.certificate = design.certificate;
  g.conditions = family.conditions;
  g.degenerate_if = family.degenerate_if;
  for (const auto& w : design.witness) g.witness[w.joint] = w.text;
  if (design.kind == symbolic::VerdictKind::non_generic && !design.witness_point.empty()) {
    GiNaC::matrix M(static_cast<unsigned>(p.block.size()), static_cast<unsigned>(p.block.size()));
    GiNaC::exmap values = chain.parameter_values();
    for (std::size_t r = 0; r < p.block.size(); ++r)
      for (std::size_t c = 0; c < p.block.size(); ++c)
        M(static_cast<unsigned>(r), static_cast<unsigned>(c)) = p.block[r][c].subs(values);
    g.witness_rank = symbolic::exact_rank_at(M, design.witness_point);
    g.witness_inside_limits = design.witness_inside_limits;
  }
  g.strata = strata(static_cast<int>(p.joints.size()), static_cast<int>(p.block.size()), g.witness_rank);
  g.explanation = explain(g);
  return g;
}

}  // namespace

void add_genericity(Analysis& a, const Chain& chain, symbolic::TrigRing& ring, const symbolic::Kinematics& kin,
                    const symbolic::DeterminantAnalysis& det, const symbolic::Deadline& deadline) {
  if (!det.square || det.degenerate) return;
  const int n = static_cast<int>(chain.size());
  std::vector<Part> parts;
  if (n == 3 && det.rows.size() == 3) {
    const auto J = symbolic::geometric_jacobian(kin, 0);
    parts.push_back({"whole arm", task_name(det.rows), {0, 1, 2}, symbolic::select_rows(J, det.rows), det.determinant});
  } else if (n == 6 && det.rows.size() == 6 && det.wrist_frame) {
    // Pai & Leu, Appendix B: about the wrist centre J = [A 0; C D], det J = det A det D.
    const auto J = symbolic::geometric_jacobian(kin, det.frame, det.wrist_frame);
    symbolic::ExMatrix A(3, std::vector<ex>(3)), D(3, std::vector<ex>(3));
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) {
        A[r][c] = J.m[r][c];
        D[r][c] = J.m[r + 3][c + 3];
      }
    const ex dA = symbolic::determinant(A, ring), dD = symbolic::determinant(D, ring);
    if (ring.normal_form(dA * dD - det.determinant).is_zero()) {
      parts.push_back({"positioning part", "position", {0, 1, 2}, A, dA});
      parts.push_back({"orienting part", "orientation", {3, 4, 5}, D, dD});
    }
  }
  bool corank1 = false;
  if (parts.empty()) {
    // Any other square arm: the corank-1 test grad det != 0 on det = 0 on the whole arm (issue 4
    // item 5), bounded in time because the ideal has up to 2n variables.
    const auto J = symbolic::geometric_jacobian(kin, 0);
    std::vector<int> all(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) all[static_cast<std::size_t>(j)] = j;
    parts.push_back({"whole arm (corank-1 test)", task_name(det.rows), all, symbolic::select_rows(J, det.rows), det.determinant});
    corank1 = true;
  }
  for (const Part& p : parts) {
    try {
      symbolic::Deadline part_deadline = deadline;
      if (corank1) {
        const auto bound = std::chrono::steady_clock::now() + std::chrono::seconds(kCorank1Seconds);
        if (!part_deadline || *part_deadline > bound) part_deadline = bound;
      }
      a.genericity.push_back(decide(p, chain, ring, part_deadline));
      if (corank1 && a.genericity.back().verdict == "undecided")
        a.genericity.back().method += " (the corank-1 test of an arm that is neither a 3-joint arm with a 3-D task nor a "
                                      "spherical-wrist 6R is given " + std::to_string(kCorank1Seconds) + " s)";
    } catch (const LimitError& e) {
      GenericityReport g;
      g.part = p.part;
      g.task = p.task;
      for (int j : p.joints) g.joints.push_back(chain.joints[static_cast<std::size_t>(j)].variable);
      g.verdict = "undecided";
      g.method = std::string("limit reached: ") + e.what();
      g.explanation = explain(g);
      a.genericity.push_back(g);
      a.complete = false;
    }
  }
  // Both halves have singularities when both determinants involve joint variables (a non-zero
  // joint-free determinant has no zero set); no second factorisation needed.
  if (parts.size() == 2 && !ring.is_joint_free(parts[0].D) && !ring.is_joint_free(parts[1].D))
    a.notes.push_back("the 6-joint map itself is non-generic: where a positioning and an orienting singularity "
                      "occur together, det J = det(positioning) det(orienting) has zero gradient (Pai & Leu, App. B)");
  if (corank1)
    a.notes.push_back("Pai & Leu's Theorem 2 applies to 3-joint arms with a 3-D task and to the halves of 6-joint arms "
                      "with a spherical wrist; for this arm the genericity entry is the corank-1 test (grad det J != 0 "
                      "wherever det J = 0) on the whole arm");
}

}  // namespace singscope::pipeline::detail
