// Singular-set section of a non-square arm's report: symbolic::singular_set decomposes
// {rank J < full}, this file copies the families into the report with their meaning (the
// factor's class for a codimension-one family, the geometric tests at the witness for the others)
// and adds the whole arm's genericity entry from Pai & Leu's codimension count and the proof of
// transversality along every family that symbolic::singular_set ran.
#include <algorithm>

#include "singscope/manipulators/to_numeric.hpp"
#include "singscope/pipeline/pipeline_detail.hpp"
#include "singscope/symbolic/compound_angles.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/factor_geometry.hpp"
#include "singscope/symbolic/shortest_form.hpp"
#include "singscope/symbolic/singular_set.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::pipeline::detail {

namespace {

/// Class and meaning of one family.
void describe(reports::SingularComponentReport& out, const symbolic::SingularComponent& c,
              const symbolic::TrigRing& ring, const symbolic::Kinematics& kin,
              const symbolic::DeterminantAnalysis& det) {
  if (c.codimension_one && c.equations.size() == 1) {
    for (const auto& f : det.factors)
      if (ring.normal_form(f.expression - c.equations[0]).is_zero() ||
          ring.normal_form(f.expression + c.equations[0]).is_zero()) {
        out.klass = f.klass;
        out.meaning = f.meaning;
        out.evidence = f.evidence;
        return;
      }
  }
  if (c.witness) {
    const symbolic::ArmGeometry geometry(kin, det.rows, det.wrist_frame);
    const symbolic::GeometricClass g = geometry.classify_at(
        {symbolic::ZeroSetPoint{c.witness->point, c.witness->exact}}, "the witness");
    out.klass = g.klass;
    out.meaning = "J drops to rank " + std::to_string(c.rank_on_component) + " here. " + g.meaning;
    out.evidence = g.evidence;
    return;
  }
  out.klass = FactorClass::coupled;
  out.meaning = "no real point of this family was found, so its class is not checked";
}

reports::SingularComponentReport report_of(const symbolic::SingularComponent& c,
                                           const manipulators::Chain& chain,
                                           const symbolic::TrigRing& ring,
                                           const symbolic::Kinematics& kin,
                                           const symbolic::DeterminantAnalysis& det) {
  reports::SingularComponentReport r;
  for (const GiNaC::ex& e : c.equations)
    r.equations.push_back(symbolic::to_text(symbolic::shortest_form(e, ring)));
  r.dimension = c.dimension;
  r.codimension = c.codimension;
  r.expected_codimension = c.expected_codimension;
  r.rank_on_component = c.rank_on_component;
  r.real = c.real;
  if (c.witness)
    for (const auto& w : c.witness->values) r.witness[w.joint] = w.text;
  r.witness_exact = c.witness_exact;
  for (int j : c.joints) r.joints.push_back(chain.joints[static_cast<std::size_t>(j)].variable);
  r.within_limits = c.within_limits;
  r.limits_method = c.limits_method;
  r.irreducible = c.irreducible == symbolic::Irreducibility::proved      ? "proved"
                  : c.irreducible == symbolic::Irreducibility::reducible ? "reducible"
                                                                         : "not_proved";
  r.irreducible_reason = c.irreducible_reason;
  for (const symbolic::PrimeComponent& p : c.primes) {
    reports::PrimeComponentReport prime;
    for (const GiNaC::ex& e : p.equations)
      prime.equations.push_back(symbolic::to_text(symbolic::shortest_form(e, ring)));
    prime.dimension = p.dimension;
    r.primes.push_back(std::move(prime));
  }
  if (c.limits_point) {
    for (const auto& w : c.limits_point->values) r.limits_point[w.joint] = w.text;
    r.limits_point_exact = c.limits_point->exact;
  }
  describe(r, c, ring, kin, det);
  return r;
}

/// "e1 = 0, e2 = 0": a family's equations as the methods cite them.
std::string equations_text(const reports::SingularComponentReport& c) {
  std::string eq;
  for (const auto& e : c.equations) eq += (eq.empty() ? "" : ", ") + e + " = 0";
  return eq;
}

/// Pai & Leu's count on the whole arm: a real family of codimension below (rows - r)(cols - r)
/// makes it non-generic, and so does an exact point where J is not transversal to its rank
/// stratum (a family's witness, or a point of the set a failed proof left); `generic` needs the
/// proof of transversality at every point of every family (symbolic/transversality.hpp).
reports::GenericityReport whole_arm_entry(const symbolic::SingularSet& set,
                                          const reports::SingularSetReport& report,
                                          const manipulators::Chain& chain,
                                          const std::string& task) {
  reports::GenericityReport g;
  g.part = GenericityPart::whole_arm_codimension;
  g.task = task;
  for (const manipulators::Joint& j : chain.joints) g.joints.push_back(j.variable);
  // The offending family: one inside the joint limits first, then one not known to miss them.
  std::optional<std::size_t> offending;
  const auto rank_of = [](const std::optional<bool>& within) {
    return within ? (*within ? 0 : 2) : 1;
  };
  for (std::size_t i = 0; i < set.components.size(); ++i) {
    const auto& c = set.components[i];
    if (!c.real.value_or(false) || !c.witness || c.codimension >= c.expected_codimension) continue;
    if (!offending || rank_of(c.within_limits) < rank_of(set.components[*offending].within_limits))
      offending = i;
  }
  if (offending) {
    const std::size_t i = *offending;
    const auto& c = set.components[i];
    g.verdict = VerdictKind::non_generic;
    g.witness = report.components[i].witness;
    g.witness_rank = c.rank_on_component;
    g.witness_exact = report.components[i].witness_exact;
    if (c.within_limits == std::optional<bool>(true) && c.limits_point) {
      g.witness = report.components[i].limits_point;
      g.witness_rank = c.limits_point_rank;
      g.witness_exact = c.limits_point->exact;
    }
    g.witness_inside_limits = c.within_limits;
    g.method = "the singular-set family " + equations_text(report.components[i]) +
               " has codimension " + std::to_string(c.codimension) + ", below the " +
               std::to_string(c.expected_codimension) + " Pai & Leu's count gives a generic " +
               std::to_string(set.rows) + " x " + std::to_string(set.cols) + " Jacobian at rank " +
               std::to_string(c.rank_on_component) +
               " (dimension by Groebner basis, witness checked)" +
               (c.limits_method.empty() ? std::string() : "; joint limits: " + c.limits_method);
  }
  // Pai & Leu's second condition at the exact witnesses: J transversal to its rank stratum.
  std::optional<std::size_t> not_transversal;
  int tested = 0;
  for (std::size_t i = 0; i < set.components.size() && g.verdict != VerdictKind::non_generic; ++i) {
    const auto& t = set.components[i].transversality;
    if (!t || t->normal_dimension == 0) continue;
    ++tested;
    if (!t->transversal() && !not_transversal) not_transversal = i;
  }
  if (not_transversal) {
    const std::size_t i = *not_transversal;
    const auto& c = set.components[i];
    const auto& t = *c.transversality;
    g.verdict = VerdictKind::non_generic;
    g.witness = report.components[i].witness;
    g.witness_rank = t.rank;
    g.witness_exact = report.components[i].witness_exact;
    g.method =
        "J is not transversal to the rank-" + std::to_string(t.rank) +
        " stratum at the exact witness of the family " + equations_text(report.components[i]) +
        ": the derivative of J maps the joint space onto a space of dimension " +
        std::to_string(t.image_rank) + " of the stratum's " + std::to_string(t.normal_dimension) +
        "-dimensional normal space Hom(ker J, coker J) (exact rational linear algebra), so the "
        "family is not a transversal "
        "preimage of the stratum (Pai & Leu's genericity condition fails there)";
  }
  const auto* proof = set.transversality ? &*set.transversality : nullptr;
  if (g.verdict != VerdictKind::non_generic && set.non_transversal_point && proof) {
    const auto& t = *set.non_transversal_test;
    g.verdict = VerdictKind::non_generic;
    g.witness.clear();
    for (const auto& w : set.non_transversal_point->values) g.witness[w.joint] = w.text;
    g.witness_rank = t.rank;
    g.witness_exact = true;
    g.method = "J is not transversal to the rank-" + std::to_string(t.rank) +
               " stratum at an exact point of the family " +
               equations_text(report.components[proof->family]) +
               ": the derivative of J maps the joint space onto a space of dimension " +
               std::to_string(t.image_rank) + " of the stratum's " +
               std::to_string(t.normal_dimension) +
               "-dimensional normal space Hom(ker J, coker J) (exact rational linear algebra); the "
               "point was found "
               "on the set where the proof of transversality along the family failed (" +
               proof->reason + ")";
  }
  if (g.verdict != VerdictKind::non_generic && proof &&
      proof->outcome == symbolic::TransversalityProof::Outcome::proved) {
    std::size_t unreal = 0;
    for (const auto& c : set.components) unreal += c.real == std::optional<bool>(false);
    g.verdict = VerdictKind::generic;
    g.method =
        "J meets every rank stratum transversally at every point of its singular set, complex "
        "points included "
        "(Pai & Leu's genericity): the decomposition is complete and every family has its expected "
        "codimension; on " +
        (set.components.size() - unreal == 1
             ? std::string("the family")
             : "each of the " + std::to_string(set.components.size() - unreal) + " families") +
        " with real points, for each rank r that J takes there, on every chart where an r x r "
        "minor of J is nonzero, the family's equations, "
        "the (r+1)-minors bordering that minor (zero exactly where J has rank r) and the maximal "
        "minors of their "
        "derivatives along the joints (the normal map U^T dJ K times the minor) have no common "
        "zero with the circle "
        "relations (Groebner basis {1}: " +
        std::to_string(proof->charts) + " charts, " + std::to_string(proof->emptiness_tests) +
        " proofs that no lower rank occurs, " + std::to_string(proof->groebner_bases) +
        " Groebner bases); the lowest rank on the singular set is " +
        std::to_string(proof->lowest_rank) +
        (unreal ? "; " + std::to_string(unreal) + (unreal == 1 ? " family" : " families") +
                      " proved to have no real point need no proof"
                : "");
  }
  if (g.verdict != VerdictKind::non_generic && g.verdict != VerdictKind::generic) {
    g.verdict = VerdictKind::undecided;
    const std::string witnesses =
        "every family of the singular set has at least its expected codimension, and J is "
        "transversal to its "
        "rank stratum at the exact witnesses of " +
        std::to_string(tested) + " of " + std::to_string(set.components.size()) +
        " families (the others have no exact witness)";
    if (!set.complete)
      g.method =
          "the singular-set decomposition is incomplete (a work limit, or a bound on its input: "
          "its method says which), so no family count decides genericity";
    else if (!proof)
      g.method = witnesses + "; transversality at every point was not tried (" +
                 set.transversality_skipped + "), so genericity is not claimed";
    else if (proof->outcome == symbolic::TransversalityProof::Outcome::limit_reached)
      g.method = witnesses +
                 "; the proof of transversality at every point stopped: " + proof->reason +
                 ", so genericity is not claimed";
    else
      g.method = witnesses + "; the proof of transversality at every point failed on the family " +
                 equations_text(report.components[proof->family]) + " at rank " +
                 std::to_string(proof->rank) + ": " + proof->reason +
                 "; no real point of that set where J is not transversal was found, so genericity "
                 "is not decided";
  }
  g.strata = strata_report(set.cols, set.rows, g.witness_rank);
  return g;
}

}  // namespace

std::optional<symbolic::SingularSet> add_singular_set(reports::Analysis& a,
                                                      const manipulators::Chain& chain,
                                                      const symbolic::TrigRing& ring,
                                                      const symbolic::Kinematics& kin,
                                                      const symbolic::DeterminantAnalysis& det,
                                                      const symbolic::Deadline& deadline) {
  if (det.square || det.degenerate) return std::nullopt;
  std::vector<std::string> missing;
  for (const manipulators::Parameter& p : chain.parameters)
    if (!p.value) missing.push_back(p.name);
  if (!missing.empty()) {
    std::string names;
    for (const auto& n : missing) names += (names.empty() ? "" : ", ") + n;
    a.notes.push_back("singular set not computed: parameter(s) " + names +
                      " have no value (the decomposition needs every length and angle)");
    return std::nullopt;
  }
  symbolic::SingularSetOptions options;
  options.values = chain.parameter_values();
  options.deadline = deadline;
  for (const manipulators::Joint& j : chain.joints)
    options.limits.emplace_back(manipulators::to_double(j.limits.lo, chain),
                                manipulators::to_double(j.limits.hi, chain));
  // The determinant stage's maximal minors, when the arm has more joints than task rows: each
  // is then a k x k minor of J's columns, which a change of frame or reference point multiplies
  // by a determinant of 1, so they are those of minors_jacobian() exactly (normal forms are
  // canonical). Parameter values are substituted into them (and their common factors found
  // again); with none, the common factors are shared too.
  std::vector<GiNaC::ex> minors;
  symbolic::SingularSet set;
  try {
    if (det.rows.size() < chain.size()) {
      for (const GiNaC::ex& m : det.minors)
        minors.push_back(options.values.empty() ? m : ring.normal_form(m.subs(options.values)));
      options.minors = &minors;
      if (options.values.empty()) options.common_factors = &det.minors_common;
    }
    set = symbolic::singular_set(symbolic::minors_jacobian(kin, det.rows), ring, options);
  } catch (const LimitError& e) {
    a.notes.push_back(std::string("singular set not computed: limit reached: ") + e.what());
    a.complete = false;
    return std::nullopt;
  } catch (const std::invalid_argument& e) {
    a.notes.push_back(std::string("singular set not computed: ") + e.what());
    return std::nullopt;
  }
  a.timings.minors_seconds = set.minors_seconds;
  reports::SingularSetReport report;
  report.rank = set.rank;
  report.complete = set.complete;
  report.method = set.method;
  for (const auto& c : set.components)
    report.components.push_back(report_of(c, chain, ring, kin, det));
  a.genericity.push_back(whole_arm_entry(set, report, chain, task_name(det.rows)));
  a.singular_set = std::move(report);
  return set;
}

}  // namespace singscope::pipeline::detail
