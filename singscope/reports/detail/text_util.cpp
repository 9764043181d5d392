// Formatting helpers shared by the human-readable renderers (see text_util.hpp).
#include "singscope/reports/detail/text_util.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numeric>

namespace singscope::reports::detail {

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

std::string format_number(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  if (value == 0) return "0";  // also turns -0 into 0
  return fmt::format("{:.{}g}", value, digits);
}

std::string format_number(double value) { return format_number(value, 4); }

std::string format_angle(double radians, bool tex) {
  if (!std::isfinite(radians)) return "n/a";
  const double pi = std::acos(-1.0);
  for (int den = 1; den <= 12; ++den) {
    const double k = radians / pi * den;
    const double rounded = std::round(k);
    if (std::abs(k - rounded) > 1e-9 * std::max(1.0, std::abs(k))) continue;
    const long num = std::lround(rounded);
    if (num == 0) return "0";
    if (std::gcd(std::labs(num), static_cast<long>(den)) != 1) continue;
    const std::string minus = num < 0 ? (tex ? "-" : "\u2212") : "";
    const std::string pi_symbol = tex ? "\\pi" : "\u03c0";
    const long magnitude = std::labs(num);
    std::string out = minus + (magnitude == 1 ? "" : std::to_string(magnitude)) + pi_symbol;
    if (den != 1) out += "/" + std::to_string(den);
    return out;
  }
  return format_number(radians);
}

std::vector<std::pair<std::string, std::string>> ordered_entries(
    const std::map<std::string, std::string>& values, const std::vector<std::string>& order) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& name : order) {
    if (auto it = values.find(name); it != values.end()) out.emplace_back(it->first, it->second);
  }
  for (const auto& [name, value] : values) {
    if (std::find(order.begin(), order.end(), name) == order.end()) out.emplace_back(name, value);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> ordered_entries(
    const std::map<std::string, double>& values, const std::vector<std::string>& order,
    std::string (*format_value)(double, bool), bool tex) {
  std::map<std::string, std::string> text;
  for (const auto& [name, value] : values) text[name] = format_value(value, tex);
  return ordered_entries(text, order);
}

std::vector<std::pair<double, std::string>> axis_ticks(double lo, double hi, bool angular,
                                                       bool tex) {
  std::vector<std::pair<double, std::string>> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double pi = std::acos(-1.0);
  const double span = hi - lo;
  double step = 0;
  if (angular && span >= pi / 2) {
    for (double candidate : {pi / 4, pi / 2, pi, 2 * pi, 4 * pi, 8 * pi}) {
      step = candidate;
      if (span / candidate <= 5) break;
    }
  } else {
    const double base = std::pow(10.0, std::floor(std::log10(span / 5)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
      step = base * m;
      if (span / step <= 8) break;
    }
    angular = false;
  }
  const double eps = 1e-9 * span;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
    const double value = k * step;
    std::string label =
        angular ? format_angle(value, tex) : format_number(std::abs(value) < eps ? 0.0 : value);
    if (!angular && !tex && !label.empty() && label[0] == '-') label = "\u2212" + label.substr(1);
    ticks.emplace_back(value, label);
  }
  return ticks;
}

std::string format_vector(const std::vector<double>& values) {
  std::vector<std::string> parts;
  parts.reserve(values.size());
  for (double v : values) parts.push_back(format_number(std::abs(v) < 5e-13 ? 0.0 : v, 3));
  return "(" + join(parts, ", ") + ")";
}

std::size_t display_width(std::string_view text) {
  std::size_t width = 0;
  for (char c : text) {
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++width;
  }
  return width;
}

std::string aligned_table(const std::vector<std::vector<std::string>>& rows,
                          std::string_view indent) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    if (widths.size() < row.size()) widths.resize(row.size(), 0);
    for (std::size_t c = 0; c < row.size(); ++c)
      widths[c] = std::max(widths[c], display_width(row[c]));
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line(indent);
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - display_width(row[c]) + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

std::string joint_type(const ManipulatorReport& manipulator, const std::string& variable) {
  for (const auto& joint : manipulator.joints) {
    if (joint.variable == variable) return joint.type;
  }
  return "";
}

std::string component_witness_text(const SingularComponentReport& c,
                                   const std::vector<std::string>& variables) {
  std::vector<std::string> w;
  for (const auto& [name, value] : ordered_entries(c.witness, variables))
    w.push_back(name + " = " + value);
  return join(w, ", ");
}

std::string factor_class_text(const FactorReport& f) {
  return f.real == false ? "never zero" : std::string(to_string(f.klass));
}

std::string component_real_text(const SingularComponentReport& c) {
  if (!c.real) return "not found";
  return *c.real ? "yes" : "no (proved)";
}

std::string component_rank_text(const SingularComponentReport& c) {
  return c.rank_on_component < 0 ? "-" : std::to_string(c.rank_on_component);
}

std::string component_expected_text(const SingularComponentReport& c) {
  return c.rank_on_component < 0 ? "-" : std::to_string(c.expected_codimension);
}

std::string component_class_text(const SingularComponentReport& c) {
  return c.real && *c.real ? std::string(to_string(c.klass)) : "-";
}

std::string component_limits_text(const SingularComponentReport& c) {
  if (c.within_limits) return *c.within_limits ? "yes" : "no (proved)";
  return c.limits_method.empty() ? "not tested" : "not known";
}

std::string component_irreducible_sentence(const SingularComponentReport& c) {
  if (c.irreducible == "proved") return "irreducible over Q (proved)";
  if (c.irreducible == "reducible") {
    std::vector<std::string> primes;
    for (const auto& p : c.primes) primes.push_back(join(p.equations, " = 0, ") + " = 0");
    return "reducible (proved), the union of " + std::to_string(c.primes.size()) +
           " prime components: " + join(primes, "; ");
  }
  return "irreducibility not proved" +
         (c.irreducible_reason.empty() ? std::string() : ": " + c.irreducible_reason);
}

std::string component_limits_sentence(const SingularComponentReport& c,
                                      const std::vector<std::string>& variables) {
  if (c.limits_method.empty()) return "";
  std::string out = "joint limits: " + c.limits_method;
  if (!c.limits_point.empty()) {
    std::vector<std::string> w;
    for (const auto& [name, value] : ordered_entries(c.limits_point, variables))
      w.push_back(name + " = " + value);
    out += "; inside at " + join(w, ", ") + (c.limits_point_exact ? " (exact)" : "");
  }
  return out;
}

std::string timings_sentence(const TimingReport& t) {
  return fmt::format(
      "timings (s): Jacobian {}, determinant {}, factoring {}, genericity {}, singular set {} "
      "(maximal minors {}), numeric {}, total {}",
      format_number(t.jacobian_seconds), format_number(t.determinant_seconds),
      format_number(t.factor_seconds), format_number(t.genericity_seconds),
      format_number(t.singular_set_seconds), format_number(t.minors_seconds),
      format_number(t.numeric_seconds), format_number(t.total_seconds));
}

std::string singular_set_summary(const SingularSetReport& s) {
  return "Where J has rank below " + std::to_string(s.rank) + ": " +
         std::to_string(s.components.size()) +
         (s.components.size() == 1 ? " family" : " families") +
         (s.complete ? ", the complete list."
                     : "; the list may be incomplete (a work limit or a size bound stopped the "
                       "decomposition; its method says which).");
}

std::string verdict_phrase(VerdictKind verdict) {
  switch (verdict) {
    case VerdictKind::generic:
      return "generic";
    case VerdictKind::non_generic:
      return "NOT generic";
    case VerdictKind::conditional:
      return "generic unless a condition holds";
    case VerdictKind::undecided:
      return "undecided";
  }
  return "undecided";
}

std::string genericity_explanation(const GenericityReport& g) {
  const std::string who =
      "The " + std::string(to_string(g.part)) + " (" + join(g.joints, ", ") + ")";
  switch (g.verdict) {
    case VerdictKind::generic:
      if (g.part == GenericityPart::whole_arm_codimension)
        return who +
               " is generic: J meets every rank stratum transversally, so the configurations where "
               "J has rank r "
               "form a smooth set of codimension (rows - r)(columns - r), or none.";
      return who +
             " is generic: wherever det J = 0 its gradient is non-zero, so the singular set is a "
             "smooth " +
             (g.joints.size() == 3 ? "surface." : "hypersurface of the joint space.");
    case VerdictKind::non_generic:
      if (g.part == GenericityPart::whole_arm_codimension)
        return who +
               " is non-generic: J does not meet its rank strata transversally as Pai & Leu's "
               "genericity " +
               "requires (a family thinner than their count, or a point where the derivative of J "
               "misses a direction " +
               "normal to the stratum; the method says which)" +
               (g.witness_rank ? " (rank " + std::to_string(*g.witness_rank) + " at the witness)"
                               : std::string()) +
               (g.witness_inside_limits ? (*g.witness_inside_limits
                                               ? "; the witness lies inside the joint limits"
                                               : "; no such family meets the joint limits (proved)")
                                        : std::string()) +
               ".";
      return who + " is non-generic: at the witness det J and its gradient vanish together" +
             (g.witness_rank ? ", and the rank of J drops to " + std::to_string(*g.witness_rank)
                             : std::string()) +
             (g.witness_inside_limits
                  ? (*g.witness_inside_limits
                         ? "; this happens inside the joint limits"
                         : "; no such configuration lies inside the joint limits")
                  : std::string()) +
             ".";
    case VerdictKind::conditional:
      return who + " is generic except when its parameters satisfy the listed conditions.";
    case VerdictKind::undecided:
      break;
  }
  return who + ": genericity could not be decided (" + g.method + ").";
}

std::string stratum_found(const RankStratum& s) {
  if (!s.witness_here) return "";
  return "witness of rank " + std::to_string(s.rank) +
         (s.must_be_empty ? " (a generic arm never reaches this stratum)" : "");
}

namespace {

/// Whether `expression` needs brackets as a factor of a product: a top-level + or - after its
/// first character.
bool is_sum(std::string_view expression) {
  int depth = 0;
  for (std::size_t i = 0; i < expression.size(); ++i) {
    const char c = expression[i];
    if (c == '(' || c == '{' || c == '[') ++depth;
    if (c == ')' || c == '}' || c == ']') --depth;
    if (depth == 0 && i > 0 && (c == '+' || c == '-')) {
      // an exponent sign such as 1e-5 is not a sum
      const char before = expression[i - 1];
      if ((before == 'e' || before == 'E') && i >= 2 &&
          std::isdigit(static_cast<unsigned char>(expression[i - 2])))
        continue;
      return true;
    }
  }
  return false;
}

std::string factored(const DeterminantReport& determinant, bool tex) {
  std::vector<std::string> parts;
  for (const auto& factor : determinant.factors) {
    const std::string& e = tex ? factor.expression.tex : factor.expression.text;
    std::string part = is_sum(e) ? (tex ? "\\left(" + e + "\\right)" : "(" + e + ")") : e;
    if (factor.multiplicity != 1) {
      part += tex ? "^{" + std::to_string(factor.multiplicity) + "}"
                  : "^" + std::to_string(factor.multiplicity);
    }
    parts.push_back(part);
  }
  std::string constant = tex ? determinant.constant.tex : determinant.constant.text;
  if (constant.empty()) constant = determinant.constant.text;
  if (parts.empty()) return constant;
  const std::string product = join(parts, tex ? " \\, " : " * ");
  if (constant == "1") return product;
  if (constant == "-1") return "-" + product;
  if (is_sum(constant)) constant = tex ? "\\left(" + constant + "\\right)" : "(" + constant + ")";
  return constant + (tex ? " \\, " : " * ") + product;
}

}  // namespace

std::string factored_text(const DeterminantReport& determinant) {
  return factored(determinant, false);
}

std::string factored_tex(const DeterminantReport& determinant) {
  return factored(determinant, true);
}

bool expression_is_factored_form(const DeterminantReport& determinant) {
  if (!determinant.expression) return true;
  const auto squeeze = [](std::string_view text) {
    std::string out;
    for (char c : text) {
      if (c != ' ' && c != '*') out += c;
    }
    return out;
  };
  return squeeze(determinant.expression->text) == squeeze(factored_text(determinant));
}

std::string joint_map_text(const EquivalentDhReport& table, std::size_t i, bool tex) {
  const JointMapReport& m = table.map[i];
  const bool prismatic = i < table.joints.size() && table.joints[i].type == "P";
  const std::string index = std::to_string(i + 1);
  std::string variable = m.variable, coordinate = (prismatic ? "d" : "theta") + index;
  if (tex) {
    // q12 -> q_{12}; theta3 -> \theta_{3}
    const std::size_t digits = variable.find_first_of("0123456789");
    if (digits != std::string::npos && digits > 0 &&
        variable.find_first_not_of("0123456789", digits) == std::string::npos)
      variable = variable.substr(0, digits) + "_{" + variable.substr(digits) + "}";
    else
      variable = "\\mathit{" + variable + "}";
    coordinate = std::string(prismatic ? "d" : "\\theta") + "_{" + index + "}";
  }
  std::string out = coordinate + " = " + (m.sign < 0 ? "-" : "") + variable;
  const std::string offset = tex ? m.offset.tex : m.offset.text;
  if (m.offset.text != "0")
    out += offset.front() == '-' ? " - " + offset.substr(1) : " + " + offset;
  return out;
}

std::string factor_label(std::size_t index) { return "s" + std::to_string(index + 1); }

namespace {

const SingularComponentReport& family_of(const Analysis& a, const FamilyPicture& p) {
  return a.singular_set->components.at(static_cast<std::size_t>(p.family));
}

}  // namespace

std::string family_curve_text(const Analysis& a, const FamilyPicture& p) {
  const SingularComponentReport& c = family_of(a, p);
  const std::string label = "F" + std::to_string(p.family + 1);
  const std::string& e = c.equations.at(static_cast<std::size_t>(p.equation));
  // An equation too long for a legend line is named by its place in the report's list.
  const std::string equation =
      e.size() <= 120 ? e + " = 0"
                      : fmt::format("equation {} of {} (in the table) = 0", p.equation + 1, label);
  if (p.curves.empty())
    return fmt::format(
        "{} does not cross this slice: {} meets it only in isolated points, such as the witness",
        equation, label);
  if (c.equations.size() == 1)
    return fmt::format("{}: the family {} itself, J is singular on this curve", equation, label);
  return fmt::format(
      "{}, equation {} of {}'s {}: the family lies on this curve only where its other equations "
      "hold too, as at the witness",
      equation, p.equation + 1, label, c.equations.size());
}

std::string family_witness_text(const Analysis& a, const FamilyPicture& p) {
  const SingularComponentReport& c = family_of(a, p);
  return fmt::format("witness of F{} ({}): J has rank {} there, below the full {}", p.family + 1,
                     c.witness_exact ? "exact" : "approximate", c.rank_on_component,
                     a.singular_set->rank);
}

std::string family_picture_caption(const Analysis& a, const FamilyPicture& p) {
  const SlicePicture& s = p.slice;
  return fmt::format(
      "F{} in the ({}, {}) slice of joint space through its witness, the other joints at the "
      "witness's values, "
      "over normalised \u03c3_min = \u03c3_min / \u03c3_max of J (translational rows divided by "
      "the arm's reach, the "
      "sum of its link lengths, so that metres and millimetres give the same picture; dark: "
      "near-singular). Red: {}. "
      "Marked: the {}. Chosen as the {}.",
      p.family + 1, s.x_variable, s.y_variable, family_curve_text(a, p), family_witness_text(a, p),
      p.choice);
}

bool numeric_disagrees(const NumericReport& numeric) {
  return numeric.unexplained_near_singular > 0 || numeric.spurious_factors > 0 ||
         numeric.unconfirmed_factors > 0;
}

long long histogram_peak(const NumericReport& numeric) {
  long long peak = 1;
  for (const auto& bin : numeric.sigma_histogram) peak = std::max(peak, bin.count);
  return peak;
}

std::vector<std::string> degenerate_if_shown(const GenericityReport& g) {
  std::vector<std::string> out;
  for (const auto& c : g.degenerate_if)
    if (std::find(g.degenerate_if_false_at_values.begin(), g.degenerate_if_false_at_values.end(),
                  c) == g.degenerate_if_false_at_values.end())
      out.push_back(c);
  return out;
}

std::string thresholds_usage(const ThresholdsReport& t) {
  return "kappa = sigma_max/sigma_min of J (lengths in the arm file's own unit, metres for a URDF "
         "that follows its convention; angles in radians) at configurations stepped 1, 2 or "
         "5 degrees "
         "along the unit normal of the zero set from real points of it, away (" +
         format_number(t.isolation) +
         " degrees or more) from the other singularities. A servo threshold at or below the min "
         "column "
         "trips at least that far from the singularity at every point measured; one above the max "
         "column "
         "trips only closer. Measured, not bounds. kappa mixes lengths and angles, so it depends "
         "on "
         "the length unit (its translational rows grow 1000 times from metres to millimetres): "
         "compare it only with a kappa of J in the same unit.";
}

}  // namespace singscope::reports::detail
