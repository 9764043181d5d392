// Small formatting helpers shared by the text, Markdown and LaTeX renderers, so that the three
// say the same thing with the same numbers. Internal to reports/.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "singscope/reports/analysis.hpp"

namespace singscope::reports::detail {

/// `items` joined by `separator`.
std::string join(const std::vector<std::string>& items, std::string_view separator);

/// A number for people: 4 significant digits, "-0" shown as "0", non-finite as "n/a".
std::string format_number(double value);

/// A number with `digits` significant digits (same conventions as format_number).
std::string format_number(double value, int digits);

/// An angle: an exact multiple k/d of pi (d <= 12) as e.g. "-π/2", "3π/4", "0"; else format_number.
/// With `tex`, `\pi` instead of "π" and "-" instead of the minus sign "−".
std::string format_angle(double radians, bool tex = false);

/// The map's entries as "k = v" in the order of `order` (e.g. the joint variables), then the
/// remaining keys alphabetically.
std::vector<std::pair<std::string, std::string>> ordered_entries(
    const std::map<std::string, std::string>& values, const std::vector<std::string>& order);

/// Same for a numeric map, each value formatted by format_value.
std::vector<std::pair<std::string, std::string>> ordered_entries(
    const std::map<std::string, double>& values, const std::vector<std::string>& order,
    std::string (*format_value)(double, bool), bool tex);

/// Axis ticks over [lo, hi]: for an angular axis multiples of pi/4, pi/2, pi or 2 pi (at most 6
/// ticks, labelled by format_angle), else 1-2-5 decimal steps. Each tick is (value, label).
std::vector<std::pair<double, std::string>> axis_ticks(double lo, double hi, bool angular,
                                                       bool tex);

/// "(0.1, -0.7, 0)": a vector of 4-digit numbers.
std::string format_vector(const std::vector<double>& values);

/// Number of code points in UTF-8 `text` (its width in a terminal for the characters we print).
std::size_t display_width(std::string_view text);

/// `rows` as text columns padded to equal width, two spaces apart, each line prefixed by `indent`
/// and without trailing blanks.
std::string aligned_table(const std::vector<std::vector<std::string>>& rows,
                          std::string_view indent);

/// The joint type of `variable` ("R", "P") from the table, "" when unknown.
std::string joint_type(const ManipulatorReport& manipulator, const std::string& variable);

/// A singular-set family's witness as "q1 = 0, q4 = pi/2" in the order of `variables`; "—"-free:
/// empty when there is none.
std::string component_witness_text(const SingularComponentReport& c,
                                   const std::vector<std::string>& variables);

/// The entries of g.degenerate_if a reader of this design needs: those not proved false at its
/// values (the family's other degenerate cases are noise for it; the JSON keeps them all).
std::vector<std::string> degenerate_if_shown(const GenericityReport& g);

/// What the --thresholds table means for a servo, one paragraph (the same words in every format).
std::string thresholds_usage(const ThresholdsReport& t);

/// Why the --thresholds table has no row (no singularity function of codimension one).
inline constexpr const char* thresholds_empty =
    "none: the arm has no singularity function of codimension one (the families of a non-square "
    "J's singular set of higher codimension have no single normal direction to step along)";

/// A factor's class name, or "never zero" for a factor proved to have no real zero.
std::string factor_class_text(const FactorReport& f);

/// "yes", "no (proved)", "not found" for SingularComponentReport::real.
std::string component_real_text(const SingularComponentReport& c);
/// The rank of J on a family and the expected codimension it gives, or "-" when no point gave a
/// rank (rank_on_component < 0: no real point was found).
std::string component_rank_text(const SingularComponentReport& c);
std::string component_expected_text(const SingularComponentReport& c);
/// The family's class, or "-" unless it has a real point (without one its class is not checked).
std::string component_class_text(const SingularComponentReport& c);
/// "yes", "no (proved)", "not known", or "not tested" for SingularComponentReport::within_limits.
std::string component_limits_text(const SingularComponentReport& c);
/// One sentence on whether a family is irreducible, with its prime components when it is not.
std::string component_irreducible_sentence(const SingularComponentReport& c);
/// One sentence on the joint limits of a family: how it was decided, and the point inside.
std::string component_limits_sentence(const SingularComponentReport& c,
                                      const std::vector<std::string>& variables);

/// One sentence introducing the singular set: its rank condition and whether the list is complete.
std::string singular_set_summary(const SingularSetReport& s);

/// "timings (s): Jacobian ..., total ...": the stage times of --timings, the same words in every
/// format (no markup in it).
std::string timings_sentence(const TimingReport& t);

/// A short English phrase for a verdict: "generic", "NOT generic", ...
std::string verdict_phrase(VerdictKind verdict);

/// One sentence for people on a genericity entry (the JSON `explanation`).
std::string genericity_explanation(const GenericityReport& g);

/// What the analysis found in a rank stratum ("witness of rank 1"), "" when nothing.
std::string stratum_found(const RankStratum& s);

/// The factored determinant as text: "-a2 * sin(q5) * (a3*sin(q3) + d4*cos(q3))^2".
std::string factored_text(const DeterminantReport& determinant);

/// The factored determinant as LaTeX math (without the surrounding $).
std::string factored_tex(const DeterminantReport& determinant);

/// Whether det J's expression is just its factored form again (equal up to spaces and "*" signs),
/// so that printing it a second time as "expanded" would add nothing.
bool expression_is_factored_form(const DeterminantReport& determinant);

/// Joint i's (0-based) DH coordinate in terms of the input's variable, "theta1 = q1 + 1/2*Pi",
/// "d3 = -q3 + 0.1"; with `tex` as LaTeX math (without $).
std::string joint_map_text(const EquivalentDhReport& table, std::size_t i, bool tex = false);

/// The numbered name of factor i (0-based) as used across the report: "s1", "s2", ...
std::string factor_label(std::size_t index);

/// The red curve of a family picture in words: the family itself (one equation), one of its
/// equations (the family lies on it only where the others hold too), or that equation not
/// crossing the slice. The same words in every format.
std::string family_curve_text(const Analysis& a, const FamilyPicture& p);

/// The marked point of a family picture: "witness of F2 (exact): J has rank 5 there".
std::string family_witness_text(const Analysis& a, const FamilyPicture& p);

/// A family picture's caption, one paragraph: the slice, the colour's scale, the curve, the
/// marker, why this family and these joints.
std::string family_picture_caption(const Analysis& a, const FamilyPicture& p);

/// Whether the numeric check found problems (unexplained near-singular samples or spurious
/// factors).
bool numeric_disagrees(const NumericReport& numeric);

/// The widest histogram count (1 if all are zero), for scaling bars.
long long histogram_peak(const NumericReport& numeric);

}  // namespace singscope::reports::detail
