// The LaTeX report: a standalone article (amsmath, booktabs, pgfplots) in textbook notation,
// with each slice picture redrawn by pgfplots from the same data as the SVG. pdflatex compiles it.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "singscope/reports/detail/text_util.hpp"
#include "singscope/reports/render.hpp"
#include "singscope/reports/svg_picture.hpp"

namespace singscope::reports {

namespace {

using detail::format_number;
using detail::join;

/// Decodes one UTF-8 code point at text[i], advancing i; invalid bytes decode as U+FFFD.
char32_t next_code_point(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  int extra = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xE ? 2 : (b >> 3) == 0x1E ? 3 : -1;
  if (extra < 0 || i + static_cast<std::size_t>(extra) >= text.size()) {
    ++i;
    return 0xFFFD;
  }
  char32_t cp = extra == 0 ? b : b & (0x3F >> extra);
  for (int k = 1; k <= extra; ++k) {
    const unsigned char c = byte(i + static_cast<std::size_t>(k));
    if ((c & 0xC0) != 0x80) {
      ++i;
      return 0xFFFD;
    }
    cp = (cp << 6) | (c & 0x3F);
  }
  i += static_cast<std::size_t>(extra) + 1;
  return cp;
}

/// Plain text made safe for LaTeX: special characters escaped, the Unicode symbols a report uses
/// mapped to LaTeX, Latin-1 letters kept (utf8 inputenc), anything else spelled as its code point.
std::string escape(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t start = i;
    const char32_t cp = next_code_point(text, i);
    switch (cp) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '{':
        out += "\\{";
        break;
      case '}':
        out += "\\}";
        break;
      case '$':
        out += "\\$";
        break;
      case '&':
        out += "\\&";
        break;
      case '%':
        out += "\\%";
        break;
      case '#':
        out += "\\#";
        break;
      case '_':
        out += "\\_";
        break;
      case '^':
        out += "\\^{}";
        break;
      case '~':
        out += "\\~{}";
        break;
      case '<':
        out += "\\textless{}";
        break;
      case '>':
        out += "\\textgreater{}";
        break;
      case '|':
        out += "\\textbar{}";
        break;
      case U'\u03c3':
        out += "\\ensuremath{\\sigma}";
        break;
      case U'\u03c0':
        out += "\\ensuremath{\\pi}";
        break;
      case U'\u03b1':
        out += "\\ensuremath{\\alpha}";
        break;
      case U'\u03b8':
        out += "\\ensuremath{\\theta}";
        break;
      case U'\u2207':
        out += "\\ensuremath{\\nabla}";
        break;
      case U'\u2260':
        out += "\\ensuremath{\\neq}";
        break;
      case U'\u2264':
        out += "\\ensuremath{\\leq}";
        break;
      case U'\u2265':
        out += "\\ensuremath{\\geq}";
        break;
      case U'\u2261':
        out += "\\ensuremath{\\equiv}";
        break;
      case U'\u2248':
        out += "\\ensuremath{\\approx}";
        break;
      case U'\u2192':
        out += "\\ensuremath{\\to}";
        break;
      case U'\u21d2':
        out += "\\ensuremath{\\Rightarrow}";
        break;
      case U'\u00d7':
        out += "\\ensuremath{\\times}";
        break;
      case U'\u00b7':
        out += "\\ensuremath{\\cdot}";
        break;
      case U'\u00b2':
        out += "\\ensuremath{^2}";
        break;
      case U'\u00b3':
        out += "\\ensuremath{^3}";
        break;
      case U'\u00b1':
        out += "\\ensuremath{\\pm}";
        break;
      case U'\u2212':
        out += "\\ensuremath{-}";
        break;
      case U'\u2013':
        out += "--";
        break;
      case U'\u2014':
        out += "---";
        break;
      case U'\u2018':
        out += "`";
        break;
      case U'\u2019':
        out += "'";
        break;
      case U'\u201c':
        out += "``";
        break;
      case U'\u201d':
        out += "''";
        break;
      case U'\u2026':
        out += "\\ldots{}";
        break;
      case U'\u2588':
        out += "\\rule{0.5em}{1ex}";
        break;
      default:
        if (cp < 0x80 || (cp >= 0xC0 && cp <= 0xFF && cp != 0xD7 && cp != 0xF7)) {
          out.append(text.substr(start, i - start));
        } else {
          out += fmt::format("\\texttt{{[U+{:04X}]}}", static_cast<unsigned>(cp));
        }
    }
  }
  return out;
}

/// Code-like text (expressions in DH-file syntax) in typewriter type, breakable after commas.
std::string tt(std::string_view text) { return "\\texttt{" + escape(text) + "}"; }

/// An expression in textbook notation from its LaTeX form, else typewriter text.
std::string math(const ExprText& e) { return e.tex.empty() ? tt(e.text) : "$" + e.tex + "$"; }

/// A joint variable in textbook notation: q2 -> q_{2}, theta3 -> \theta_{3}.
std::string variable_tex(std::string_view name) {
  std::size_t digits = name.size();
  while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
  std::string stem(name.substr(0, digits));
  static const char* const greek[] = {"alpha", "beta", "gamma", "delta", "theta", "phi", "psi"};
  const bool is_greek = std::find(std::begin(greek), std::end(greek), stem) != std::end(greek);
  std::string body;
  for (char c : stem) {
    if (c == '_')
      body += "\\_";
    else
      body += c;
  }
  if (is_greek)
    body = "\\" + stem;
  else if (stem.size() > 1)
    body = "\\mathit{" + body + "}";
  if (digits == name.size()) return body;
  return body + "_{" + std::string(name.substr(digits)) + "}";
}

/// A number as LaTeX math (without $): format_number's digits, "1e-05" as 10^{-5}, "3.2e-05" as
/// 3.2 \cdot 10^{-5}.
std::string tex_number(double value, int digits = 4) {
  const std::string text = format_number(value, digits);
  const auto e = text.find('e');
  if (e == std::string::npos) return text == "n/a" ? "\\text{n/a}" : text;
  const std::string mantissa = text.substr(0, e);
  const int exponent = std::stoi(text.substr(e + 1));
  const std::string power = "10^{" + std::to_string(exponent) + "}";
  if (mantissa == "1") return power;
  if (mantissa == "-1") return "-" + power;
  return mantissa + " \\cdot " + power;
}

std::string tex_row(const std::vector<std::string>& cells) {
  return join(cells, " & ") + " \\\\\n";
}

void arm_section(std::string& out, const Analysis& a) {
  const auto& m = a.manipulator;
  out += "\\section{The arm}\n";
  if (!m.description.empty()) out += escape(m.description) + "\n\n";
  out += fmt::format("{} joints, {}; task {} (rows {}).", m.variables.size(),
                     m.origins.empty() ? escape(m.convention) + " Denavit--Hartenberg convention"
                                       : std::string("URDF origins and axes"),
                     tt(a.task_name.empty() ? join(a.task_rows, " ") : a.task_name),
                     tt(join(a.task_rows, ", ")));
  if (!m.source.empty()) out += " Source: " + escape(m.source) + ".";
  out += "\n\n";
  if (!m.joints.empty()) {
    out += "\\begin{table}[h]\n\\centering\n\\begin{tabular}{llllllc}\n\\toprule\n";
    out += tex_row({"joint", "type", "$a_i$", "$\\alpha_i$", "$d_i$", "$\\theta_i$", "limits"}) +
           "\\midrule\n";
    for (const auto& j : m.joints) {
      out +=
          tex_row({"$" + variable_tex(j.variable) + "$", escape(j.type), math(j.a), math(j.alpha),
                   math(j.d), math(j.theta), "[" + tt(j.lo) + ", " + tt(j.hi) + "]"});
    }
    if (m.tool)
      out += "\\midrule\n" + tex_row({"tool", "", math(m.tool->a), math(m.tool->alpha),
                                      math(m.tool->d), math(m.tool->theta), ""});
    out += "\\bottomrule\n\\end{tabular}\n";
    out += "\\caption{Denavit--Hartenberg table as given (" + escape(m.convention) +
           " convention); the joint variable is added to $\\theta_i$ (revolute) or $d_i$ "
           "(prismatic).}\n\\end{table}\n\n";
  }
  if (!m.origins.empty()) {
    out += "\\begin{table}[h]\n\\centering\n\\begin{tabular}{lllllll}\n\\toprule\n";
    out += tex_row({"joint", "URDF name", "type", "xyz", "rpy", "axis", "limits"}) + "\\midrule\n";
    for (const auto& o : m.origins)
      out += tex_row({o.variable.empty() ? "tool" : "$" + variable_tex(o.variable) + "$",
                      tt(o.name) + (o.folded ? " (+" + std::to_string(o.folded) + " fixed)" : ""),
                      escape(o.type), tt(join(o.xyz, " ")), tt(join(o.rpy, " ")),
                      o.axis.empty() ? "" : tt(join(o.axis, " ")),
                      o.lo.empty() ? "" : "[" + tt(o.lo) + ", " + tt(o.hi) + "]"});
    out += "\\bottomrule\n\\end{tabular}\n";
    out +=
        "\\caption{Joints as URDF origins and axes: $A_i = "
        "\\mathrm{Trans}(xyz)\\,R_z(\\mathrm{yaw})R_y(\\mathrm{pitch})"
        "R_x(\\mathrm{roll})\\,\\mathrm{Motion}(q_i)$.}\n\\end{table}\n\n";
  }
  for (const auto& e : m.equivalent_dh) {
    if (!e.why_not.empty()) {
      out += "Equivalent DH table, " + escape(e.convention) + " convention: none; " +
             escape(e.why_not) + ".\n\n";
      continue;
    }
    out += "\\begin{table}[h]\n\\centering\n\\begin{tabular}{llllllc}\n\\toprule\n";
    out += tex_row({"joint", "type", "$a_i$", "$\\alpha_i$", "$d_i$", "$\\theta_i$", "limits"}) +
           "\\midrule\n";
    for (const auto& j : e.joints)
      out +=
          tex_row({"$" + variable_tex(j.variable) + "$", escape(j.type), math(j.a), math(j.alpha),
                   math(j.d), math(j.theta), "[" + tt(j.lo) + ", " + tt(j.hi) + "]"});
    if (e.tool)
      out += "\\midrule\n" + tex_row({"tool", "", math(e.tool->a), math(e.tool->alpha),
                                      math(e.tool->d), math(e.tool->theta), ""});
    out += "\\bottomrule\n\\end{tabular}\n";
    std::vector<std::string> map;
    for (std::size_t i = 0; i < e.map.size(); ++i)
      map.push_back("$" + detail::joint_map_text(e, i, true) + "$");
    out += "\\caption{Equivalent DH table, " + escape(e.convention) +
           " convention; the $\\theta_i$ / $d_i$ entries are the joint zero offsets: " +
           join(map, ", ") + ".}\n\\end{table}\n\n";
    out += "\\begin{itemize}\n";
    for (const auto& p : e.parameters)
      out += "\\item " + tt(p.name) + " = " + tt(p.value.value_or("?")) +
             " (a length that is not rational, named)\n";
    if (!e.tip_rotation.empty()) out += "\\item Not held: " + escape(e.tip_rotation) + "\n";
    if (!e.notes.empty()) out += "\\item Frames: " + escape(join(e.notes, "; ")) + "\n";
    if (!e.check.empty()) out += "\\item Checked: " + escape(e.check) + "\n";
    out += "\\end{itemize}\n\n";
  }
  if (!m.assumptions.empty()) {
    out += "Assumed while reading the input:\n\\begin{itemize}\n";
    for (const auto& s : m.assumptions) out += "\\item " + escape(s) + "\n";
    out += "\\end{itemize}\n\n";
  }
  if (!m.parameters.empty()) {
    out +=
        "\\begin{table}[h]\n\\centering\n\\begin{tabular}{ll}\n\\toprule\nparameter & value "
        "\\\\\n\\midrule\n";
    for (const auto& p : m.parameters)
      out += tex_row({tt(p.name), p.value ? tt(*p.value) : "symbolic (no value)"});
    out +=
        "\\bottomrule\n\\end{tabular}\n\\caption{Named parameters. They stay symbols in the "
        "factored "
        "determinant; their values drive the design's own verdicts and the numeric "
        "checks.}\n\\end{table}\n\n";
  }
}

/// What a figure says besides its grid, all LaTeX: the curve's and the marker's legend entries and
/// the caption.
struct FigureText {
  std::string curve_legend, marker_legend, caption;
};

/// A slice picture drawn by pgfplots: a coarse heat map (at most 41 x 41 cells), the curves at
/// full resolution, witnesses; same colours and scales as the SVG.
void figure(std::string& out, const Analysis& a, const SlicePicture& p,
            const std::vector<Polyline>& lines, const FigureText& text) {
  const int n = p.resolution;
  const auto [lo, hi] = sigma_colour_range(p);
  const bool heat = !p.sigma.empty() && hi > lo;
  const bool x_angular = detail::joint_type(a.manipulator, p.x_variable) != "P";
  const bool y_angular = detail::joint_type(a.manipulator, p.y_variable) != "P";
  const auto ticks = [](const std::vector<std::pair<double, std::string>>& t, bool values) {
    std::vector<std::string> parts;
    for (const auto& [v, l] : t) parts.push_back(values ? fmt::format("{:.6f}", v) : "$" + l + "$");
    return join(parts, ",");
  };
  const auto xt = detail::axis_ticks(p.x_lo, p.x_hi, x_angular, true);
  const auto yt = detail::axis_ticks(p.y_lo, p.y_hi, y_angular, true);
  out += "\\begin{figure}[htbp]\n\\centering\n\\begin{tikzpicture}\n\\begin{axis}[\n";
  out += "  width=0.72\\textwidth, height=0.72\\textwidth, axis on top, enlargelimits=false,\n";
  out += fmt::format("  xmin={:.6f}, xmax={:.6f}, ymin={:.6f}, ymax={:.6f},\n", p.x_lo, p.x_hi,
                     p.y_lo, p.y_hi);
  out += "  xlabel={$" + variable_tex(p.x_variable) + "$" + (x_angular ? " (rad)" : "") +
         "}, ylabel={$" + variable_tex(p.y_variable) + "$" + (y_angular ? " (rad)" : "") + "},\n";
  out += "  xtick={" + ticks(xt, true) + "}, xticklabels={" + ticks(xt, false) + "},\n";
  out += "  ytick={" + ticks(yt, true) + "}, yticklabels={" + ticks(yt, false) + "},\n";
  out +=
      "  legend style={at={(0.5,-0.16)}, anchor=north, legend columns=-1, font=\\small,\n"
      "    /tikz/every even column/.append style={column sep=1em}},\n";
  if (heat) {
    std::vector<std::string> decade_ticks, decade_labels;
    for (int k = lo; k <= hi; ++k) {
      decade_ticks.push_back(std::to_string(k));
      decade_labels.push_back(k == 0 ? "$1$" : "$10^{" + std::to_string(k) + "}$");
    }
    out +=
        "  colormap={singscope}{rgb255=(45,0,75) rgb255=(94,60,153) rgb255=(55,120,190) "
        "rgb255=(40,170,150) "
        "rgb255=(160,215,90) rgb255=(255,247,188)},\n";
    out += fmt::format("  point meta min={}, point meta max={}, colorbar,\n", lo, hi);
    out += "  colorbar style={ytick={" + join(decade_ticks, ",") + "}, yticklabels={" +
           join(decade_labels, ",") +
           "}, ylabel={$\\sigma_{\\min}/\\sigma_{\\max}$ (log scale)}},\n";
  }
  out += "]\n";
  if (heat) {
    const int stride = std::max(1, (n - 1 + 39) / 40);
    int columns = 0;
    for (int ix = 0; ix < n; ix += stride) ++columns;
    out += fmt::format(
        "\\addplot[matrix plot*, mesh/cols={}, point meta=explicit, forget plot] table[meta=m] "
        "{{\nx y m\n",
        columns);
    for (int iy = 0; iy < n; iy += stride) {
      for (int ix = 0; ix < n; ix += stride) {
        const double s = p.sigma[static_cast<std::size_t>(iy) * n + ix];
        const double m = std::isfinite(s) && s > 0
                             ? std::clamp(std::log10(s), double(lo), double(hi))
                             : double(lo);
        out += fmt::format("{:.5f} {:.5f} {:.4f}\n", p.x_lo + ix * (p.x_hi - p.x_lo) / (n - 1),
                           p.y_lo + iy * (p.y_hi - p.y_lo) / (n - 1), m);
      }
    }
    out += "};\n";
  }
  for (std::size_t l = 0; l < lines.size(); ++l) {
    out += std::string("\\addplot[color=white, line width=2.6pt, forget plot] coordinates {");
    std::string coordinates;
    for (const auto& [x, y] : lines[l]) coordinates += fmt::format(" ({:.5f},{:.5f})", x, y);
    out += coordinates + " };\n";
    out += std::string("\\addplot[color=red, line width=1.1pt") + (l == 0 ? "" : ", forget plot") +
           "] coordinates {" + coordinates + " };\n";
    if (l == 0) out += "\\addlegendentry{" + text.curve_legend + "}\n";
  }
  if (!p.witnesses.empty()) {
    out +=
        "\\addplot[only marks, mark=otimes*, mark size=4.5pt, mark options={fill=white, "
        "draw=black}] coordinates {";
    for (const auto& [x, y] : p.witnesses) out += fmt::format(" ({:.5f},{:.5f})", x, y);
    out += " };\n\\addlegendentry{" + text.marker_legend + "}\n";
  }
  out += "\\end{axis}\n\\end{tikzpicture}\n";
  out += "\\caption{" + text.caption + "}\n";
  out += "\\end{figure}\n\n";
}

/// The slice picture of determinant factor p.factor.
void picture(std::string& out, const Analysis& a, const SlicePicture& p) {
  try {
    check_picture(a, p);
  } catch (const std::invalid_argument& e) {
    out += "\\emph{(No picture: " + escape(e.what()) + ".)}\n\n";
    return;
  }
  const std::string label = detail::factor_label(static_cast<std::size_t>(p.factor));
  const std::string sub = label.substr(0, 1) + "_{" + label.substr(1) + "}";
  std::vector<std::string> fixed;
  for (const auto& [name, value] : detail::ordered_entries(
           p.fixed, a.manipulator.variables,
           [](double v, bool tex) { return detail::format_angle(v, tex); }, true)) {
    const bool angular = detail::joint_type(a.manipulator, name) != "P";
    fixed.push_back("$" + variable_tex(name) + " = " +
                    (angular ? value : format_number(p.fixed.at(name))) + "$");
  }
  const bool heat = !p.sigma.empty() && sigma_colour_range(p).second > sigma_colour_range(p).first;
  FigureText text;
  text.curve_legend = "$" + sub + " = 0$ (singular)";
  text.marker_legend = "non-genericity witness";
  text.caption =
      "Zero set of $" + sub + "$ (red) in the $(" + variable_tex(p.x_variable) + ", " +
      variable_tex(p.y_variable) + ")$ slice of joint space" +
      (heat ? ", over the normalised smallest singular value of $J$ (dark: near-singular)" : "") +
      (fixed.empty() ? std::string(".") : "; the other joints fixed at " + join(fixed, ", ") + ".");
  figure(out, a, p, zero_set_polylines(p), text);
}

/// The slice picture of singular-set family p.family, through its witness.
void family_picture(std::string& out, const Analysis& a, const FamilyPicture& p) {
  try {
    check_family_picture(a, p);
  } catch (const std::invalid_argument& e) {
    out += "\\emph{(No picture: " + escape(e.what()) + ".)}\n\n";
    return;
  }
  const auto& c = a.singular_set->components[static_cast<std::size_t>(p.family)];
  FigureText text;
  text.curve_legend = c.equations.size() == 1
                          ? "$F_{" + std::to_string(p.family + 1) + "}$ (singular)"
                          : "equation " + std::to_string(p.equation + 1) + " of $F_{" +
                                std::to_string(p.family + 1) + "}$";
  text.marker_legend = "witness of $F_{" + std::to_string(p.family + 1) + "}$";
  text.caption = escape(detail::family_picture_caption(a, p));
  figure(out, a, p.slice, p.curves, text);
}

void determinant_section(std::string& out, const Analysis& a) {
  const auto& d = a.determinant;
  out += "\\section{Singularities}\n";
  if (d.degenerate)
    out += "\\textbf{Degenerate: $\\det J \\equiv 0$, the arm is singular everywhere.}\n\n";
  out += d.square ? "The determinant of the Jacobian, factored into singularity functions:\n"
                  : "The Jacobian is not square; the common factor of its maximal minors (the "
                    "codimension-one part "
                    "of the singular set) is\n";
  out += "\\begin{equation*}\n" + std::string(d.square ? "\\det J = " : "") +
         detail::factored_tex(d) + "\n\\end{equation*}\n";
  if (!d.field.empty())
    out += "Exact over the number field " + tt(d.field) + " of the design's constants.\n\n";
  if (!detail::expression_is_factored_form(d) && !d.expression->tex.empty()) {
    // Inline math, so that TeX may break a long expansion after its + and - signs.
    out += "{\\raggedright Expanded: $\\det J = " + d.expression->tex + "$\\par}\n\n";
  }
  if (!d.degenerate_if.empty()) {
    std::vector<std::string> c;
    for (const auto& e : d.degenerate_if) c.push_back(tt(e));
    out += "The arm is degenerate ($\\det J \\equiv 0$) if " + join(c, " or ") +
           "; that is assumed away below.\n\n";
  }
  if (!d.factors.empty()) {
    out += "\\begin{table}[h]\n\\centering\n\\begin{tabular}{lllll}\n\\toprule\n";
    out += tex_row({"", "singularity function", "class", "joints", "multiplicity"}) + "\\midrule\n";
    for (std::size_t i = 0; i < d.factors.size(); ++i) {
      const auto& f = d.factors[i];
      std::vector<std::string> joints;
      for (const auto& v : f.variables) joints.push_back("$" + variable_tex(v) + "$");
      const std::string label = detail::factor_label(i);
      out += tex_row({"$" + label.substr(0, 1) + "_{" + label.substr(1) + "}$", math(f.expression),
                      escape(detail::factor_class_text(f)), join(joints, ", "),
                      std::to_string(f.multiplicity)});
    }
    out +=
        "\\bottomrule\n\\end{tabular}\n\\caption{Singularity functions: $\\det J$ is the constant "
        "times their "
        "product.}\n\\end{table}\n\n";
  }
  for (std::size_t i = 0; i < d.factors.size(); ++i) {
    const auto& f = d.factors[i];
    const std::string label = detail::factor_label(i);
    out += "\\subsection*{$" + label.substr(0, 1) + "_{" + label.substr(1) +
           "}$: " + escape(detail::factor_class_text(f)) + (f.real == false ? "" : " singularity") +
           "}\n";
    out += "\\begin{equation*}\n" +
           (f.expression.tex.empty() ? "\\text{" + tt(f.expression.text) + "}" : f.expression.tex) +
           (f.real == false ? " \\neq 0" : " = 0") + "\n\\end{equation*}\n";
    if (!f.meaning.empty()) out += escape(f.meaning) + "\n";
    out += "\\begin{itemize}\n";
    out += "\\item expression: " + tt(f.expression.text) + "\n";
    if (!f.evidence.empty()) out += "\\item evidence: " + escape(f.evidence) + "\n";
    if (!f.components.empty()) {
      std::vector<std::string> c;
      for (const auto& e : f.components) c.push_back(tt(e));
      out += "\\item irreducible components: " + join(c, ", ") + "\n";
    }
    if (f.direction) {
      const auto& r = *f.direction;
      std::vector<std::string> q;
      for (const auto& [name, value] : detail::ordered_entries(
               r.configuration, a.manipulator.variables,
               [](double v, bool tex) { return detail::format_angle(v, tex); }, true))
        q.push_back(variable_tex(name) + " = " + value);
      out += "\\item at $" + join(q, ",\\ ") +
             "$: $\\sigma_{\\min}/\\sigma_{\\max} = " + tex_number(r.sigma_min) + "$\n";
      if (!r.degenerate_direction.empty())
        out += "\\item degenerate direction (" + tt(join(a.task_rows, " ")) +
               "): " + tt(detail::format_vector(r.degenerate_direction)) + "\n";
      if (!r.self_motion.empty())
        out += "\\item self-motion (" + tt(join(a.manipulator.variables, " ")) +
               "): " + tt(detail::format_vector(r.self_motion)) + "\n";
      if (!r.description.empty()) out += "\\item " + escape(r.description) + "\n";
    }
    out += "\\end{itemize}\n\n";
    for (const auto& p : a.pictures) {
      if (p.factor >= 0 && static_cast<std::size_t>(p.factor) == i) picture(out, a, p);
    }
  }
  if (!d.loose_components.empty()) {
    std::vector<std::string> c;
    for (const auto& e : d.loose_components) c.push_back(tt(e));
    out += "Further components of the singular set: " + join(c, ", ") + ".\n\n";
  }
}

void parallel_section(std::string& out, const Analysis& a) {
  if (!a.parallel) return;
  const ParallelReport& p = *a.parallel;
  out += "\\section{Parallel mechanism}\nPlatform " + escape(p.platform) +
         "; loop constraints $f(x, q) = 0$ give "
         "$J_x \\dot x = J_q \\dot q$ with $J_x = \\partial f/\\partial x$, $J_q = -\\partial "
         "f/\\partial q$.\n";
  out += "\\begin{itemize}\n";
  for (std::size_t i = 0; i < p.constraints.size(); ++i)
    out += "\\item $f_{" + std::to_string(i + 1) + "} = " + p.constraints[i].tex + "$\n";
  out += "\\end{itemize}\n";
  auto det = [&](const char* what, const ConstraintDeterminantReport& d) {
    out += std::string("\\paragraph{") + what + "} constant " + math(d.constant) +
           ".\n\\begin{itemize}\n";
    for (const auto& f : d.factors)
      out += "\\item " + math(f.expression) + " (" + escape(std::string(to_string(f.klass))) +
             "): " + escape(f.meaning) + "\n";
    out += "\\end{itemize}\n";
  };
  det("det Jq (inverse-kinematics singularities)", p.inverse);
  det("det Jx (direct-kinematics singularities)", p.direct);
  if (p.numeric) {
    const ParallelNumericReport& n = *p.numeric;
    out += "Numeric check: " + std::to_string(n.samples) + " actuator samples, " +
           std::to_string(n.assembled) + " closed the loop; unexplained near-singular samples " +
           std::to_string(n.unexplained_near_singular) + ", spurious factors " +
           std::to_string(n.spurious_factors) + ".\n\n";
  }
}

void genericity_section(std::string& out, const Analysis& a) {
  if (a.genericity.empty()) return;
  out += "\\section{Genericity}\n";
  out +=
      "Pai \\& Leu (1992, Theorem~2): a 3-joint arm with a 3-dimensional task is generic iff "
      "$\\det J = 0 \\Rightarrow \\nabla_q \\det J \\neq 0$.\n\n";
  for (const auto& g : a.genericity) {
    std::vector<std::string> joints;
    for (const auto& v : g.joints) joints.push_back(variable_tex(v));
    out += "\\subsection*{" + escape(std::string(to_string(g.part))) + " ($" + join(joints, ", ") +
           "$; task " + escape(g.task) + "): " + escape(detail::verdict_phrase(g.verdict)) + "}\n";
    out += escape(detail::genericity_explanation(g)) + "\n";
    out += "\\begin{itemize}\n\\item verdict: \\textbf{" +
           escape(std::string(to_string(g.verdict))) + "}\n";
    if (!g.conditions.empty()) {
      std::vector<std::string> c;
      for (const auto& e : g.conditions) c.push_back(tt(e));
      out += "\\item non-generic if: " + join(c, "; ") + "\n";
    }
    if (const auto d = detail::degenerate_if_shown(g); !d.empty()) {
      std::vector<std::string> c;
      for (const auto& e : d) c.push_back(tt(e));
      out += "\\item assumed away (degenerate): " + join(c, "; ") + "\n";
    }
    if (!g.certificate.empty()) out += "\\item certificate: " + escape(g.certificate) + "\n";
    if (!g.witness.empty()) {
      std::vector<std::string> w;
      for (const auto& [name, value] : detail::ordered_entries(g.witness, a.manipulator.variables))
        w.push_back("$" + variable_tex(name) + "$ = " + tt(value));
      std::string extra;
      if (g.witness_rank)
        extra += "; rank of $J$ there: " + std::to_string(*g.witness_rank);
      else if (g.witness_rank_bounds)
        extra += "; rank of $J$ there between " + std::to_string(g.witness_rank_bounds->first) +
                 " and " + std::to_string(g.witness_rank_bounds->second);
      if (g.witness_inside_limits)
        extra +=
            *g.witness_inside_limits ? "; inside the joint limits" : "; outside the joint limits";
      out +=
          "\\item witness ($\\det J = 0$, $\\nabla \\det J = 0$): " + join(w, ", ") + extra + "\n";
    }
    if (!g.method.empty()) out += "\\item method: " + escape(g.method) + "\n";
    out += "\\end{itemize}\n";
    if (!g.strata.empty()) {
      out += "\\begin{table}[h]\n\\centering\n\\begin{tabular}{rrrl}\n\\toprule\n";
      out += tex_row({"rank $r$", "codim.\\ $(j-r)(k-r)$", "dimension", "found"}) + "\\midrule\n";
      for (const auto& s : g.strata) {
        out += tex_row({std::to_string(s.rank), std::to_string(s.codimension),
                        s.must_be_empty ? std::to_string(s.dimension) + " (must be empty)"
                                        : std::to_string(s.dimension),
                        s.witness_here ? escape(detail::stratum_found(s)) : "---"});
      }
      out += "\\bottomrule\n\\end{tabular}\n\\caption{Rank strata of the " +
             escape(std::string(to_string(g.part))) +
             ": predicted dimensions for a generic map (Pai \\& Leu, Prop.~1).}\n\\end{table}\n\n";
    }
  }
}

void singular_set_section(std::string& out, const Analysis& a) {
  if (!a.singular_set) return;
  const SingularSetReport& s = *a.singular_set;
  out += "\\section{Singular set}\n" + escape(detail::singular_set_summary(s)) + "\n\n";
  out += "\\begin{table}[h]\n\\centering\n\\begin{tabular}{llrrrrlll}\n\\toprule\n";
  out += tex_row({"family", "equations", "dim.", "codim.", "expected", "rank", "real", "in limits",
                  "class"}) +
         "\\midrule\n";
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const auto& c = s.components[i];
    std::vector<std::string> eq;
    for (const auto& e : c.equations) eq.push_back(tt(e));
    out += tex_row(
        {"$F_{" + std::to_string(i + 1) + "}$", join(eq, ", "), std::to_string(c.dimension),
         std::to_string(c.codimension), detail::component_expected_text(c),
         detail::component_rank_text(c), escape(detail::component_real_text(c)),
         escape(detail::component_limits_text(c)), escape(detail::component_class_text(c))});
  }
  out +=
      "\\bottomrule\n\\end{tabular}\n\\caption{Families where $J$ loses rank; expected codimension "
      "$(\\mathrm{rows}-r)(\\mathrm{columns}-r)$ (Pai \\& Leu, Prop.~1).}\n\\end{table}\n";
  out += "\\begin{itemize}\n";
  for (std::size_t i = 0; i < s.components.size(); ++i) {
    const auto& c = s.components[i];
    const std::string w = detail::component_witness_text(c, a.manipulator.variables);
    const std::string l = detail::component_limits_sentence(c, a.manipulator.variables);
    out += "\\item $F_{" + std::to_string(i + 1) + "}$: " + escape(c.meaning) +
           (c.evidence.empty() ? std::string() : " Evidence: " + escape(c.evidence) + ".") +
           (w.empty() ? std::string()
                      : " Witness" + std::string(c.witness_exact ? " (exact)" : "") + ": " + tt(w) +
                            ".") +
           (l.empty() ? std::string() : " " + escape(l) + ".") + " " +
           escape(detail::component_irreducible_sentence(c)) + ".\n";
  }
  if (!s.method.empty()) out += "\\item method: " + escape(s.method) + "\n";
  out += "\\end{itemize}\n\n";
  for (const FamilyPicture& p : a.family_pictures) family_picture(out, a, p);
}

void numeric_section(std::string& out, const Analysis& a, const RenderOptions& options) {
  if (!a.numeric) return;
  const auto& n = *a.numeric;
  out += "\\section{Numeric verification}\n";
  if (detail::numeric_disagrees(n)) {
    out += fmt::format(
        "\\begin{{center}}\\fbox{{\\parbox{{0.9\\textwidth}}{{\\textbf{{The numeric check "
        "disagrees with "
        "the symbolic result:}} {} unexplained near-singular samples, {} spurious factors, {} "
        "unconfirmed factors.}}}}\\end{{center}}\n\n",
        n.unexplained_near_singular, n.spurious_factors, n.unconfirmed_factors);
  }
  for (const auto& note : n.notes) out += "\\textbf{" + escape(note) + "}\n\n";
  out +=
      "\\begin{table}[h]\n\\centering\n\\begin{tabular}{lr}\n\\toprule\nquantity & value "
      "\\\\\n\\midrule\n";
  out += tex_row({"samples", std::to_string(n.samples)});
  out += tex_row({"seed", std::to_string(n.seed)});
  out += tex_row({"near-singular threshold on $\\sigma_{\\min}/\\sigma_{\\max}$",
                  "$" + tex_number(n.near_singular_threshold) + "$"});
  out +=
      tex_row({"distance tolerance to a zero set", "$" + tex_number(n.distance_tolerance) + "$"});
  out +=
      tex_row({"length scale of the translational rows", "$" + tex_number(n.length_scale) + "$"});
  out +=
      tex_row({"smallest $\\sigma_{\\min}/\\sigma_{\\max}$", "$" + tex_number(n.min_sigma) + "$"});
  out += tex_row({"near-singular samples", std::to_string(n.near_singular)});
  out += tex_row({"unexplained near-singular samples",
                  n.unexplained_near_singular > 0
                      ? "\\textbf{" + std::to_string(n.unexplained_near_singular) + "}"
                      : "0"});
  out += tex_row({"spurious factors", n.spurious_factors > 0
                                          ? "\\textbf{" + std::to_string(n.spurious_factors) + "}"
                                          : "0"});
  out += tex_row({"manipulability mean / max", format_number(n.manipulability_mean) + " / " +
                                                   format_number(n.manipulability_max)});
  out += tex_row({"smallest condition number", format_number(n.condition_min)});
  if (options.timings) {
    out += tex_row({"threads", std::to_string(n.threads)});
    out += tex_row({"sampling time (s)", format_number(n.seconds)});
  }
  out +=
      "\\bottomrule\n\\end{tabular}\n\\caption{Numeric verification by SVD "
      "sampling.}\n\\end{table}\n\n";
  if (!n.sigma_histogram.empty()) {
    const long long peak = detail::histogram_peak(n);
    out +=
        "\\begin{table}[h]\n\\centering\n\\begin{tabular}{lrl}\n\\toprule\n$\\sigma_{\\min}/"
        "\\sigma_{\\max}$ & samples & \\\\\n\\midrule\n";
    for (const auto& b : n.sigma_histogram) {
      const double width = 6.0 * static_cast<double>(b.count) / static_cast<double>(peak);
      out += tex_row({"$[" + tex_number(b.lo, 2) + ", " + tex_number(b.hi, 2) + ")$",
                      std::to_string(b.count), fmt::format("\\rule{{{:.2f}cm}}{{1.2ex}}", width)});
    }
    out +=
        "\\bottomrule\n\\end{tabular}\n\\caption{Distribution of the normalised smallest singular "
        "value over the "
        "samples.}\n\\end{table}\n\n";
  }
}

void thresholds_section(std::string& out, const Analysis& a) {
  if (!a.thresholds) return;
  const ThresholdsReport& t = *a.thresholds;
  out += "\\section{Condition-number thresholds}\n";
  if (t.functions.empty()) {
    out += escape(detail::thresholds_empty) + "\n\n";
    return;
  }
  out +=
      "\\begin{table}[h]\n\\centering\n\\begin{tabular}{llrrrr}\n\\toprule\nfunction & distance & "
      "points & "
      "min $\\kappa$ & median $\\kappa$ & max $\\kappa$ \\\\\n\\midrule\n";
  for (std::size_t i = 0; i < t.functions.size(); ++i) {
    const auto& f = t.functions[i];
    const std::string label = detail::factor_label(i);
    const std::string name = "$" + label.substr(0, 1) + "_{" + label.substr(1) + "}$";
    if (f.zero_points == 0) {
      out += tex_row(
          {name, "\\multicolumn{5}{l}{no real point of the zero set found in the joint limits}"});
      continue;
    }
    for (std::size_t k = 0; k < f.rows.size(); ++k) {
      const auto& r = f.rows[k];
      const bool none = r.points == 0;
      out += tex_row({k == 0 ? name : "", "$" + tex_number(r.degrees) + "^\\circ$",
                      std::to_string(r.points), none ? "--" : "$" + tex_number(r.min, 3) + "$",
                      none ? "--" : "$" + tex_number(r.median, 3) + "$",
                      none ? "--" : "$" + tex_number(r.max, 3) + "$"});
    }
  }
  out +=
      "\\bottomrule\n\\end{tabular}\n\\caption{Condition number $\\kappa = "
      "\\sigma_{\\max}/\\sigma_{\\min}$ of $J$ "
      "at a joint-space distance from each singularity function's zero set.}\n\\end{table}\n\n";
  out += escape(detail::thresholds_usage(t)) + "\n\n";
}

void method_section(std::string& out, const Analysis& a, const RenderOptions& options) {
  const auto& d = a.determinant;
  out += "\\section{How it was computed}\n\\begin{itemize}\n";
  out +=
      fmt::format("\\item $\\det J$: Jacobian expressed in frame {}, about {}{}\n", d.frame,
                  escape(d.reference_point.empty() ? "the last frame's origin" : d.reference_point),
                  d.method.empty() ? "." : "; " + escape(d.method));
  for (const auto& g : a.genericity) {
    if (!g.method.empty())
      out += "\\item genericity of the " + escape(std::string(to_string(g.part))) + ": " +
             escape(g.method) + "\n";
  }
  if (a.complete) {
    for (const auto& note : a.notes) out += "\\item note: " + escape(note) + "\n";
  }
  if (options.timings) out += "\\item " + detail::timings_sentence(a.timings) + "\n";
  if (!a.version.empty())
    out += "\\item singscope " + escape(a.version) + ", report schema " + tt(a.schema) + "\n";
  out += "\\end{itemize}\n";
}

}  // namespace

std::string render_latex(const Analysis& a, const RenderOptions& options) {
  std::string out;
  out += "% Singularity report written by singscope.\n";
  out += "\\documentclass[11pt]{article}\n\\usepackage[utf8]{inputenc}\n";
  out +=
      "\\usepackage[margin=2.2cm]{geometry}\n\\usepackage{amsmath,amssymb}\n\\usepackage{booktabs}"
      "\n";
  out += "\\usepackage{pgfplots}\n\\pgfplotsset{compat=1.18}\n\\usepackage[hidelinks]{hyperref}\n";
  out += "\\setlength{\\parindent}{0pt}\n\\setlength{\\parskip}{0.6ex}\n\\allowdisplaybreaks\n";
  out += "\\title{Singularity report: " + escape(a.manipulator.name) +
         "}\n\\author{singscope}\n\\date{}\n";
  out += "\\begin{document}\n\\maketitle\n\n";
  if (!a.complete) {
    out +=
        "\\begin{center}\\fbox{\\parbox{0.9\\textwidth}{\\textbf{Partial analysis:} a limit "
        "stopped part of it. "
        "What is missing:";
    if (!a.notes.empty()) {
      out += "\\begin{itemize}\n";
      for (const auto& note : a.notes) out += "\\item " + escape(note) + "\n";
      out += "\\end{itemize}";
    }
    out += "}}\\end{center}\n\n";
  }
  arm_section(out, a);
  determinant_section(out, a);
  parallel_section(out, a);
  singular_set_section(out, a);
  genericity_section(out, a);
  numeric_section(out, a, options);
  thresholds_section(out, a);
  method_section(out, a, options);
  out += "\\end{document}\n";
  return out;
}

}  // namespace singscope::reports
