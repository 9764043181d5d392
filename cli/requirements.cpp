#include "cli/requirements.hpp"

#include <algorithm>

#include "manipulators/expression.hpp"
#include "symbolic/trig_ring.hpp"

namespace singscope::cli {

const std::vector<std::string>& requirement_names() {
  static const std::vector<std::string> names{"generic", "not-degenerate", "agreement", "generic-within-limits"};
  return names;
}

namespace {

std::string joint_list(const GenericityReport& g) {
  std::string s;
  for (const auto& j : g.joints) s += (s.empty() ? "" : ", ") + j;
  return g.part + " (" + s + ")";
}

std::string conditions_text(const std::vector<std::string>& c) {
  std::string s;
  for (const auto& x : c) s += (s.empty() ? "" : "; ") + x;
  return s;
}

}  // namespace

RequirementResult judge(const std::string& requirement, const Analysis& a) {
  RequirementResult r{requirement, true, {}};
  if (requirement == "generic") {
    if (a.genericity.empty()) {
      r.holds = false;
      r.reasons.push_back("no sub-manipulator could be tested for genericity (Pai & Leu's test needs a 3-joint arm "
                          "with a 3-D task or a 6-joint arm with a spherical wrist)");
    }
    for (const GenericityReport& g : a.genericity) {
      if (g.verdict == "generic") {
        r.reasons.push_back(joint_list(g) + " is generic");
        continue;
      }
      r.holds = false;
      std::string why = joint_list(g) + " is " + g.verdict;
      if (g.verdict == "conditional") why += " (non-generic when " + conditions_text(g.conditions) + ")";
      else if (!g.witness.empty()) {
        why += " (witness";
        for (const auto& [k, v] : g.witness) why += " " + k + " = " + v;
        why += ")";
      } else if (!g.method.empty()) {
        why += ": " + g.method;
      }
      r.reasons.push_back(why);
    }
  } else if (requirement == "not-degenerate") {
    r.holds = !a.determinant.degenerate;
    r.reasons.push_back(r.holds ? "det J is not identically zero"
                                : std::string(a.determinant.square ? "det J" : "every maximal minor of J") +
                                      " is identically zero for the task " + a.task_name);
  } else if (requirement == "agreement") {
    if (!a.numeric) {
      r.holds = false;
      r.reasons.push_back("no numeric verification was run (it needs every parameter to have a value; do not pass --no-numeric)");
    } else {
      r.holds = a.numeric->unexplained_near_singular == 0 && a.numeric->spurious_factors == 0;
      r.reasons.push_back(std::to_string(a.numeric->unexplained_near_singular) + " unexplained near-singular samples, " +
                          std::to_string(a.numeric->spurious_factors) + " spurious factors in " +
                          std::to_string(a.numeric->samples) + " samples");
    }
  } else if (requirement == "generic-within-limits") {
    for (const GenericityReport& g : a.genericity) {
      if (g.verdict == "non-generic" && g.witness_inside_limits.value_or(true)) {
        r.holds = false;
        r.reasons.push_back(joint_list(g) + " has a non-genericity witness inside the joint limits" +
                            (g.witness_inside_limits ? "" : " (or it could not be placed)"));
      } else if (g.verdict == "undecided" || g.verdict == "conditional") {
        r.holds = false;
        r.reasons.push_back(joint_list(g) + " is " + g.verdict);
      }
    }
  }
  return r;
}

namespace {

/// A report's factor expressions as ring elements of `chain`'s ring.
std::vector<GiNaC::ex> factors_in(const Analysis& a, const Chain& chain, symbolic::TrigRing& ring,
                                  std::vector<std::string>& problems) {
  std::vector<std::string> names;
  for (const Joint& j : chain.joints) names.push_back(j.variable);
  for (const Parameter& p : chain.parameters) names.push_back(p.name);
  std::vector<GiNaC::ex> out;
  for (const FactorReport& f : a.determinant.factors) {
    try {
      out.push_back(ring.from_functions(parse_expression(f.expression.text, names)));
    } catch (const std::exception& e) {
      problems.push_back("cannot read factor '" + f.expression.text + "' of the baseline: " + e.what());
      out.push_back(0);
    }
  }
  return out;
}

bool proportional(const GiNaC::ex& f, const GiNaC::ex& g) {
  if (f.is_zero() || g.is_zero()) return false;
  const GiNaC::ex ratio = GiNaC::normal(f / g);
  return GiNaC::is_a<GiNaC::numeric>(ratio);
}

}  // namespace

RequirementResult compare_with_baseline(const Analysis& a, const Chain& chain, const Analysis& baseline) {
  RequirementResult r{"baseline", true, {}};
  symbolic::TrigRing ring(chain);
  std::vector<std::string> problems;
  const auto mine = factors_in(a, chain, ring, problems), theirs = factors_in(baseline, chain, ring, problems);
  for (const auto& p : problems) r.reasons.push_back(p);
  if (!problems.empty()) r.holds = false;
  if (a.task_rows != baseline.task_rows) {
    r.holds = false;
    r.reasons.push_back("task rows changed");
  }
  if (a.determinant.degenerate != baseline.determinant.degenerate) {
    r.holds = false;
    r.reasons.push_back(a.determinant.degenerate ? "det J became identically zero" : "det J is no longer identically zero");
  }
  std::vector<bool> matched(theirs.size(), false);
  for (std::size_t i = 0; i < mine.size(); ++i) {
    std::size_t k = theirs.size();
    for (std::size_t j = 0; j < theirs.size(); ++j)
      if (!matched[j] && proportional(mine[i], theirs[j])) k = j;
    const FactorReport& f = a.determinant.factors[i];
    if (k == theirs.size()) {
      r.holds = false;
      r.reasons.push_back("factor " + f.expression.text + " appeared");
      continue;
    }
    matched[k] = true;
    const FactorReport& b = baseline.determinant.factors[k];
    if (f.multiplicity != b.multiplicity) {
      r.holds = false;
      r.reasons.push_back("factor " + f.expression.text + " changed multiplicity from " + std::to_string(b.multiplicity) +
                          " to " + std::to_string(f.multiplicity));
    }
  }
  for (std::size_t j = 0; j < theirs.size(); ++j)
    if (!matched[j]) {
      r.holds = false;
      r.reasons.push_back("factor " + baseline.determinant.factors[j].expression.text + " vanished");
    }
  for (const GenericityReport& b : baseline.genericity) {
    auto it = std::find_if(a.genericity.begin(), a.genericity.end(), [&](const GenericityReport& g) { return g.joints == b.joints; });
    if (it == a.genericity.end()) {
      r.holds = false;
      r.reasons.push_back("genericity entry for " + joint_list(b) + " vanished");
    } else if (it->verdict != b.verdict) {
      r.holds = false;
      r.reasons.push_back("verdict of " + joint_list(b) + " changed from " + b.verdict + " to " + it->verdict);
    }
  }
  for (const GenericityReport& g : a.genericity)
    if (std::none_of(baseline.genericity.begin(), baseline.genericity.end(), [&](const GenericityReport& b) { return g.joints == b.joints; })) {
      r.holds = false;
      r.reasons.push_back("genericity entry for " + joint_list(g) + " appeared");
    }
  if (r.holds) r.reasons.push_back("same factors up to constants, multiplicities and verdicts as the baseline");
  return r;
}

}  // namespace singscope::cli
