#include "cli/requirements.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "singscope/manipulators/expression.hpp"
#include "singscope/manipulators/symbols.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/factor_matching.hpp"
#include "singscope/symbolic/trig_ring.hpp"

namespace singscope::cli {

const std::vector<std::string>& requirement_names() {
  static const std::vector<std::string> names{"generic", "not-degenerate", "agreement",
                                              "generic-within-limits"};
  return names;
}

namespace {

std::string joint_list(const reports::GenericityReport& g) {
  std::string s;
  for (const auto& j : g.joints) s += (s.empty() ? "" : ", ") + j;
  return std::string(to_string(g.part)) + " (" + s + ")";
}

std::string conditions_text(const std::vector<std::string>& c) {
  std::string s;
  for (const auto& x : c) s += (s.empty() ? "" : "; ") + x;
  return s;
}

std::string family_name(const reports::SingularSetReport& s, std::size_t i) {
  std::string eq;
  for (const auto& e : s.components[i].equations) eq += (eq.empty() ? "" : ", ") + e + " = 0";
  return "family F" + std::to_string(i + 1) + " (" + eq + ")";
}

/// A non-square arm inside its limits: it holds when no family of the singular set meets them
/// (each proved); a family inside them is non-generic there when it is thinner than Pai & Leu's
/// count, and otherwise undecided (the whole arm's entry is then not `generic`, which would
/// settle it: see judge()).
void judge_families_within_limits(const reports::SingularSetReport& s, RequirementResult& r) {
  if (!s.complete) {
    r.holds = false;
    r.reasons.push_back(
        "the singular set is incomplete (a work limit or a size bound stopped it), so families "
        "inside the limits may be missing");
  }
  std::size_t missing = 0;
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const reports::SingularComponentReport& c = s.components[i];
    if (c.within_limits == std::optional<bool>(false)) {
      ++missing;
      continue;
    }
    r.holds = false;
    if (!c.within_limits) {
      r.reasons.push_back(
          "not known whether " + family_name(s, i) + " meets the joint limits" +
          (c.limits_method.empty() ? std::string(" (not tested)") : ": " + c.limits_method));
      continue;
    }
    std::string at;
    for (const auto& [k, v] : c.limits_point) at += " " + k + " = " + v;
    if (c.codimension < c.expected_codimension)
      r.reasons.push_back(family_name(s, i) + " is non-generic (codimension " +
                          std::to_string(c.codimension) + ", below the expected " +
                          std::to_string(c.expected_codimension) +
                          ") and meets the joint limits (at" + at + ")");
    else
      r.reasons.push_back(family_name(s, i) + " meets the joint limits (at" + at +
                          "); its codimension is the expected one, but transversality along it is "
                          "not proven, so genericity there is undecided");
  }
  if (r.holds)
    r.reasons.push_back("no family of the singular set meets the joint limits (" +
                        std::to_string(missing) + " of " + std::to_string(s.components.size()) +
                        " proved to miss them)");
  else if (missing > 0)
    r.reasons.push_back(std::to_string(missing) + " of " + std::to_string(s.components.size()) +
                        " families are proved to miss the joint limits");
}

/// Why the report has no genericity entry: the arm is degenerate (det J, or every maximal minor,
/// identically zero), or a limit stopped the analysis before a verdict (the notes say where).
std::string no_genericity_reason(const reports::Analysis& a) {
  if (a.determinant.degenerate)
    return std::string(a.determinant.square ? "det J" : "every maximal minor of J") +
           " is identically zero for the task " + a.task_name +
           ": the arm is singular everywhere, so there is no genericity verdict (choose another "
           "task with --task, or fix the design)";
  if (!a.complete) {
    std::string why = "the analysis stopped at a limit before any genericity verdict";
    for (const auto& n : a.notes)
      if (n.find("limit") != std::string::npos) {
        why += " (" + n + ")";
        break;
      }
    return why + "; try a larger --timeout";
  }
  return "no part of the arm was tested for genericity (the report's notes say why)";
}

}  // namespace

RequirementResult judge(const std::string& requirement, const reports::Analysis& a) {
  RequirementResult r{requirement, true, {}};
  if (requirement == "generic") {
    if (a.genericity.empty()) {
      r.holds = false;
      r.reasons.push_back(no_genericity_reason(a));
    }
    for (const reports::GenericityReport& g : a.genericity) {
      if (g.verdict == VerdictKind::generic) {
        r.reasons.push_back(joint_list(g) + " is generic");
        continue;
      }
      r.holds = false;
      std::string why = joint_list(g) + " is " + std::string(to_string(g.verdict));
      if (g.verdict == VerdictKind::conditional)
        why += " (non-generic when " + conditions_text(g.conditions) + ")";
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
    r.reasons.push_back(
        r.holds ? "det J is not identically zero"
                : std::string(a.determinant.square ? "det J" : "every maximal minor of J") +
                      " is identically zero for the task " + a.task_name);
  } else if (requirement == "agreement") {
    if (a.parallel && a.parallel->numeric) {
      const reports::ParallelNumericReport& n = *a.parallel->numeric;
      // No near-singular sample: the samples tested no factor, so agreement is not established.
      r.holds = n.unexplained_near_singular == 0 && n.spurious_factors == 0 &&
                n.near_singular_inverse + n.near_singular_direct > 0;
      r.reasons.push_back(
          std::to_string(n.unexplained_near_singular) + " unexplained near-singular samples, " +
          std::to_string(n.spurious_factors) + " spurious factors in " + std::to_string(n.samples) +
          " actuator samples (" + std::to_string(n.requested) + " requested, " +
          std::to_string(n.assembled) + " assembled); near-singular Jq " +
          std::to_string(n.near_singular_inverse) + ", Jx " +
          std::to_string(n.near_singular_direct) +
          (n.near_singular_inverse + n.near_singular_direct == 0
               ? " (not tested: the samples tested no factor)"
               : ""));
    } else if (a.parallel) {
      r.holds = false;
      r.reasons.push_back(
          "no numeric verification was run (it needs every parameter to have a value)");
    } else if (!a.numeric) {
      r.holds = false;
      r.reasons.push_back(
          "no numeric verification was run (it needs every parameter to have a value; do not pass "
          "--no-numeric)");
    } else {
      r.holds = a.numeric->unexplained_near_singular == 0 && a.numeric->spurious_factors == 0 &&
                a.numeric->unconfirmed_factors == 0;
      r.reasons.push_back(std::to_string(a.numeric->unexplained_near_singular) +
                          " unexplained near-singular samples, " +
                          std::to_string(a.numeric->spurious_factors) + " spurious factors, " +
                          std::to_string(a.numeric->unconfirmed_factors) +
                          " factors whose real zeros were not confirmed in " +
                          std::to_string(a.numeric->samples) + " samples");
    }
  } else if (requirement == "generic-within-limits") {
    for (const reports::GenericityReport& g : a.genericity) {
      if (g.part == GenericityPart::whole_arm_codimension && g.verdict == VerdictKind::generic) {
        r.reasons.push_back(joint_list(g) + " is generic everywhere, so inside the limits too");
        continue;
      }
      if (g.part == GenericityPart::whole_arm_codimension && a.singular_set) {
        judge_families_within_limits(*a.singular_set, r);
        continue;
      }
      if (g.verdict == VerdictKind::non_generic && g.witness_inside_limits.value_or(true)) {
        r.holds = false;
        r.reasons.push_back(joint_list(g) +
                            " has a non-genericity witness inside the joint limits" +
                            (g.witness_inside_limits ? "" : " (or it could not be placed)"));
      } else if (g.verdict == VerdictKind::undecided || g.verdict == VerdictKind::conditional) {
        r.holds = false;
        r.reasons.push_back(joint_list(g) + " is " + std::string(to_string(g.verdict)));
      }
    }
  }
  return r;
}

namespace {

/// A report's factor expressions as ring elements of `chain`'s ring: `names` are the names the
/// texts may use, `subs` renames joint variables and puts in parameter values.
std::vector<GiNaC::ex> factors_in(const reports::Analysis& a, const std::vector<std::string>& names,
                                  const GiNaC::exmap& subs, symbolic::TrigRing& ring,
                                  std::vector<std::string>& problems, const std::string& whose) {
  std::vector<GiNaC::ex> out;
  for (const reports::FactorReport& f : a.determinant.factors) {
    try {
      out.push_back(
          ring.from_functions(manipulators::parse_expression(f.expression.text, names).subs(subs)));
    } catch (const std::exception& e) {
      problems.push_back("cannot read factor '" + f.expression.text + "' of " + whose + ": " +
                         e.what());
      out.push_back(0);
    }
  }
  return out;
}

std::string listed(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

/// A parameter's value as text for a message; "no value" when it is symbolic.
std::string value_text(const std::optional<std::string>& v) { return v ? *v : "no value"; }

/// Parameters of the same name whose values differ exactly (or that have a value on one side
/// only), as "d4 changed from 0.4318 to 0".
std::vector<std::string> changed_values(const manipulators::Chain& chain,
                                        const reports::Analysis& baseline) {
  std::vector<std::string> out;
  for (const manipulators::Parameter& p : chain.parameters) {
    const auto b =
        std::find_if(baseline.manipulator.parameters.begin(), baseline.manipulator.parameters.end(),
                     [&](const reports::ParameterReport& q) { return q.name == p.name; });
    if (b == baseline.manipulator.parameters.end()) continue;
    const std::optional<std::string> ours =
        p.value ? std::optional<std::string>(symbolic::to_text(*p.value)) : std::nullopt;
    bool same = ours.has_value() == b->value.has_value();
    if (same && ours) {
      try {
        same = symbolic::same_value(*p.value, manipulators::parse_expression(*b->value, {}));
      } catch (const std::exception&) {
        same = *ours == *b->value;
      }
    }
    if (!same)
      out.push_back("parameter " + p.name + " changed from " + value_text(b->value) + " to " +
                    value_text(ours));
  }
  return out;
}

/// Factors present on one side only once each side's parameter values are substituted.
std::vector<std::string> design_factor_changes(const std::vector<GiNaC::ex>& mine,
                                               const std::vector<GiNaC::ex>& theirs) {
  std::vector<std::string> out;
  const symbolic::FactorMatching m = symbolic::match_factors(mine, theirs);
  for (std::size_t i = 0; i < mine.size(); ++i)
    if (!m.partner[i])
      out.push_back("with the parameter values, factor " + symbolic::to_text(mine[i]) +
                    " appeared");
  for (std::size_t j = 0; j < theirs.size(); ++j)
    if (!m.matched[j])
      out.push_back("with the parameter values, factor " + symbolic::to_text(theirs[j]) +
                    " vanished");
  return out;
}

}  // namespace

RequirementResult compare_with_baseline(const reports::Analysis& a,
                                        const manipulators::Chain& chain,
                                        const reports::Analysis& baseline) {
  RequirementResult r{"baseline", true, {}};
  symbolic::TrigRing ring(chain);
  std::vector<std::string> problems, notes;
  // Joint variables: the baseline's, by position, when the two arms name them differently.
  std::vector<std::string> variables, names;
  for (const manipulators::Joint& j : chain.joints) variables.push_back(j.variable);
  const std::vector<std::string>& theirs_vars = baseline.manipulator.variables;
  GiNaC::exmap subs_mine, subs_theirs;
  std::map<std::string, std::string> renamed;  // baseline variable -> ours
  if (theirs_vars != variables && theirs_vars.size() == variables.size()) {
    std::vector<std::string> pairs;
    for (std::size_t i = 0; i < variables.size(); ++i) {
      renamed[theirs_vars[i]] = variables[i];
      if (theirs_vars[i] != variables[i]) pairs.push_back(theirs_vars[i] + " as " + variables[i]);
      subs_theirs[manipulators::symbol_named(theirs_vars[i])] =
          manipulators::symbol_named(variables[i]);
    }
    notes.push_back("the baseline's joint variables were matched by position (" + listed(pairs) +
                    ")");
  }
  // Parameters: the same names on both sides, or else every one replaced by its value (a URDF
  // report has numbers where the DH report of the same arm has a2, d4, ...).
  std::vector<std::string> ours_params, theirs_params;
  for (const manipulators::Parameter& p : chain.parameters) ours_params.push_back(p.name);
  for (const reports::ParameterReport& p : baseline.manipulator.parameters)
    theirs_params.push_back(p.name);
  if (std::set<std::string>(ours_params.begin(), ours_params.end()) !=
      std::set<std::string>(theirs_params.begin(), theirs_params.end())) {
    std::vector<std::string> missing;
    for (const manipulators::Parameter& p : chain.parameters) {
      if (p.value)
        subs_mine[manipulators::symbol_named(p.name)] = *p.value;
      else
        missing.push_back(p.name + " (this arm)");
    }
    for (const reports::ParameterReport& p : baseline.manipulator.parameters) {
      try {
        if (!p.value) throw std::invalid_argument("no value");
        subs_theirs[manipulators::symbol_named(p.name)] =
            manipulators::parse_expression(*p.value, {});
      } catch (const std::exception&) {
        missing.push_back(p.name + " (the baseline)");
      }
    }
    if (!missing.empty())
      problems.push_back(
          "the arm and the baseline name different parameters (" + listed(ours_params) +
          " against " + listed(theirs_params) + "), and " + listed(missing) +
          " have no value to compare by; compare against a report of the same parametrisation");
    else
      notes.push_back(
          "compared with every parameter replaced by its value, since the arm and the baseline "
          "name different "
          "parameters (" +
          listed(ours_params) + " against " + listed(theirs_params) + ")");
  }
  const bool same_names = std::set<std::string>(ours_params.begin(), ours_params.end()) ==
                          std::set<std::string>(theirs_params.begin(), theirs_params.end());
  const std::vector<std::string> value_changes =
      same_names ? changed_values(chain, baseline) : std::vector<std::string>{};
  names = variables;
  names.insert(names.end(), ours_params.begin(), ours_params.end());
  std::vector<std::string> their_names = names;
  their_names.insert(their_names.end(), theirs_vars.begin(), theirs_vars.end());
  their_names.insert(their_names.end(), theirs_params.begin(), theirs_params.end());
  const auto mine = factors_in(a, names, subs_mine, ring, problems, "this arm");
  const auto theirs =
      factors_in(baseline, their_names, subs_theirs, ring, problems, "the baseline");
  for (const auto& p : problems) r.reasons.push_back(p);
  if (!problems.empty()) r.holds = false;
  if (a.task_rows != baseline.task_rows) {
    r.holds = false;
    r.reasons.push_back("task rows changed");
  }
  if (a.determinant.degenerate != baseline.determinant.degenerate) {
    r.holds = false;
    r.reasons.push_back(a.determinant.degenerate ? "det J became identically zero"
                                                 : "det J is no longer identically zero");
  }
  const symbolic::FactorMatching matching = symbolic::match_factors(mine, theirs);
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const reports::FactorReport& f = a.determinant.factors[i];
    if (!matching.partner[i]) {
      r.holds = false;
      r.reasons.push_back("factor " + f.expression.text + " appeared");
      continue;
    }
    const reports::FactorReport& b = baseline.determinant.factors[*matching.partner[i]];
    if (f.multiplicity != b.multiplicity) {
      r.holds = false;
      r.reasons.push_back("factor " + f.expression.text + " changed multiplicity from " +
                          std::to_string(b.multiplicity) + " to " + std::to_string(f.multiplicity));
    }
  }
  for (std::size_t j = 0; j < theirs.size(); ++j)
    if (!matching.matched[j]) {
      r.holds = false;
      r.reasons.push_back("factor " + baseline.determinant.factors[j].expression.text +
                          " vanished");
    }
  // The design: the same names must carry the same values, and the factors with the values in.
  if (!value_changes.empty()) {
    r.holds = false;
    r.reasons.insert(r.reasons.end(), value_changes.begin(), value_changes.end());
    GiNaC::exmap values_mine = subs_mine, values_theirs = subs_theirs;
    bool all_values = true;
    for (const manipulators::Parameter& p : chain.parameters) {
      if (p.value)
        values_mine[manipulators::symbol_named(p.name)] = *p.value;
      else
        all_values = false;
    }
    for (const reports::ParameterReport& p : baseline.manipulator.parameters) {
      try {
        if (!p.value) throw std::invalid_argument("no value");
        values_theirs[manipulators::symbol_named(p.name)] =
            manipulators::parse_expression(*p.value, {});
      } catch (const std::exception&) {
        all_values = false;
      }
    }
    if (all_values) {
      std::vector<std::string> ignored;
      const auto changes = design_factor_changes(
          factors_in(a, names, values_mine, ring, ignored, "this arm"),
          factors_in(baseline, their_names, values_theirs, ring, ignored, "the baseline"));
      r.reasons.insert(r.reasons.end(), changes.begin(), changes.end());
    }
  }
  auto ours = [&](std::vector<std::string> joints) {
    for (std::string& j : joints)
      if (auto it = renamed.find(j); it != renamed.end()) j = it->second;
    return joints;
  };
  const bool factors_differ =
      std::any_of(r.reasons.begin(), r.reasons.end(),
                  [](const std::string& x) { return x.rfind("factor ", 0) == 0; });
  if (factors_differ && a.manipulator.origins.empty() != baseline.manipulator.origins.empty())
    r.reasons.push_back(
        "one of the two is a URDF chain: where its joint zeros differ from the DH table's, its "
        "factors are "
        "the DH ones after the joint-offset map of its equivalent DH table (in its report)");
  for (const reports::GenericityReport& b : baseline.genericity) {
    auto it = std::find_if(
        a.genericity.begin(), a.genericity.end(),
        [&](const reports::GenericityReport& g) { return g.joints == ours(b.joints); });
    if (it == a.genericity.end()) {
      r.holds = false;
      r.reasons.push_back("genericity entry for " + joint_list(b) + " vanished");
    } else if (it->verdict != b.verdict) {
      r.holds = false;
      r.reasons.push_back("verdict of " + joint_list(b) + " changed from " +
                          std::string(to_string(b.verdict)) + " to " +
                          std::string(to_string(it->verdict)));
    }
  }
  for (const reports::GenericityReport& g : a.genericity)
    if (std::none_of(
            baseline.genericity.begin(), baseline.genericity.end(),
            [&](const reports::GenericityReport& b) { return g.joints == ours(b.joints); })) {
      r.holds = false;
      r.reasons.push_back("genericity entry for " + joint_list(g) + " appeared");
    }
  if (r.holds)
    r.reasons.push_back(
        "same factors up to constants, multiplicities and verdicts as the baseline");
  r.reasons.insert(r.reasons.end(), notes.begin(), notes.end());
  return r;
}

}  // namespace singscope::cli
