// The terminal report: compact plain UTF-8 text with aligned columns, in the order of the issue
// (arm, determinant, genericity, numeric verification, how it was computed).
#include <fmt/format.h>

#include "singscope/reports/detail/text_util.hpp"
#include "singscope/reports/render.hpp"

namespace singscope::reports {

namespace {

using detail::format_number;
using detail::join;

std::string limits_text(const JointReport& joint) { return "[" + joint.lo + ", " + joint.hi + "]"; }

void arm_section(std::string& out, const Analysis& a) {
  const auto& m = a.manipulator;
  out += "Arm\n";
  if (!m.description.empty()) out += "  " + m.description + "\n";
  if (!m.source.empty()) out += "  source: " + m.source + "\n";
  out += fmt::format(
      "  {} joints, {}, task {} ({})\n", m.variables.size(),
      m.origins.empty() ? m.convention + " DH convention" : std::string("URDF origins and axes"),
      a.task_name.empty() ? join(a.task_rows, " ") : a.task_name, join(a.task_rows, " "));
  if (!m.joints.empty()) {
    std::vector<std::vector<std::string>> rows{
        {"joint", "type", "a", "alpha", "d", "theta", "limits"}};
    for (const auto& j : m.joints)
      rows.push_back(
          {j.variable, j.type, j.a.text, j.alpha.text, j.d.text, j.theta.text, limits_text(j)});
    if (m.tool)
      rows.push_back(
          {"tool", "", m.tool->a.text, m.tool->alpha.text, m.tool->d.text, m.tool->theta.text, ""});
    out += detail::aligned_table(rows, "  ");
  }
  if (!m.origins.empty()) {
    out +=
        "  joints as URDF origins and axes: A = Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll) Motion(q "
        "about / along axis)\n";
    std::vector<std::vector<std::string>> rows{
        {"joint", "URDF name", "type", "xyz", "rpy", "axis", "limits"}};
    for (const auto& o : m.origins)
      rows.push_back({o.variable.empty() ? "tool" : o.variable,
                      o.name + (o.folded ? " (+" + std::to_string(o.folded) + " fixed)" : ""),
                      o.type, join(o.xyz, " "), join(o.rpy, " "), join(o.axis, " "),
                      o.lo.empty() ? "" : "[" + o.lo + ", " + o.hi + "]"});
    out += detail::aligned_table(rows, "  ");
  }
  for (const auto& e : m.equivalent_dh) {
    if (!e.why_not.empty()) {
      out += "  equivalent DH table, " + e.convention + " convention: none, " + e.why_not + "\n";
      continue;
    }
    out += "  equivalent DH table, " + e.convention +
           " convention (the theta / d entries are the joint zero offsets):\n";
    std::vector<std::vector<std::string>> rows{
        {"joint", "type", "a", "alpha", "d", "theta", "limits"}};
    for (const auto& j : e.joints)
      rows.push_back(
          {j.variable, j.type, j.a.text, j.alpha.text, j.d.text, j.theta.text, limits_text(j)});
    if (e.tool)
      rows.push_back(
          {"tool", "", e.tool->a.text, e.tool->alpha.text, e.tool->d.text, e.tool->theta.text, ""});
    out += detail::aligned_table(rows, "    ");
    std::vector<std::string> map;
    for (std::size_t i = 0; i < e.map.size(); ++i) map.push_back(detail::joint_map_text(e, i));
    out += "    joint-offset map: " + join(map, ", ") + "\n";
    std::vector<std::string> named;
    for (const auto& p : e.parameters) named.push_back(p.name + " = " + p.value.value_or("?"));
    if (!named.empty()) out += "    named lengths: " + join(named, ", ") + "\n";
    if (!e.tip_rotation.empty()) out += "    not held: " + e.tip_rotation + "\n";
    if (!e.notes.empty()) out += "    frames: " + join(e.notes, "; ") + "\n";
    if (!e.check.empty()) out += "    checked: " + e.check + "\n";
  }
  for (const auto& s : m.assumptions) out += "  assumed: " + s + "\n";
  if (!m.parameters.empty()) {
    std::vector<std::string> given, symbolic;
    for (const auto& p : m.parameters) {
      if (p.value)
        given.push_back(p.name + " = " + *p.value);
      else
        symbolic.push_back(p.name);
    }
    if (!given.empty()) out += "  parameters: " + join(given, ", ") + "\n";
    if (!symbolic.empty())
      out += "  symbolic parameters (no value): " + join(symbolic, ", ") + "\n";
  }
}

void determinant_section(std::string& out, const Analysis& a) {
  const auto& d = a.determinant;
  out += "\nSingularities\n";
  if (d.degenerate) out += "  !! det J is identically zero: the arm is singular everywhere.\n";
  const std::string det = d.square ? "det J" : "gcd of the maximal minors of J";
  out += "  " + det + " = " + detail::factored_text(d) + "\n";
  if (!d.field.empty())
    out += "    over the number field " + d.field + " of the design's constants (exact)\n";
  if (!detail::expression_is_factored_form(d)) out += "    expanded: " + d.expression->text + "\n";
  if (!d.degenerate_if.empty())
    out += "  degenerate (det J = 0 everywhere) if: " + join(d.degenerate_if, "; ") + "\n";
  std::vector<std::vector<std::string>> rows{{"", "factor", "class", "joints", "mult."}};
  for (std::size_t i = 0; i < d.factors.size(); ++i) {
    const auto& f = d.factors[i];
    rows.push_back({detail::factor_label(i), f.expression.text, detail::factor_class_text(f),
                    join(f.variables, " "), std::to_string(f.multiplicity)});
  }
  if (!d.factors.empty()) out += detail::aligned_table(rows, "  ");
  for (std::size_t i = 0; i < d.factors.size(); ++i) {
    const auto& f = d.factors[i];
    if (f.meaning.empty() && f.evidence.empty() && f.components.empty() && !f.direction) continue;
    out += "  " + detail::factor_label(i) + ": " +
           (f.meaning.empty() ? f.expression.text : f.meaning) + "\n";
    if (!f.evidence.empty()) out += "      evidence: " + f.evidence + "\n";
    if (!f.components.empty()) out += "      components: " + join(f.components, "; ") + "\n";
    if (f.direction) {
      const auto& r = *f.direction;
      std::vector<std::string> q;
      for (const auto& [name, value] : detail::ordered_entries(
               r.configuration, a.manipulator.variables,
               [](double v, bool tex) { return detail::format_angle(v, tex); }, false))
        q.push_back(name + "=" + value);
      out += "      at " + join(q, " ") + ": sigma_min/sigma_max = " + format_number(r.sigma_min) +
             "\n";
      if (!r.degenerate_direction.empty())
        out += "      degenerate direction (" + join(a.task_rows, " ") +
               ") = " + detail::format_vector(r.degenerate_direction) + "\n";
      if (!r.self_motion.empty())
        out += "      self-motion (" + join(a.manipulator.variables, " ") +
               ") = " + detail::format_vector(r.self_motion) + "\n";
      if (!r.description.empty()) out += "      " + r.description + "\n";
    }
  }
  if (!d.loose_components.empty())
    out += "  further components: " + join(d.loose_components, "; ") + "\n";
}

void parallel_section(std::string& out, const Analysis& a) {
  if (!a.parallel) return;
  const ParallelReport& p = *a.parallel;
  out += "Parallel mechanism (platform " + p.platform + ": " + join(p.x_variables, " ") +
         "; actuated " + join(p.q_variables, " ") +
         ")\n  loop constraints f = 0, Jx xdot = Jq qdot with Jx = df/dx, Jq = -df/dq:\n";
  for (std::size_t i = 0; i < p.constraints.size(); ++i)
    out += "    f" + std::to_string(i + 1) + " = " + p.constraints[i].text + "\n";
  auto det = [&](const char* what, const ConstraintDeterminantReport& d) {
    out += std::string("  ") + what + ": constant " + d.constant.text + "\n";
    for (const auto& f : d.factors) {
      out += "    " + f.expression.text +
             (f.multiplicity > 1 ? "  ^" + std::to_string(f.multiplicity) : "") + "  [" +
             std::string(to_string(f.klass)) + "]\n";
      out += "      " + f.meaning + "\n";
    }
  };
  det("det Jq (inverse-kinematics singularities)", p.inverse);
  det("det Jx (direct-kinematics singularities)", p.direct);
  if (p.numeric) {
    const ParallelNumericReport& n = *p.numeric;
    out += "  numeric: " + std::to_string(n.samples) + " actuator samples (seed " +
           std::to_string(n.seed) + "), " + std::to_string(n.assembled) +
           " closed the loop; near-singular (sigma_min/sigma_max < " + format_number(n.threshold) +
           "): Jq " + std::to_string(n.near_singular_inverse) + ", Jx " +
           std::to_string(n.near_singular_direct) + "\n";
    if (n.unexplained_near_singular || n.spurious_factors)
      out += "  !! DISAGREEMENT: " + std::to_string(n.unexplained_near_singular) +
             " unexplained near-singular samples, " + std::to_string(n.spurious_factors) +
             " spurious factors\n";
    else if (n.near_singular_inverse + n.near_singular_direct == 0)
      out +=
          "  agreement not tested: no near-singular sample was found; every factor projected onto "
          "is a rank drop\n";
    else
      out +=
          "  agreement: every near-singular sample lies on a factor of its kind, every factor is a "
          "rank drop\n";
  }
  out += "\n";
}

void genericity_section(std::string& out, const Analysis& a) {
  if (a.genericity.empty()) return;
  out += "\nGenericity (Pai & Leu)\n";
  for (const auto& g : a.genericity) {
    out += fmt::format("  {} ({}; task {}): {}\n", to_string(g.part), join(g.joints, " "), g.task,
                       detail::verdict_phrase(g.verdict));
    if (!g.conditions.empty()) out += "      non-generic if: " + join(g.conditions, "; ") + "\n";
    if (const auto d = detail::degenerate_if_shown(g); !d.empty())
      out += "      assuming not: " + join(d, "; ") + " (degenerate)\n";
    if (!g.certificate.empty()) out += "      certificate: " + g.certificate + "\n";
    if (!g.witness.empty()) {
      std::vector<std::string> w;
      for (const auto& [name, value] : detail::ordered_entries(g.witness, a.manipulator.variables))
        w.push_back(name + " = " + value);
      std::string extra;
      if (g.witness_rank)
        extra += ", rank " + std::to_string(*g.witness_rank);
      else if (g.witness_rank_bounds)
        extra += ", rank between " + std::to_string(g.witness_rank_bounds->first) + " and " +
                 std::to_string(g.witness_rank_bounds->second);
      if (g.witness_inside_limits)
        extra +=
            *g.witness_inside_limits ? ", inside the joint limits" : ", outside the joint limits";
      out += "      witness: " + join(w, ", ") + extra + "\n";
    }
    out += "      " + detail::genericity_explanation(g) + "\n";
    if (!g.strata.empty()) {
      std::vector<std::vector<std::string>> rows{{"rank", "codim", "dim", "found"}};
      for (const auto& s : g.strata) {
        rows.push_back({std::to_string(s.rank), std::to_string(s.codimension),
                        s.must_be_empty ? std::to_string(s.dimension) + " (must be empty)"
                                        : std::to_string(s.dimension),
                        s.witness_here ? detail::stratum_found(s) : "-"});
      }
      out += detail::aligned_table(rows, "      ");
    }
  }
}

void singular_set_section(std::string& out, const Analysis& a) {
  if (!a.singular_set) return;
  const SingularSetReport& s = *a.singular_set;
  out += "\nSingular set\n  " + detail::singular_set_summary(s) + "\n";
  std::vector<std::vector<std::string>> rows{
      {"", "dim", "codim", "expected", "rank", "real", "in limits", "class"}};
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const auto& c = s.components[i];
    rows.push_back({"F" + std::to_string(i + 1), std::to_string(c.dimension),
                    std::to_string(c.codimension), detail::component_expected_text(c),
                    detail::component_rank_text(c), detail::component_real_text(c),
                    detail::component_limits_text(c), detail::component_class_text(c)});
  }
  out += detail::aligned_table(rows, "  ");
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const auto& c = s.components[i];
    out += "  F" + std::to_string(i + 1) + ": " + join(c.equations, " = 0, ") + " = 0\n      " +
           c.meaning + "\n";
    if (!c.evidence.empty()) out += "      evidence: " + c.evidence + "\n";
    const std::string w = detail::component_witness_text(c, a.manipulator.variables);
    if (!w.empty())
      out += "      witness" + std::string(c.witness_exact ? " (exact)" : "") + ": " + w + "\n";
    const std::string l = detail::component_limits_sentence(c, a.manipulator.variables);
    if (!l.empty()) out += "      " + l + "\n";
    out += "      " + detail::component_irreducible_sentence(c) + "\n";
  }
  if (!s.method.empty()) out += "  method: " + s.method + "\n";
}

void numeric_section(std::string& out, const Analysis& a, const RenderOptions& options) {
  if (!a.numeric) return;
  const auto& n = *a.numeric;
  out += "\nNumeric verification\n";
  out += fmt::format(
      "  {} samples, seed {}; near-singular: sigma_min/sigma_max < {}, near a factor: distance < "
      "{}\n",
      n.samples, n.seed, format_number(n.near_singular_threshold),
      format_number(n.distance_tolerance));
  out += fmt::format("  smallest sigma_min/sigma_max {}; {} near-singular samples\n",
                     format_number(n.min_sigma), n.near_singular);
  if (detail::numeric_disagrees(n)) {
    out += fmt::format(
        "  !! DISAGREEMENT: {} unexplained near-singular samples, {} spurious factors, {} "
        "unconfirmed factors\n",
        n.unexplained_near_singular, n.spurious_factors, n.unconfirmed_factors);
  } else {
    out +=
        "  agreement: every near-singular sample lies on a factor's zero set, every factor is a "
        "rank drop\n";
  }
  for (const auto& note : n.notes) out += "  !! " + note + "\n";
  out += fmt::format("  manipulability mean {} max {}; smallest condition number {}\n",
                     format_number(n.manipulability_mean), format_number(n.manipulability_max),
                     format_number(n.condition_min));
  if (!n.sigma_histogram.empty()) {
    const long long peak = detail::histogram_peak(n);
    std::vector<std::vector<std::string>> rows;
    for (const auto& b : n.sigma_histogram) {
      const auto bar = static_cast<std::size_t>((b.count * 40 + peak - 1) / peak);
      rows.push_back({"[" + format_number(b.lo, 2) + ", " + format_number(b.hi, 2) + ")",
                      std::to_string(b.count), std::string(bar, '#')});
    }
    out += "  sigma_min/sigma_max histogram:\n" + detail::aligned_table(rows, "    ");
  }
  if (options.timings)
    out += fmt::format("  {} threads, {} s\n", n.threads, format_number(n.seconds));
}

void thresholds_section(std::string& out, const Analysis& a) {
  if (!a.thresholds) return;
  const ThresholdsReport& t = *a.thresholds;
  out +=
      "\nCondition-number thresholds (sigma_max/sigma_min of J at a distance from each "
      "singularity)\n";
  std::vector<std::vector<std::string>> rows{{"", "distance", "points", "min", "median", "max"}};
  for (std::size_t i = 0; i < t.functions.size(); ++i) {
    const auto& f = t.functions[i];
    const std::string label = detail::factor_label(i) + " = " + f.factor;
    if (f.zero_points == 0) {
      rows.push_back(
          {label, "no real point of the zero set found in the joint limits", "", "", "", ""});
      continue;
    }
    for (std::size_t k = 0; k < f.rows.size(); ++k) {
      const auto& r = f.rows[k];
      const bool none = r.points == 0;
      rows.push_back({k == 0 ? label : "", format_number(r.degrees) + " deg",
                      std::to_string(r.points), none ? "-" : format_number(r.min, 3),
                      none ? "-" : format_number(r.median, 3),
                      none ? "-" : format_number(r.max, 3)});
    }
  }
  if (t.functions.empty()) {
    out += "  " + std::string(detail::thresholds_empty) + "\n";
    return;
  }
  out += detail::aligned_table(rows, "  ");
  out += "  " + detail::thresholds_usage(t) + "\n";
}

void method_section(std::string& out, const Analysis& a, const RenderOptions& options) {
  const auto& d = a.determinant;
  out += "\nHow it was computed\n";
  out += fmt::format("  det J in frame {}, about {}", d.frame,
                     d.reference_point.empty() ? "the last frame's origin" : d.reference_point);
  out += d.method.empty() ? "\n" : ": " + d.method + "\n";
  for (const auto& g : a.genericity) {
    if (!g.method.empty())
      out += "  genericity of " + std::string(to_string(g.part)) + ": " + g.method + "\n";
  }
  if (a.thresholds) out += "  condition-number thresholds: " + a.thresholds->method + "\n";
  if (a.complete) {
    for (const auto& note : a.notes) out += "  note: " + note + "\n";
  }
  if (options.timings) out += "  " + detail::timings_sentence(a.timings) + "\n";
  if (!a.version.empty()) out += "  singscope " + a.version + ", report schema " + a.schema + "\n";
}

}  // namespace

std::string render_text(const Analysis& a, const RenderOptions& options) {
  std::string out = "singscope report: " + a.manipulator.name + "\n";
  if (!a.complete) {
    out += "!! PARTIAL ANALYSIS: a limit stopped part of it; what is missing:\n";
    for (const auto& note : a.notes) out += "!!   " + note + "\n";
  }
  out += "\n";
  arm_section(out, a);
  determinant_section(out, a);
  parallel_section(out, a);
  singular_set_section(out, a);
  genericity_section(out, a);
  numeric_section(out, a, options);
  thresholds_section(out, a);
  if (!options.picture_stem.empty()) {
    for (const auto& p : a.pictures)
      out += "\npicture: " + picture_file_name(options.picture_stem, p);
    for (const auto& p : a.family_pictures)
      out += "\npicture: " + picture_file_name(options.picture_stem, p) + "\n  " +
             detail::family_picture_caption(a, p);
    if (!a.pictures.empty() || !a.family_pictures.empty()) out += "\n";
  }
  method_section(out, a, options);
  return out;
}

}  // namespace singscope::reports
