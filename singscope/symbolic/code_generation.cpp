// Header generation for `singscope codegen` (see code_generation.hpp).
#include "singscope/symbolic/code_generation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/symbolic/numeric_form.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::symbolic {

namespace {

// A polynomial over the code's variables (c1, s1, c2, ..., q3 for a prismatic joint 3): exponent
// vector -> coefficient, in a fixed order so the generated text is the same in every run.
using Poly = std::map<std::vector<int>, double>;

struct Variables {
  std::vector<GiNaC::symbol> symbols;
  std::vector<std::string> names;        ///< c1, s1, q3, ...
  std::vector<std::string> initialiser;  ///< "cos(q[0])" (the std:: is added for C++)
  std::vector<int> partner;              ///< index of the paired variable (sin for cos), -1
};

Variables variables_of(const manipulators::Chain& chain, const TrigRing& ring) {
  Variables v;
  for (int j = 0; j < ring.joints(); ++j) {
    const std::string k = std::to_string(j + 1), arg = "q[" + std::to_string(j) + "]";
    if (const TrigVariable* p = ring.joint_pair(j)) {
      const int at = static_cast<int>(v.symbols.size());
      v.symbols.push_back(p->cos), v.names.push_back("c" + k),
          v.initialiser.push_back("cos(" + arg + ")"), v.partner.push_back(at + 1);
      v.symbols.push_back(p->sin), v.names.push_back("s" + k),
          v.initialiser.push_back("sin(" + arg + ")"), v.partner.push_back(at);
    } else {
      v.symbols.push_back(*ring.joint_plain(j)), v.names.push_back("q" + k),
          v.initialiser.push_back(arg), v.partner.push_back(-1);
    }
  }
  (void)chain;
  return v;
}

// The ring element e with parameters and constant angles replaced by their values.
Poly to_poly(const GiNaC::ex& e, const manipulators::Chain& chain, const TrigRing& ring,
             const Variables& vars) {
  const GiNaC::ex x = ring.normal_form(e).subs(design_values(ring, chain)).expand();
  GiNaC::exvector terms;
  if (GiNaC::is_a<GiNaC::add>(x))
    terms.assign(x.begin(), x.end());
  else if (!x.is_zero())
    terms.push_back(x);
  Poly p;
  for (const GiNaC::ex& t : terms) {
    std::vector<int> exponents(vars.symbols.size(), 0);
    GiNaC::ex rest = t;
    for (std::size_t i = 0; i < vars.symbols.size(); ++i) {
      exponents[i] = t.degree(vars.symbols[i]);
      rest = rest.subs(GiNaC::exmap{{vars.symbols[i], 1}});
    }
    const GiNaC::ex c = GiNaC::evalf(rest);
    if (!GiNaC::is_a<GiNaC::numeric>(c) || !GiNaC::ex_to<GiNaC::numeric>(c).is_real()) {
      throw InputError("cannot generate code for " + manipulators::to_expression_string(e) +
                       ": give every parameter a value");
    }
    const double v = GiNaC::ex_to<GiNaC::numeric>(c).to_double();
    if (v != 0) p[exponents] += v;
  }
  for (auto it = p.begin(); it != p.end();) it = it->second == 0 ? p.erase(it) : std::next(it);
  return p;
}

std::string literal(double v) {
  std::string s = fmt::format("{:.17g}", v);
  if (s.find_first_of(".einf") == std::string::npos) s += ".0";
  return s;
}

// One function body: temporaries in order of creation, shared by every output of the function.
class Body {
 public:
  explicit Body(const Variables& vars) : vars_(vars), used_(vars.names.size(), false) {}

  std::string emit(const Poly& p) {
    if (p.empty()) return "0.0";
    if (p.begin()->second < 0) {  // share p and -p
      Poly minus;
      for (const auto& [e, c] : p) minus[e] = -c;
      return "(-" + emit(minus) + ")";
    }
    if (p.size() == 1) return term(p.begin()->first, p.begin()->second);
    if (const auto it = cache_.find(p); it != cache_.end()) return it->second;
    // The variable in most terms: p = v * quotient + rest (nested Horner form).
    std::size_t best = 0, best_count = 0;
    for (std::size_t i = 0; i < vars_.names.size(); ++i) {
      std::size_t count = 0;
      for (const auto& [e, c] : p) count += e[i] > 0;
      if (count > best_count) best = i, best_count = count;
    }
    std::string rhs;
    if (best_count <= 1) {  // no shared variable: a plain sum of terms
      for (const auto& [e, c] : p) rhs += (rhs.empty() ? "" : " + ") + term(e, c);
    } else {
      Poly quotient, rest;
      for (const auto& [e, c] : p) {
        if (e[best] > 0) {
          auto d = e;
          --d[best];
          quotient[d] += c;
        } else {
          rest[e] += c;
        }
      }
      used_[best] = true;
      rhs = emit(quotient) + " * " + vars_.names[best];
      if (!rest.empty()) rhs += " + " + emit(rest);
    }
    const std::string name = "t" + std::to_string(temporaries_++);
    lines_.push_back("const double " + name + " = " + rhs + ";");
    cache_.emplace(p, name);
    return name;
  }

  void add_line(std::string line) { lines_.push_back(std::move(line)); }

  // The body with the joint variables it uses declared first (a cosine and a sine together).
  std::string text(TargetLanguage language) const {
    std::string out;
    const std::string ns = language == TargetLanguage::cpp ? "std::" : "";
    for (std::size_t i = 0; i < vars_.names.size(); ++i) {
      if (!used_[i]) continue;
      std::string init = vars_.initialiser[i];
      if (vars_.partner[i] >= 0) init = ns + init;
      out += "  const double " + vars_.names[i] + " = " + init + ";\n";
    }
    for (const auto& l : lines_) out += "  " + l + "\n";
    return out;
  }

 private:
  std::string term(const std::vector<int>& e, double c) {
    std::string m;
    for (std::size_t i = 0; i < e.size(); ++i)
      for (int k = 0; k < e[i]; ++k) {
        m += (m.empty() ? "" : " * ") + vars_.names[i];
        used_[i] = true;
      }
    if (m.empty()) return c < 0 ? "(" + literal(c) + ")" : literal(c);
    if (c == 1) return m;
    if (c == -1) return "(-" + m + ")";
    return c < 0 ? "(" + literal(c) + " * " + m + ")" : literal(c) + " * " + m;
  }

  const Variables& vars_;
  std::vector<bool> used_;
  std::vector<std::string> lines_;
  std::map<Poly, std::string> cache_;
  int temporaries_ = 0;
};

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string sanitise_identifier(const std::string& text) {
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u))
      out += static_cast<char>(std::tolower(u));
    else if (out.empty() || out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  while (!out.empty() && out.front() == '_') out.erase(out.begin());
  if (out.empty()) out = "arm";
  if (std::isdigit(static_cast<unsigned char>(out.front()))) out = "_" + out;
  return out;
}

std::string generate_header(const CodeGenerationInput& in, TargetLanguage language,
                            const std::string& name) {
  const manipulators::Chain& chain = *in.chain;
  const TrigRing& ring = *in.ring;
  const Variables vars = variables_of(chain, ring);
  const std::size_t rows = in.jacobian.size(), n = static_cast<std::size_t>(ring.joints()),
                    nf = in.functions.size();
  std::vector<Poly> jac, fun, grad;
  for (const auto& row : in.jacobian)
    for (const GiNaC::ex& e : row) jac.push_back(to_poly(e, chain, ring, vars));
  for (const GiNaC::ex& f : in.functions) {
    fun.push_back(to_poly(f, chain, ring, vars));
    for (std::size_t j = 0; j < n; ++j)
      grad.push_back(to_poly(ring.d_dq(f, static_cast<int>(j)), chain, ring, vars));
  }
  const bool cpp = language == TargetLanguage::cpp;
  const std::string sqrt_ = cpp ? "std::sqrt" : "sqrt", fabs_ = cpp ? "std::fabs" : "fabs",
                    huge = "HUGE_VAL";
  auto assign = [](Body& b, const std::string& array, const std::vector<Poly>& polys) {
    for (std::size_t k = 0; k < polys.size(); ++k)
      b.add_line(fmt::format("{}[{}] = {};", array, k, b.emit(polys[k])));
  };
  auto distances = [&](Body& b, const std::string& s, const std::string& g) {
    for (std::size_t i = 0; i < nf; ++i) {
      std::string sum;
      for (std::size_t j = 0; j < n; ++j)
        sum +=
            fmt::format("{}{}[{}] * {}[{}]", sum.empty() ? "" : " + ", g, i * n + j, g, i * n + j);
      b.add_line(
          fmt::format("{{ const double gg = {}; d[{}] = gg > 0 ? {}({}[{}]) / {}(gg) : ({}[{}] == "
                      "0 ? 0.0 : {}); }}",
                      sum, i, fabs_, s, i, sqrt_, s, i, huge));
    }
  };
  // Function bodies.
  Body bj(vars), bs(vars), bg(vars), bd(vars), ball(vars);
  assign(bj, "J", jac);
  assign(bs, "s", fun);
  assign(bg, "g", grad);
  bd.add_line(fmt::format("double s[{}], g[{}];", nf, nf * n));
  assign(bd, "s", fun);
  assign(bd, "g", grad);
  distances(bd, "s", "g");
  assign(ball, "J", jac);
  assign(ball, "s", fun);
  assign(ball, "g", grad);
  distances(ball, "s", "g");

  const std::string p = cpp ? "" : name + "_";  // C prefix
  const std::string kj = cpp ? "kJoints" : std::to_string(n),
                    kr = cpp ? "kRows" : std::to_string(rows),
                    kf = cpp ? "kFunctions" : std::to_string(nf);
  const std::string fn = cpp ? "inline void " : "static inline void ";
  std::string out;
  out += fmt::format(
      "// Generated by singscope codegen from the arm \"{}\"; regenerate rather than edit.\n"
      "// J(q): geometric Jacobian in the base frame about the end point, rows {},\n"
      "// row-major; lengths in the arm file's own unit (metres for a URDF that follows its\n"
      "// convention), angles in radians, so a condition number of J depends on the length\n"
      "// unit. s_i(q): the singularity functions\n"
      "// (det J = constant * prod s_i^m_i); their gradients g[i * joints + j] = d s_i / d q_j;\n"
      "// d_i = |s_i| / |grad s_i|, the first-order distance from the singular set s_i = 0\n"
      "// (radians); grad s_i points to where s_i grows, sign(s_i) grad s_i away from s_i = 0.\n",
      chain.name, [&] {
        std::string r;
        for (const auto& x : in.row_names) r += (r.empty() ? "" : " ") + x;
        return r;
      }());
  if (rows != n)
    out += fmt::format(
        "// J is {}x{}, not square: there is no det J. The s_i ({} here) are the factors common "
        "to\n"
        "// all maximal minors, the singular set's codimension-one families; the families of\n"
        "// higher codimension have no such function, and manipulability(q) = sqrt(det({})),\n"
        "// which vanishes on the whole singular set, covers them.\n",
        rows, n, nf, rows < n ? "J J^T" : "J^T J");
  std::string urdf_names;
  for (const manipulators::Joint& j : chain.joints)
    if (j.origin_axis && !j.origin_axis->name.empty())
      urdf_names +=
          fmt::format("{}{} = {}", urdf_names.empty() ? "" : ", ", j.variable, j.origin_axis->name);
  if (!urdf_names.empty()) out += "// Joints (URDF): " + urdf_names + ".\n";
  std::string fnames, jnames, rnames;
  for (const auto& f : in.function_names) fnames += (fnames.empty() ? "" : ", ") + quoted(f);
  for (const manipulators::Joint& j : chain.joints)
    jnames += (jnames.empty() ? "" : ", ") + quoted(j.variable);
  for (const auto& r : in.row_names) rnames += (rnames.empty() ? "" : ", ") + quoted(r);
  if (cpp) {
    out += "#pragma once\n\n#include <cmath>\n\nnamespace " + name + " {\n\n";
    out += fmt::format("constexpr int kJoints = {}, kRows = {}, kFunctions = {};\n", n, rows, nf);
    if (nf > 0) out += "constexpr const char* kFunctionNames[kFunctions] = {" + fnames + "};\n";
    out += "constexpr const char* kJointNames[kJoints] = {" + jnames + "};\n";
    out += "constexpr const char* kRowNames[kRows] = {" + rnames + "};\n\n";
  } else {
    const std::string guard = [&] {
      std::string g;
      for (char c : name) g += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      return g + "_SINGSCOPE_H";
    }();
    out += "#ifndef " + guard + "\n#define " + guard + "\n\n#include <math.h>\n\n";
    out += fmt::format("enum {{ {0}joints = {1}, {0}rows = {2}, {0}functions = {3} }};\n\n", p, n,
                       rows, nf);
    auto name_function = [&](const std::string& what, const std::string& list, std::size_t count) {
      out += fmt::format(
          "/* The name of {0} i (0-based), or 0 when i is out of range. */\nstatic inline const "
          "char* {1}{0}_name(int "
          "i) {{\n  static const char* const names[{2}] = {{{3}}};\n  return i >= 0 && i < {2} ? "
          "names[i] : 0;\n}}\n\n",
          what, p, count, list);
    };
    if (nf > 0) name_function("function", fnames, nf);
    name_function("joint", jnames, n);
    name_function("row", rnames, rows);
  }
  auto function = [&](const std::string& comment, const std::string& signature, const Body& b) {
    out += comment + fn + p + signature + " {\n  (void)q;\n" + b.text(language) + "}\n\n";
  };
  const std::string c0 = cpp ? "/// " : "/* ", c1 = cpp ? "\n" : " */\n";
  function(c0 + "J(q), row-major: J[r * joints + j]." + c1,
           fmt::format("jacobian(const double q[{}], double J[{}])", kj,
                       cpp ? "kRows * kJoints" : std::to_string(rows * n)),
           bj);
  if (nf > 0) {
    function(c0 + "s_i(q) for every singularity function." + c1,
             fmt::format("singularity_functions(const double q[{}], double s[{}])", kj, kf), bs);
    function(c0 + "g[i * joints + j] = d s_i / d q_j." + c1,
             fmt::format("singularity_gradients(const double q[{}], double g[{}])", kj,
                         cpp ? "kFunctions * kJoints" : std::to_string(nf * n)),
             bg);
    function(c0 +
                 "d_i = |s_i| / |grad s_i| (0 on the singular set; HUGE_VAL where the gradient "
                 "vanishes)." +
                 c1,
             fmt::format("singularity_distances(const double q[{}], double d[{}])", kj, kf), bd);
    function(
        c0 + "Everything at once, sharing the sines, cosines and common terms." + c1,
        fmt::format("evaluate(const double q[{0}], double J[{1}], double s[{2}], double g[{3}], "
                    "double d[{2}])",
                    kj, cpp ? "kRows * kJoints" : std::to_string(rows * n), kf,
                    cpp ? "kFunctions * kJoints" : std::to_string(nf * n)),
        ball);
  }
  if (in.gram_measure) {
    // sqrt(det G), G = J J^T (rows < joints) or J^T J: the product of the singular values.
    const std::size_t m = std::min(rows, n);
    const std::string J = cpp ? "kRows * kJoints" : std::to_string(rows * n);
    const std::string entry =
        rows < n ? "J[i * {n} + k] * J[j * {n} + k]" : "J[k * {n} + i] * J[k * {n} + j]";
    const std::string sum_over = std::to_string(rows < n ? n : rows);
    std::string body = fmt::format(
        "  double J[{}];\n  double G[{}];\n  double det = 1.0;\n  int i, j, k, c, p;\n", J, m * m);
    body += "  " + p + "jacobian(q, J);\n";
    body += fmt::format(
        "  for (i = 0; i < {0}; ++i)\n    for (j = 0; j < {0}; ++j) {{\n      double t = 0.0;\n"
        "      for (k = 0; k < {1}; ++k) t += {2};\n      G[i * {0} + j] = t;\n    }}\n",
        m, sum_over, fmt::format(fmt::runtime(entry), fmt::arg("n", n)));
    body += fmt::format(
        "  for (c = 0; c < {0}; ++c) {{\n    p = c;\n    for (i = c + 1; i < {0}; ++i)\n"
        "      if ({1}(G[i * {0} + c]) > {1}(G[p * {0} + c])) p = i;\n"
        "    if (G[p * {0} + c] == 0.0) return 0.0;\n"
        "    if (p != c) {{\n      for (k = 0; k < {0}; ++k) {{\n        const double t = G[c * "
        "{0} + k];\n"
        "        G[c * {0} + k] = G[p * {0} + k];\n        G[p * {0} + k] = t;\n      }}\n      "
        "det = -det;\n    }}\n"
        "    det *= G[c * {0} + c];\n    for (i = c + 1; i < {0}; ++i) {{\n"
        "      const double f = G[i * {0} + c] / G[c * {0} + c];\n"
        "      for (k = c; k < {0}; ++k) G[i * {0} + k] -= f * G[c * {0} + k];\n    }}\n  }}\n"
        "  return det > 0.0 ? {2}(det) : 0.0;\n",
        m, fabs_, sqrt_);
    const std::string mid = cpp ? "\n/// " : "\n   ";
    out += c0 + std::string(rows < n ? "sqrt(det(J J^T))" : "sqrt(det(J^T J))") +
           ": the product of J's singular values (Yoshikawa's" + mid +
           "manipulability), zero exactly on the singular set. From J without an SVD (Gaussian" +
           mid + "elimination on the Gram matrix), so it resolves sigma_min down to about 1e-8" +
           mid + "sigma_max. Units mix the file's length unit and radians." + c1 +
           (cpp ? "inline double " : "static inline double ") + p +
           fmt::format("manipulability(const double q[{}]) {{\n", kj) + body + "}\n\n";
  }
  out += cpp ? "}  // namespace " + name + "\n" : "#endif\n";
  return out;
}

}  // namespace singscope::symbolic
