// Genericity section of the report: symbolic::analyze_genericity decides, this file copies its
// typed result into GenericityReport entries (joint names, task, strata) and adds the notes.
#include <algorithm>

#include "singscope/pipeline/pipeline_detail.hpp"
#include "singscope/symbolic/genericity_analysis.hpp"
#include "singscope/symbolic/rank_strata.hpp"

namespace singscope::pipeline::detail {

namespace {

reports::GenericityReport report_of(const symbolic::PartGenericity& p,
                                    const manipulators::Chain& chain) {
  reports::GenericityReport g;
  g.part = p.sub.part;
  g.task = task_name(p.sub.rows);
  for (int j : p.sub.joints) g.joints.push_back(chain.joints[static_cast<std::size_t>(j)].variable);
  g.verdict = p.design.kind;
  g.method = p.design.method;
  g.certificate = p.design.certificate;
  g.conditions = p.conditions;
  g.degenerate_if = p.degenerate_if;
  g.degenerate_if_false_at_values = p.degenerate_if_false;
  for (const auto& w : p.design.witness) g.witness[w.joint] = w.text;
  if (p.design.kind == VerdictKind::non_generic && !p.design.witness_point.empty()) {
    g.witness_rank = p.witness_rank;
    g.witness_rank_bounds = p.witness_rank_bounds;
    g.witness_rank_method = p.witness_rank_method;
    g.witness_exact = p.witness_exact;
    g.witness_inside_limits = p.design.witness_inside_limits;
  }
  if (!p.limit_reached)
    g.strata = strata_report(static_cast<int>(p.sub.joints.size()),
                             static_cast<int>(p.sub.block.size()), g.witness_rank);
  return g;
}

}  // namespace

std::vector<reports::RankStratum> strata_report(int joints, int rows,
                                                std::optional<int> witness_rank) {
  std::vector<reports::RankStratum> out;
  for (const auto& s : symbolic::rank_strata(joints, rows))
    out.push_back({s.rank, s.codimension, s.dimension, s.must_be_empty,
                   witness_rank && *witness_rank == s.rank});
  return out;
}

symbolic::GenericityAnalysis add_genericity(reports::Analysis& a, const manipulators::Chain& chain,
                                            const symbolic::TrigRing& ring,
                                            const symbolic::Kinematics& kin,
                                            const symbolic::DeterminantAnalysis& det,
                                            const symbolic::Deadline& deadline) {
  symbolic::GenericityAnalysis ga = symbolic::analyze_genericity(chain, ring, kin, det, deadline);
  for (const auto& p : ga.parts) a.genericity.push_back(report_of(p, chain));
  if (!ga.complete) a.complete = false;
  // det J is printed for the family (parameters by name); with the design's values it can vanish
  // identically (a1 = 0), which the genericity test finds: the design is degenerate.
  const bool design_degenerate = std::any_of(ga.parts.begin(), ga.parts.end(), [](const auto& p) {
    const auto& d = p.design.degenerate_if;
    return std::find(d.begin(), d.end(), "always") != d.end();
  });
  if (design_degenerate && !a.determinant.degenerate) {
    a.determinant.degenerate = true;
    a.notes.push_back(
        "with the design's parameter values det J vanishes identically (the det J shown keeps the "
        "parameters by name, as for the family): the design is degenerate");
  }
  if (ga.halves_meet)
    a.notes.push_back(
        "the 6-joint map itself is non-generic: where a positioning and an orienting singularity "
        "occur together, det J = det(positioning) det(orienting) has zero gradient (Pai & Leu, "
        "App. B)");
  if (ga.corank1)
    a.notes.push_back(
        "Pai & Leu's Theorem 2 applies to 3-joint arms with a 3-D task and to the halves of "
        "6-joint arms "
        "with a spherical wrist; for this arm the genericity entry is the corank-1 test (grad det "
        "J != 0 "
        "wherever det J = 0) on the whole arm");
  return ga;
}

}  // namespace singscope::pipeline::detail
