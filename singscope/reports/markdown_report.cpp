// The GitHub-flavoured Markdown report: tables, math in $...$, pictures referenced beside it.
#include <fmt/format.h>

#include <algorithm>

#include "singscope/reports/detail/text_util.hpp"
#include "singscope/reports/render.hpp"

namespace singscope::reports {

namespace {

using detail::format_number;
using detail::join;

/// Text safe inside a table cell (GFM splits cells at unescaped '|').
std::string cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

/// Free text (meanings, methods, notes) with the characters that Markdown would read as markup
/// (emphasis, HTML tags, links, math, code) backslash-escaped.
std::string prose(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\\' || c == '*' || c == '_' || c == '<' || c == '>' || c == '[' || c == ']' ||
        c == '$' || c == '`')
      out += '\\';
    out += c;
  }
  return out;
}

/// A code span; backticks inside it are replaced by quotes, since a span cannot contain its fence.
std::string code(std::string_view text) {
  if (text.empty()) return {};
  std::string body(text);
  std::replace(body.begin(), body.end(), '`', '\'');
  return "`" + body + "`";
}

/// An expression as inline math from its LaTeX form, or as code when it has none.
std::string math(const ExprText& e) { return e.tex.empty() ? code(e.text) : "$" + e.tex + "$"; }

std::vector<std::string> codes(const std::vector<std::string>& items) {
  std::vector<std::string> out;
  for (const auto& item : items) out.push_back(code(item));
  return out;
}

std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const auto& c : cells) out += " " + cell(c) + " |";
  return out + "\n";
}

std::string rule(std::size_t columns) {
  std::string out = "|";
  for (std::size_t i = 0; i < columns; ++i) out += " --- |";
  return out + "\n";
}

void arm_section(std::string& out, const Analysis& a) {
  const auto& m = a.manipulator;
  out += "## The arm\n\n";
  if (!m.description.empty()) out += prose(m.description) + "\n\n";
  out += fmt::format("{} joints, {}; task `{}` (rows {}).", m.variables.size(),
                     m.origins.empty() ? m.convention + " Denavit–Hartenberg convention"
                                       : std::string("URDF origins and axes"),
                     a.task_name.empty() ? join(a.task_rows, " ") : a.task_name,
                     join(a.task_rows, ", "));
  if (!m.source.empty()) out += " Source: " + prose(m.source) + ".";
  out += "\n\n";
  if (!m.joints.empty()) {
    out += row({"joint", "type", "$a$", "$\\alpha$", "$d$", "$\\theta$", "limits"}) + rule(7);
    for (const auto& j : m.joints) {
      out += row({code(j.variable), j.type, math(j.a), math(j.alpha), math(j.d), math(j.theta),
                  code("[" + j.lo + ", " + j.hi + "]")});
    }
    if (m.tool)
      out += row({"tool", "", math(m.tool->a), math(m.tool->alpha), math(m.tool->d),
                  math(m.tool->theta), ""});
    out += "\n";
  }
  if (!m.origins.empty()) {
    out +=
        "Joints as URDF origins and axes: $A_i = "
        "\\mathrm{Trans}(xyz)\\,R_z(\\mathrm{yaw})R_y(\\mathrm{pitch})R_x(\\mathrm{roll})\\,"
        "\\mathrm{Motion}(q_i)$ (rotation about, or translation along, the axis).\n\n";
    out += row({"joint", "URDF name", "type", "xyz", "rpy", "axis", "limits"}) + rule(7);
    for (const auto& o : m.origins)
      out += row({o.variable.empty() ? "tool" : code(o.variable),
                  code(o.name) + (o.folded ? " (+" + std::to_string(o.folded) + " fixed)" : ""),
                  o.type, code(join(o.xyz, " ")), code(join(o.rpy, " ")),
                  o.axis.empty() ? "" : code(join(o.axis, " ")),
                  o.lo.empty() ? "" : code("[" + o.lo + ", " + o.hi + "]")});
    out += "\n";
  }
  for (const auto& e : m.equivalent_dh) {
    if (!e.why_not.empty()) {
      out += "Equivalent DH table, " + e.convention + " convention: none; " + prose(e.why_not) +
             ".\n\n";
      continue;
    }
    out += "Equivalent DH table, " + e.convention +
           " convention (the $\\theta$ / $d$ entries are the joint zero offsets):\n\n";
    out += row({"joint", "type", "$a$", "$\\alpha$", "$d$", "$\\theta$", "limits"}) + rule(7);
    for (const auto& j : e.joints)
      out += row({code(j.variable), j.type, math(j.a), math(j.alpha), math(j.d), math(j.theta),
                  code("[" + j.lo + ", " + j.hi + "]")});
    if (e.tool)
      out += row({"tool", "", math(e.tool->a), math(e.tool->alpha), math(e.tool->d),
                  math(e.tool->theta), ""});
    std::vector<std::string> map;
    for (std::size_t i = 0; i < e.map.size(); ++i)
      map.push_back("$" + detail::joint_map_text(e, i, true) + "$");
    out += "\n- Joint-offset map: " + join(map, ", ") + "\n";
    for (const auto& p : e.parameters)
      out += "- " + code(p.name) + " = " + code(p.value.value_or("?")) +
             " (a length that is not rational, named)\n";
    if (!e.tip_rotation.empty()) out += "- Not held: " + prose(e.tip_rotation) + "\n";
    if (!e.notes.empty()) out += "- Frames: " + prose(join(e.notes, "; ")) + "\n";
    if (!e.check.empty()) out += "- Checked: " + prose(e.check) + "\n";
    out += "\n";
  }
  if (!m.assumptions.empty()) {
    out += "Assumed while reading the input:\n\n";
    for (const auto& s : m.assumptions) out += "- " + prose(s) + "\n";
    out += "\n";
  }
  if (!m.parameters.empty()) {
    out += row({"parameter", "value"}) + rule(2);
    for (const auto& p : m.parameters)
      out += row({code(p.name), p.value ? code(*p.value) : "symbolic (no value)"});
    out += "\n";
  }
}

const SlicePicture* picture_of(const Analysis& a, std::size_t factor) {
  for (const auto& p : a.pictures) {
    if (p.factor >= 0 && static_cast<std::size_t>(p.factor) == factor) return &p;
  }
  return nullptr;
}

void determinant_section(std::string& out, const Analysis& a, const RenderOptions& options) {
  const auto& d = a.determinant;
  out += "## Singularities\n\n";
  if (d.degenerate)
    out += "> **Degenerate:** det J vanishes identically — the arm is singular everywhere.\n\n";
  out += d.square ? "The determinant of the Jacobian, factored into singularity functions:\n\n"
                  : "The Jacobian is not square; the common factor of its maximal minors (the "
                    "codimension-one "
                    "part of the singular set):\n\n";
  out += "$$" + std::string(d.square ? "\\det J = " : "") + detail::factored_tex(d) + "$$\n\n";
  if (!d.field.empty())
    out += "Exact over the number field " + code(d.field) + " of the design's constants.\n\n";
  if (!detail::expression_is_factored_form(d))
    out += "Expanded: " + code(d.expression->text) + "\n\n";
  if (!d.degenerate_if.empty()) {
    out += "The arm is degenerate (det J ≡ 0) if " + join(codes(d.degenerate_if), " or ") +
           "; that is assumed away below.\n\n";
  }
  if (!d.factors.empty()) {
    out += row({"", "singularity function", "class", "joints", "multiplicity"}) + rule(5);
    for (std::size_t i = 0; i < d.factors.size(); ++i) {
      const auto& f = d.factors[i];
      std::vector<std::string> joints;
      for (const auto& v : f.variables) joints.push_back(code(v));
      out += row({detail::factor_label(i), math(f.expression), prose(detail::factor_class_text(f)),
                  join(joints, ", "), std::to_string(f.multiplicity)});
    }
    out += "\n";
  }
  for (std::size_t i = 0; i < d.factors.size(); ++i) {
    const auto& f = d.factors[i];
    out += fmt::format("### {}: {} {} ({})\n\n", detail::factor_label(i), math(f.expression),
                       f.real == false ? "≠ 0" : "= 0", prose(detail::factor_class_text(f)));
    if (!f.meaning.empty()) out += prose(f.meaning) + "\n\n";
    out += "- expression: " + code(f.expression.text) + "\n";
    if (!f.evidence.empty()) out += "- evidence: " + prose(f.evidence) + "\n";
    if (!f.components.empty()) {
      const auto c = codes(f.components);
      out += "- irreducible components: " + join(c, ", ") + "\n";
    }
    if (f.direction) {
      const auto& r = *f.direction;
      std::vector<std::string> q;
      for (const auto& [name, value] : detail::ordered_entries(
               r.configuration, a.manipulator.variables,
               [](double v, bool tex) { return detail::format_angle(v, tex); }, true))
        q.push_back(name + " = " + value);
      out += "- at " + code(join(q, ", ")) +
             ": $\\sigma_{\\min}/\\sigma_{\\max}$ = " + format_number(r.sigma_min) + "\n";
      if (!r.degenerate_direction.empty())
        out += "- degenerate direction (" + join(a.task_rows, ", ") +
               "): " + code(detail::format_vector(r.degenerate_direction)) + "\n";
      if (!r.self_motion.empty())
        out += "- self-motion (" + join(a.manipulator.variables, ", ") +
               "): " + code(detail::format_vector(r.self_motion)) + "\n";
      if (!r.description.empty()) out += "- " + prose(r.description) + "\n";
    }
    out += "\n";
    if (const SlicePicture* p = picture_of(a, i); p && !options.picture_stem.empty()) {
      out += fmt::format("![{} = 0 in the ({}, {}) slice, over normalised σ_min]({})\n\n",
                         detail::factor_label(i), p->x_variable, p->y_variable,
                         picture_file_name(options.picture_stem, *p));
    }
  }
  if (!d.loose_components.empty()) {
    const auto c = codes(d.loose_components);
    out += "Further components of the singular set: " + join(c, ", ") + "\n\n";
  }
}

void parallel_section(std::string& out, const Analysis& a) {
  if (!a.parallel) return;
  const ParallelReport& p = *a.parallel;
  out += "## Parallel mechanism\n\nPlatform " + prose(p.platform) + " (" +
         code(join(p.x_variables, " ")) + "), actuated " + code(join(p.q_variables, " ")) +
         ". Loop constraints $f(x, q) = 0$ give $J_x \\dot x = J_q \\dot q$ with "
         "$J_x = \\partial f/\\partial x$, $J_q = -\\partial f/\\partial q$.\n\n";
  for (std::size_t i = 0; i < p.constraints.size(); ++i)
    out += "- $f_" + std::to_string(i + 1) + " = " + p.constraints[i].tex + "$\n";
  auto det = [&](const char* what, const ConstraintDeterminantReport& d) {
    out += std::string("\n**") + what + "** (constant " + math(d.constant) + ")\n\n";
    out += row({"factor", "class", "meaning"}) + rule(3);
    for (const auto& f : d.factors)
      out += row(
          {math(f.expression) + (f.multiplicity > 1 ? "^" + std::to_string(f.multiplicity) : ""),
           cell(std::string(to_string(f.klass))), cell(f.meaning)});
  };
  det("det Jq: inverse-kinematics singularities", p.inverse);
  det("det Jx: direct-kinematics singularities", p.direct);
  if (p.numeric) {
    const ParallelNumericReport& n = *p.numeric;
    out += "\nNumeric check: " + std::to_string(n.samples) + " actuator samples (seed " +
           std::to_string(n.seed) + "), " + std::to_string(n.assembled) +
           " closed the loop; near-singular Jq " + std::to_string(n.near_singular_inverse) +
           ", Jx " + std::to_string(n.near_singular_direct) + "; unexplained " +
           std::to_string(n.unexplained_near_singular) + ", spurious factors " +
           std::to_string(n.spurious_factors) + ".\n";
  }
  out += "\n";
}

void genericity_section(std::string& out, const Analysis& a) {
  if (a.genericity.empty()) return;
  out += "## Genericity\n\n";
  out +=
      "Pai & Leu (1992, Thm 2): a 3-joint arm with a 3-D task is generic iff det J = 0 implies "
      "∇det J ≠ 0.\n\n";
  out += row({"part", "joints", "task", "verdict", "conditions", "witness"}) + rule(6);
  for (const auto& g : a.genericity) {
    std::vector<std::string> w;
    for (const auto& [name, value] : detail::ordered_entries(g.witness, a.manipulator.variables))
      w.push_back(name + " = " + value);
    const auto c = codes(g.conditions);
    out += row({prose(std::string(to_string(g.part))), code(join(g.joints, " ")), prose(g.task),
                "**" + std::string(to_string(g.verdict)) + "**", c.empty() ? "—" : join(c, ", "),
                w.empty() ? "—" : code(join(w, ", "))});
  }
  out += "\n";
  for (const auto& g : a.genericity) {
    out += "### " + prose(std::string(to_string(g.part))) + ": " +
           detail::verdict_phrase(g.verdict) + "\n\n";
    out += prose(detail::genericity_explanation(g)) + "\n\n";
    if (!g.certificate.empty()) out += "- certificate: " + prose(g.certificate) + "\n";
    if (!g.witness.empty()) {
      std::vector<std::string> w;
      for (const auto& [name, value] : detail::ordered_entries(g.witness, a.manipulator.variables))
        w.push_back(name + " = " + value);
      std::string extra;
      if (g.witness_rank)
        extra += "; rank of J there: " + std::to_string(*g.witness_rank);
      else if (g.witness_rank_bounds)
        extra += "; rank of J there between " + std::to_string(g.witness_rank_bounds->first) +
                 " and " + std::to_string(g.witness_rank_bounds->second);
      if (g.witness_inside_limits)
        extra +=
            *g.witness_inside_limits ? "; inside the joint limits" : "; outside the joint limits";
      out += "- witness (det J = 0 and ∇det J = 0): " + code(join(w, ", ")) + extra + "\n";
    }
    if (const auto d = detail::degenerate_if_shown(g); !d.empty()) {
      const auto c = codes(d);
      out += "- assumed away (degenerate): " + join(c, ", ") + "\n";
    }
    if (!g.method.empty()) out += "- method: " + prose(g.method) + "\n";
    out += "\n";
    if (!g.strata.empty()) {
      out +=
          row({"rank $r$", "codimension $(j-r)(k-r)$", "predicted dimension", "found"}) + rule(4);
      for (const auto& s : g.strata) {
        out += row({std::to_string(s.rank), std::to_string(s.codimension),
                    s.must_be_empty ? std::to_string(s.dimension) + " (must be empty)"
                                    : std::to_string(s.dimension),
                    s.witness_here ? prose(detail::stratum_found(s)) : "—"});
      }
      out += "\n";
    }
  }
}

void singular_set_section(std::string& out, const Analysis& a, const RenderOptions& options) {
  if (!a.singular_set) return;
  const SingularSetReport& s = *a.singular_set;
  out += "## Singular set\n\n" + prose(detail::singular_set_summary(s)) + "\n\n";
  out += row({"family", "equations", "dimension", "codimension", "expected", "rank", "real",
              "in limits", "class", "witness"}) +
         rule(10);
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const auto& c = s.components[i];
    const std::string w = detail::component_witness_text(c, a.manipulator.variables);
    out += row({"F" + std::to_string(i + 1), join(codes(c.equations), ", "),
                std::to_string(c.dimension), std::to_string(c.codimension),
                detail::component_expected_text(c), detail::component_rank_text(c),
                detail::component_real_text(c), detail::component_limits_text(c),
                prose(detail::component_class_text(c)),
                w.empty() ? "—" : code(w) + (c.witness_exact ? " (exact)" : "")});
  }
  out += "\n";
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const std::string l =
        detail::component_limits_sentence(s.components[i], a.manipulator.variables);
    out +=
        "- F" + std::to_string(i + 1) + ": " + prose(s.components[i].meaning) +
        (s.components[i].evidence.empty() ? ""
                                          : " Evidence: " + prose(s.components[i].evidence) + ".") +
        (l.empty() ? "" : "; " + prose(l)) + "; " +
        prose(detail::component_irreducible_sentence(s.components[i])) + "\n";
  }
  if (!s.method.empty()) out += "- method: " + prose(s.method) + "\n";
  out += "\n";
  if (options.picture_stem.empty()) return;
  for (const FamilyPicture& p : a.family_pictures) {
    out += fmt::format(
        "![F{} in the ({}, {}) slice through its witness, over normalised σ_min]({})\n\n",
        p.family + 1, p.slice.x_variable, p.slice.y_variable,
        picture_file_name(options.picture_stem, p));
    out += prose(detail::family_picture_caption(a, p)) + "\n\n";
  }
}

void thresholds_section(std::string& out, const Analysis& a) {
  if (!a.thresholds) return;
  const ThresholdsReport& t = *a.thresholds;
  out += "## Condition-number thresholds\n\n";
  if (t.functions.empty()) {
    out += prose(detail::thresholds_empty) + "\n\n";
    return;
  }
  out += row({"function", "distance", "points", "min $\\kappa$", "median $\\kappa$",
              "max $\\kappa$"}) +
         rule(6);
  for (std::size_t i = 0; i < t.functions.size(); ++i) {
    const auto& f = t.functions[i];
    const std::string label = code(detail::factor_label(i) + " = " + f.factor);
    if (f.zero_points == 0) {
      out +=
          row({label, "no real point of the zero set found in the joint limits", "", "", "", ""});
      continue;
    }
    for (std::size_t k = 0; k < f.rows.size(); ++k) {
      const auto& r = f.rows[k];
      const bool none = r.points == 0;
      out += row({k == 0 ? label : "", format_number(r.degrees) + "°", std::to_string(r.points),
                  none ? "–" : format_number(r.min, 3), none ? "–" : format_number(r.median, 3),
                  none ? "–" : format_number(r.max, 3)});
    }
  }
  out += "\n" + prose(detail::thresholds_usage(t)) + "\n\n";
}

void numeric_section(std::string& out, const Analysis& a, const RenderOptions& options) {
  if (!a.numeric) return;
  const auto& n = *a.numeric;
  out += "## Numeric verification\n\n";
  if (detail::numeric_disagrees(n)) {
    out += fmt::format(
        "> [!WARNING]\n> **The numeric check disagrees with the symbolic result:** {} unexplained "
        "near-singular samples, {} spurious factors, {} unconfirmed factors.\n\n",
        n.unexplained_near_singular, n.spurious_factors, n.unconfirmed_factors);
  }
  for (const auto& note : n.notes) out += "> **" + prose(note) + "**\n\n";
  out += row({"quantity", "value"}) + rule(2);
  out += row({"samples", std::to_string(n.samples)});
  out += row({"seed", std::to_string(n.seed)});
  out += row({"near-singular threshold ($\\sigma_{\\min}/\\sigma_{\\max}$ below)",
              format_number(n.near_singular_threshold)});
  out += row({"distance tolerance to a zero set", format_number(n.distance_tolerance)});
  out += row({"length scale of the translational rows", format_number(n.length_scale)});
  out += row({"smallest $\\sigma_{\\min}/\\sigma_{\\max}$", format_number(n.min_sigma)});
  out += row({"near-singular samples", std::to_string(n.near_singular)});
  out += row(
      {"unexplained near-singular samples",
       (n.unexplained_near_singular > 0 ? "**" + std::to_string(n.unexplained_near_singular) + "**"
                                        : "0")});
  out += row({"spurious factors",
              (n.spurious_factors > 0 ? "**" + std::to_string(n.spurious_factors) + "**" : "0")});
  out += row({"manipulability mean / max",
              format_number(n.manipulability_mean) + " / " + format_number(n.manipulability_max)});
  out += row({"smallest condition number", format_number(n.condition_min)});
  if (options.timings) {
    out += row({"threads", std::to_string(n.threads)});
    out += row({"sampling time (s)", format_number(n.seconds)});
  }
  out += "\n";
  if (!n.sigma_histogram.empty()) {
    const long long peak = detail::histogram_peak(n);
    out += "Distribution of $\\sigma_{\\min}/\\sigma_{\\max}$ over the samples:\n\n";
    out += row({"range", "samples", ""}) + rule(3);
    for (const auto& b : n.sigma_histogram) {
      std::string bar;
      for (long long k = 0, len = (b.count * 30 + peak - 1) / peak; k < len; ++k) bar += "█";
      out += row({"[" + format_number(b.lo, 2) + ", " + format_number(b.hi, 2) + ")",
                  std::to_string(b.count), bar});
    }
    out += "\n";
  }
}

void method_section(std::string& out, const Analysis& a, const RenderOptions& options) {
  const auto& d = a.determinant;
  out += "## How it was computed\n\n";
  out +=
      fmt::format("- det J: Jacobian expressed in frame {}, about {}{}\n", d.frame,
                  d.reference_point.empty() ? "the last frame's origin" : prose(d.reference_point),
                  d.method.empty() ? "." : "; " + prose(d.method));
  for (const auto& g : a.genericity) {
    if (!g.method.empty())
      out += "- genericity of the " + prose(std::string(to_string(g.part))) + ": " +
             prose(g.method) + "\n";
  }
  if (a.complete) {
    for (const auto& note : a.notes) out += "- note: " + prose(note) + "\n";
  }
  if (options.timings) out += "- " + detail::timings_sentence(a.timings) + "\n";
  if (!a.version.empty())
    out += "- singscope " + a.version + ", report schema `" + a.schema + "`\n";
}

}  // namespace

std::string render_markdown(const Analysis& a, const RenderOptions& options) {
  std::string out = "# Singularity report: " + prose(a.manipulator.name) + "\n\n";
  if (!a.complete) {
    out += "> [!CAUTION]\n> **Partial analysis:** a limit stopped part of it. What is missing:\n";
    for (const auto& note : a.notes) out += ">\n> - " + prose(note) + "\n";
    out += "\n";
  }
  arm_section(out, a);
  determinant_section(out, a, options);
  parallel_section(out, a);
  singular_set_section(out, a, options);
  genericity_section(out, a);
  numeric_section(out, a, options);
  thresholds_section(out, a);
  method_section(out, a, options);
  return out;
}

}  // namespace singscope::reports
