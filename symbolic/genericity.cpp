// Pai & Leu's Theorem 2 decided with Groebner bases, elimination and certified real roots
// (genericity.hpp states the method; DESIGN.md item 5 the rules: no verdict without a reason).
#include "symbolic/genericity.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "manipulators/errors.hpp"
#include "symbolic/real_roots.hpp"

namespace singscope::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::numeric;
using GiNaC::symbol;

std::string text_of(const ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

std::string list_text(const std::vector<ex>& polys) {
  std::string text = "{";
  for (std::size_t i = 0; i < polys.size(); ++i) text += (i ? ", " : "") + text_of(polys[i]);
  return text + "}";
}

/// A (cos, sin) pair of the ring.
struct Pair {
  symbol cos, sin;
};

/// Normal form modulo the circle relations: expanded, degree <= 1 in every sin.
ex reduce(const ex& e, const std::vector<Pair>& pairs) {
  ex r = e.expand();
  for (const auto& p : pairs) {
    while (r.degree(p.sin) >= 2) {
      r = r.subs(GiNaC::pow(p.sin, 2) == 1 - GiNaC::pow(p.cos, 2), GiNaC::subs_options::algebraic).expand();
    }
  }
  return r;
}

ex circle(const Pair& p) { return p.cos * p.cos + p.sin * p.sin - 1; }

/// A variable the slicing search may fix: a pair (special angles) or a plain variable.
struct SliceVariable {
  bool pair = false;
  symbol cos, sin;  ///< pair
  symbol plain;     ///< plain
};

/// Outcome of the search for a real zero of an ideal.
struct RealSearch {
  enum class Status { found, none, unknown } status = Status::unknown;
  exmap point;          ///< found: value of every variable
  bool exact = false;   ///< found: point is exact (rational)
  std::string reason;   ///< none: the certificate; unknown: why not decided
  GiNaC::exset exact_coordinates;  ///< found, not exact: the variables whose values are exact
};

RealSearch none_because(std::string reason) {
  RealSearch r;
  r.status = RealSearch::Status::none;
  r.reason = std::move(reason);
  return r;
}
RealSearch unknown_because(std::string reason) {
  RealSearch r;
  r.reason = std::move(reason);
  return r;
}
RealSearch found_at(exmap point, bool exact) {
  RealSearch r;
  r.status = RealSearch::Status::found;
  r.point = std::move(point);
  r.exact = exact;
  return r;
}

bool is_univariate_in(const ex& p, const symbol& x, const std::vector<symbol>& variables) {
  for (const auto& v : variables) {
    if (!v.is_equal(x) && p.has(v)) return false;
  }
  return true;
}

/// Real zero of a zero-dimensional ideal through a rational univariate representation: with
/// the square-free parts of all univariate eliminants added (Seidenberg: the ideal is then
/// radical) and t = sum lambda_i x_i separating, the reduced basis for dp(x) > dp(t) is
/// {a_i x_i - g_i(t), f(t)}, and the real zeros correspond one to one to the real roots of f
/// (Rouillier 1999). Real roots of f are certified by Sturm counting.
RealSearch zero_dimensional_real_point(const std::vector<ex>& generators, const std::vector<symbol>& variables,
                                       const std::vector<ex>& eliminants, Deadline deadline) {
  std::vector<ex> radical = generators;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const ex f = eliminants[i];
    const ex g = GiNaC::gcd(f, f.diff(variables[i]));
    radical.push_back(GiNaC::quo(f, g, variables[i]).expand());
  }
  static const int lambda_sets[5][6] = {{1, 2, 3, 5, 7, 11}, {1, -3, 7, 2, -5, 13}, {3, 1, -4, 1, 5, -9},
                                        {2, 7, 1, -8, 2, 8}, {1, 10, 100, -7, 31, 17}};
  const symbol t("t");
  std::vector<symbol> with_t = variables;
  with_t.push_back(t);
  for (const auto& lambdas : lambda_sets) {
    ex separating = 0;
    for (std::size_t i = 0; i < variables.size(); ++i) separating += lambdas[i % 6] * (i / 6 + 1) * variables[i];
    std::vector<ex> system = radical;
    system.push_back(t - separating);
    const auto basis = groebner_basis(system, with_t, MonomialOrder::elimination, variables.size(), deadline);
    if (basis.size() == 1 && basis.front().is_equal(1)) {
      return none_because("reduced Groebner basis {1}");
    }
    if (basis.size() != variables.size() + 1) continue;
    std::optional<ex> f;
    exmap parametrisation;  // x_i -> g_i(t) / a_i
    bool shape = true;
    for (const auto& b : basis) {
      if (is_univariate_in(b, t, variables)) {
        if (f) shape = false;
        f = b;
        continue;
      }
      int which = -1;
      for (std::size_t i = 0; i < variables.size() && shape; ++i) {
        if (!b.has(variables[i])) continue;
        if (which >= 0 || b.degree(variables[i]) != 1) shape = false;
        which = static_cast<int>(i);
      }
      if (!shape || which < 0) {
        shape = false;
        break;
      }
      const symbol& x = variables[static_cast<std::size_t>(which)];
      const ex a = b.coeff(x, 1);
      if (!GiNaC::is_a<numeric>(a) || parametrisation.count(x)) {
        shape = false;
        break;
      }
      parametrisation[x] = (-(b - a * x) / a).expand();
    }
    if (!shape || !f || parametrisation.size() != variables.size()) continue;
    const auto roots = isolate_real_roots(*f, t);
    if (roots.empty()) {
      return none_because("rational univariate representation with t = " + text_of(separating) + ": " + text_of(*f) +
                  " = 0 has no real root (Sturm count 0)");
    }
    // Prefer a rational root (exact witness), else the first isolated root refined to 1e-45.
    const auto rational = rational_roots(*f, t);
    RealSearch found = found_at({}, !rational.empty());
    numeric t0;
    if (!rational.empty()) {
      t0 = rational.front();
    } else {
      const auto refined = refine_real_root(*f, t, roots.front(), numeric(1, 10).power(45));
      t0 = (refined.lower + refined.upper) / 2;
    }
    for (const auto& [x, g] : parametrisation) {
      found.point[x] = g.subs(t == t0).expand();
      if (!g.has(t)) found.exact_coordinates.insert(x);
    }
    return found;
  }
  return unknown_because("zero-dimensional, but no separating linear form in shape position was found");
}

/// Special values tried when slicing a positive-dimensional set.
std::vector<std::pair<numeric, numeric>> special_angles() { return {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}; }
std::vector<numeric> special_lengths() { return {0, 1, -1, 2}; }

/// A real zero of <generators> in Q[variables], or a certificate that there is none.
RealSearch find_real_point(const std::vector<ex>& generators, const std::vector<symbol>& variables,
                           const std::vector<SliceVariable>& slices, int& budget, Deadline deadline) {
  if (variables.empty()) {
    for (const auto& g : generators) {
      if (!g.expand().is_zero()) return none_because("a nonzero constant");
    }
    return found_at({}, true);
  }
  --budget;
  const auto summary = summarize_ideal(generators, variables, deadline);
  if (summary.dimension < 0) return none_because("reduced Groebner basis {1}");
  // Univariate eliminants: one without real roots (or, for a cos/sin, without roots in
  // [-1, 1]) proves there is no real zero.
  std::vector<ex> eliminants(variables.size(), 0);
  for (std::size_t i = 0; i < variables.size(); ++i) {
    std::vector<symbol> others;
    for (std::size_t j = 0; j < variables.size(); ++j) {
      if (j != i) others.push_back(variables[j]);
    }
    const auto elimination = eliminate(summary.basis, others, {variables[i]}, deadline);
    if (elimination.empty()) continue;
    eliminants[i] = elimination.front();
    const auto roots = isolate_real_roots(eliminants[i], variables[i]);
    bool in_circle = false;
    for (const auto& r : roots) in_circle = in_circle || (r.upper >= -1 && r.lower <= 1);
    bool is_trig = false;
    for (const auto& s : slices) is_trig = is_trig || (s.pair && (s.cos.is_equal(variables[i]) || s.sin.is_equal(variables[i])));
    if (roots.empty() || (is_trig && !in_circle)) {
      return none_because("the ideal contains " + text_of(eliminants[i]) + ", which has no real root" +
                  (roots.empty() ? "" : " in [-1, 1]") + " (Sturm count)");
    }
  }
  if (summary.dimension == 0) return zero_dimensional_real_point(summary.basis, variables, eliminants, deadline);

  // Positive-dimensional: fix one sliceable variable at a special value and recurse.
  for (std::size_t k = 0; k < slices.size() && budget > 0; ++k) {
    const auto& s = slices[k];
    std::vector<SliceVariable> rest(slices.begin(), slices.end());
    rest.erase(rest.begin() + static_cast<long>(k));
    std::vector<exmap> trials;
    if (s.pair) {
      for (const auto& [c, sn] : special_angles()) trials.push_back(exmap{{s.cos, c}, {s.sin, sn}});
    } else {
      for (const auto& v : special_lengths()) trials.push_back(exmap{{s.plain, v}});
    }
    for (const auto& fix : trials) {
      if (budget <= 0) break;
      std::vector<ex> sliced;
      for (const auto& g : summary.basis) sliced.push_back(g.subs(fix).expand());
      std::vector<symbol> remaining;
      for (const auto& v : variables) {
        if (!fix.count(v)) remaining.push_back(v);
      }
      auto result = find_real_point(sliced, remaining, rest, budget, deadline);
      if (result.status == RealSearch::Status::found) {
        for (const auto& [v, value] : fix) {
          result.point[v] = value;
          result.exact_coordinates.insert(v);
        }
        return result;
      }
    }
  }
  return unknown_because("the complex solution set has dimension " + std::to_string(summary.dimension) +
              "; no univariate eliminant without real roots and no real point on special slices was found");
}

std::string angle_text(const numeric& c, const numeric& s) {
  if (c == 1 && s == 0) return "0";
  if (c == 0 && s == 1) return "pi/2";
  if (c == -1 && s == 0) return "pi";
  if (c == 0 && s == -1) return "-pi/2";
  return "atan2(" + text_of(s) + ", " + text_of(c) + ")";
}

long double to_long_double(const numeric& v) { return std::strtold(to_decimal(v, 30).c_str(), nullptr); }

std::string decimal_angle(const numeric& c, const numeric& s) {
  std::ostringstream out;
  out.precision(18);
  out << std::atan2(to_long_double(s), to_long_double(c));
  return out.str();
}

/// Substitutes and checks D = 0 and grad D = 0: exactly, or within 1e-25 for approximations.
bool vanishes_at(const std::vector<ex>& polys, const exmap& point, bool exact) {
  for (const auto& p : polys) {
    const ex v = p.subs(point).expand();
    if (exact) {
      if (!v.is_zero()) return false;
    } else {
      if (!GiNaC::is_a<numeric>(v) || GiNaC::abs(GiNaC::ex_to<numeric>(v)) > numeric(1, 10).power(25)) return false;
    }
  }
  return true;
}

/// An approximate real point with some coordinates near special values (angles 0, ±pi/2, pi;
/// integer lengths): fixes those exactly and solves again for the others. The result, if any,
/// is verified by the caller like any witness; the fixed coordinates become exact.
RealSearch snap_to_special_values(const RealSearch& approximate, const std::vector<ex>& basis,
                                  const std::vector<symbol>& variables, const std::vector<SliceVariable>& slices,
                                  int& budget, Deadline deadline) {
  const numeric close = numeric(1, 10).power(20);
  exmap fix;
  std::vector<SliceVariable> rest;
  auto near = [&](const symbol& x, const numeric& target) {
    const auto it = approximate.point.find(x);
    return it != approximate.point.end() && GiNaC::abs(GiNaC::ex_to<numeric>(it->second) - target) < close;
  };
  for (const auto& sv : slices) {
    bool fixed = false;
    if (sv.pair) {
      for (const auto& [c, sn] : special_angles()) {
        if (!fixed && near(sv.cos, c) && near(sv.sin, sn)) {
          fix[sv.cos] = c;
          fix[sv.sin] = sn;
          fixed = true;
        }
      }
    } else {
      const auto it = approximate.point.find(sv.plain);
      if (it != approximate.point.end()) {
        const numeric v = GiNaC::ex_to<numeric>(it->second);
        const numeric rounded = GiNaC::iquo((v * 2 + 1).numer(), (v * 2 + 1).denom() * 2);
        if (GiNaC::abs(v - rounded) < close) {
          fix[sv.plain] = rounded;
          fixed = true;
        }
      }
    }
    if (!fixed) rest.push_back(sv);
  }
  if (fix.empty()) return approximate;
  std::vector<ex> sliced;
  for (const auto& g : basis) sliced.push_back(g.subs(fix).expand());
  std::vector<symbol> remaining;
  for (const auto& v : variables) {
    if (!fix.count(v)) remaining.push_back(v);
  }
  auto result = find_real_point(sliced, remaining, rest, budget, deadline);
  if (result.status != RealSearch::Status::found) return approximate;
  for (const auto& [v, value] : fix) {
    result.point[v] = value;
    result.exact_coordinates.insert(v);
  }
  return result;
}

/// Fills the witness of `verdict` from a real point of the present joints; absent joints get 0.
void set_witness(Verdict& verdict, const RealSearch& point, const std::vector<GenericityJoint>& joints) {
  verdict.witness_exact = point.exact;
  verdict.witness_point = point.point;
  for (const auto& j : joints) {
    WitnessValue w{j.name, "0", true};
    if (j.type == JointType::revolute) {
      const auto c_it = point.point.find(j.cos);
      const auto s_it = point.point.find(j.sin);
      if (c_it != point.point.end() && s_it != point.point.end()) {
        const numeric c = GiNaC::ex_to<numeric>(c_it->second), s = GiNaC::ex_to<numeric>(s_it->second);
        w.exact = point.exact || (point.exact_coordinates.count(j.cos) && point.exact_coordinates.count(j.sin));
        w.text = w.exact ? angle_text(c, s) : decimal_angle(c, s);
      } else {
        verdict.witness_point[j.cos] = 1;
        verdict.witness_point[j.sin] = 0;
      }
    } else {
      const auto it = point.point.find(j.variable);
      if (it != point.point.end()) {
        const numeric v = GiNaC::ex_to<numeric>(it->second);
        w.exact = point.exact || point.exact_coordinates.count(j.variable);
        w.text = w.exact ? text_of(v) : to_decimal(v, 18);
      } else {
        verdict.witness_point[j.variable] = 0;
      }
    }
    verdict.witness.push_back(w);
  }
}

/// Coefficients of e as a polynomial in the joint symbols (monomial -> coefficient).
std::vector<ex> joint_coefficients(const ex& e, const std::vector<symbol>& joint_symbols) {
  std::map<ex, ex, GiNaC::ex_is_less> by_monomial;
  const ex expanded = e.expand();
  std::vector<ex> terms;
  if (GiNaC::is_a<GiNaC::add>(expanded)) {
    for (const auto& t : expanded) terms.push_back(t);
  } else if (!expanded.is_zero()) {
    terms.push_back(expanded);
  }
  for (const auto& term : terms) {
    ex monomial = 1, rest = term;
    for (const auto& x : joint_symbols) {
      const int d = rest.degree(x);
      if (d > 0) {
        monomial *= GiNaC::pow(x, d);
        rest = rest.coeff(x, d);
      }
    }
    by_monomial[monomial] += rest;
  }
  std::vector<ex> result;
  for (const auto& [m, c] : by_monomial) {
    if (!c.expand().is_zero()) result.push_back(c.expand());
  }
  return result;
}

/// cos and sin of an exact angle: atan(r) and atan2(y, x) through sqrt(1 + r^2) and
/// sqrt(x^2 + y^2) (exact for Pythagorean values), anything else through GiNaC's evaluation.
std::pair<ex, ex> exact_cos_sin(const ex& angle) {
  if (GiNaC::is_the_function<GiNaC::atan_SERIAL>(angle)) {
    const ex r = angle.op(0);
    const ex h = GiNaC::sqrt(1 + r * r);
    return {(1 / h).eval(), (r / h).eval()};
  }
  if (GiNaC::is_the_function<GiNaC::atan2_SERIAL>(angle)) {
    const ex y = angle.op(0), x = angle.op(1);
    const ex h = GiNaC::sqrt(x * x + y * y);
    return {(x / h).eval(), (y / h).eval()};
  }
  return {GiNaC::cos(angle).eval(), GiNaC::sin(angle).eval()};
}

std::string equation(const ex& e) { return text_of(GiNaC::factor(e)) + " = 0"; }

}  // namespace

GenericityJoint GenericityJoint::revolute(std::string name, const symbol& cos, const symbol& sin) {
  GenericityJoint j;
  j.name = std::move(name);
  j.type = JointType::revolute;
  j.cos = cos;
  j.sin = sin;
  return j;
}

GenericityJoint GenericityJoint::prismatic(std::string name, const symbol& variable) {
  GenericityJoint j;
  j.name = std::move(name);
  j.type = JointType::prismatic;
  j.variable = variable;
  return j;
}

GenericityParameter GenericityParameter::plain(std::string name, const GiNaC::symbol& variable,
                                               std::optional<ex> value) {
  GenericityParameter p;
  p.name = std::move(name);
  p.symbol = variable;
  p.value = std::move(value);
  return p;
}

GenericityParameter GenericityParameter::angle_pair(std::string name, const GiNaC::symbol& cos,
                                                    const GiNaC::symbol& sin,
                                                    std::optional<ex> value) {
  GenericityParameter p;
  p.name = std::move(name);
  p.angle = true;
  p.cos = cos;
  p.sin = sin;
  p.value = std::move(value);
  return p;
}

std::string to_string(VerdictKind kind) {
  switch (kind) {
    case VerdictKind::generic: return "generic";
    case VerdictKind::non_generic: return "non-generic";
    case VerdictKind::conditional: return "conditional";
    case VerdictKind::undecided: return "undecided";
  }
  return "undecided";
}

ex trig_derivative(const ex& e, const GenericityJoint& joint) {
  if (joint.type == JointType::revolute) {
    return (-joint.sin * e.diff(joint.cos) + joint.cos * e.diff(joint.sin)).expand();
  }
  return e.diff(joint.variable).expand();
}

std::optional<int> exact_rank_at(const GiNaC::matrix& jacobian, const exmap& at) {
  GiNaC::matrix m(jacobian.rows(), jacobian.cols());
  for (unsigned r = 0; r < jacobian.rows(); ++r) {
    for (unsigned c = 0; c < jacobian.cols(); ++c) {
      const ex v = jacobian(r, c).subs(at).expand();
      if (!GiNaC::is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_rational()) return std::nullopt;
      m(r, c) = v;
    }
  }
  return static_cast<int>(m.rank());
}

Verdict decide_genericity(const ex& determinant, const std::vector<GenericityJoint>& joints,
                          const std::vector<GenericityParameter>& parameters,
                          const std::vector<DeterminantFactor>& factors, const GenericityOptions& options) {
  // Parameters: substitute values, keep the free ones as ring variables.
  exmap values;
  std::vector<Pair> pairs;
  std::vector<symbol> free_parameters;
  std::vector<ex> parameter_circles;
  for (const auto& p : parameters) {
    if (p.value) {
      if (!p.angle) {
        if (!GiNaC::is_a<numeric>(*p.value) || !GiNaC::ex_to<numeric>(*p.value).is_rational()) {
          throw InputError("genericity: parameter " + p.name + " = " + text_of(*p.value) +
                           " is not rational; give an exact rational value or leave it free");
        }
        values[p.symbol] = *p.value;
      } else {
        const auto [c, s] = exact_cos_sin(*p.value);
        if (!GiNaC::is_a<numeric>(c) || !GiNaC::is_a<numeric>(s) || !GiNaC::ex_to<numeric>(c).is_rational() ||
            !GiNaC::ex_to<numeric>(s).is_rational()) {
          throw InputError("genericity: angle " + p.name + " = " + text_of(*p.value) +
                           " has no rational cosine and sine; leave it free (its pair stays a variable)");
        }
        values[p.cos] = c;
        values[p.sin] = s;
      }
    } else if (p.angle) {
      pairs.push_back(Pair{p.cos, p.sin});
      free_parameters.push_back(p.cos);
      free_parameters.push_back(p.sin);
      parameter_circles.push_back(circle(pairs.back()));
    } else {
      free_parameters.push_back(p.symbol);
    }
  }
  std::vector<Pair> joint_pairs;
  for (const auto& j : joints) {
    if (j.type == JointType::revolute) joint_pairs.push_back(Pair{j.cos, j.sin});
  }
  pairs.insert(pairs.end(), joint_pairs.begin(), joint_pairs.end());
  const ex d = reduce(determinant.subs(values), pairs);

  Verdict verdict;
  if (d.is_zero()) {
    verdict.method = "det J vanishes identically: the arm is degenerate and Theorem 2 does not apply";
    verdict.degenerate_if.push_back("always");
    return verdict;
  }
  // Joints that D does not involve have zero derivative: they drop out (any value, witness 0).
  std::vector<GenericityJoint> present;
  std::vector<symbol> joint_symbols;
  std::vector<SliceVariable> slices;
  for (const auto& j : joints) {
    const bool in_d = j.type == JointType::revolute ? (d.has(j.cos) || d.has(j.sin)) : d.has(j.variable);
    if (!in_d) continue;
    present.push_back(j);
    if (j.type == JointType::revolute) {
      joint_symbols.push_back(j.cos);
      joint_symbols.push_back(j.sin);
      slices.push_back(SliceVariable{true, j.cos, j.sin, {}});
    } else {
      joint_symbols.push_back(j.variable);
      SliceVariable s;
      s.plain = j.variable;
      slices.push_back(s);
    }
  }
  if (present.empty()) {
    verdict.kind = VerdictKind::generic;
    verdict.method = "det J is free of the joint variables and not zero: the arm has no singular configuration";
    verdict.certificate = "det J = " + text_of(d);
    return verdict;
  }
  std::vector<ex> system{d};
  std::vector<ex> circles;
  for (const auto& j : present) {
    system.push_back(reduce(trig_derivative(d, j), pairs));
    if (j.type == JointType::revolute) circles.push_back(circle(Pair{j.cos, j.sin}));
  }
  std::vector<ex> equations = system;  // D and grad D, for verifying witnesses
  system.insert(system.end(), circles.begin(), circles.end());
  system.insert(system.end(), parameter_circles.begin(), parameter_circles.end());

  try {
    if (free_parameters.empty()) {
      int budget = options.slice_budget;
      // Structure of the factorisation first: it gives witnesses on small systems.
      std::vector<ex> joint_factors;
      std::vector<int> multiplicities;
      for (const auto& f : factors) {
        const ex g = reduce(f.factor.subs(values), pairs);
        bool has_joint = false;
        for (const auto& x : joint_symbols) has_joint = has_joint || g.has(x);
        if (has_joint) {
          joint_factors.push_back(g);
          multiplicities.push_back(f.multiplicity);
        }
      }
      auto try_structure = [&](const std::vector<ex>& zero_set, const std::string& why) {
        std::vector<ex> sub = zero_set;
        sub.insert(sub.end(), circles.begin(), circles.end());
        auto point = find_real_point(sub, joint_symbols, slices, budget, options.deadline);
        if (point.status != RealSearch::Status::found) return false;
        if (!point.exact) {
          const auto snapped = snap_to_special_values(point, sub, joint_symbols, slices, budget, options.deadline);
          if (vanishes_at(equations, snapped.point, snapped.exact)) point = snapped;
        }
        if (!vanishes_at(equations, point.point, point.exact)) return false;
        verdict.kind = VerdictKind::non_generic;
        verdict.method = why + "; there D = 0 and grad D = 0 (checked by substitution)";
        set_witness(verdict, point, joints);
        return true;
      };
      for (std::size_t i = 0; i < joint_factors.size(); ++i) {
        if (multiplicities[i] >= 2 &&
            try_structure({joint_factors[i]}, "the repeated factor (" + text_of(joint_factors[i]) + ")^" +
                                                  std::to_string(multiplicities[i]) + " has a real zero")) {
          return verdict;
        }
      }
      for (std::size_t i = 0; i < joint_factors.size(); ++i) {
        for (std::size_t k = i + 1; k < joint_factors.size(); ++k) {
          if (try_structure({joint_factors[i], joint_factors[k]}, "the factors " + text_of(joint_factors[i]) +
                                                                    " and " + text_of(joint_factors[k]) +
                                                                    " have a common real zero")) {
            return verdict;
          }
        }
      }
      const auto summary = summarize_ideal(system, joint_symbols, options.deadline);
      if (summary.dimension < 0) {
        verdict.kind = VerdictKind::generic;
        verdict.method = "the reduced Groebner basis of <D, grad D, circle relations> is {1}: no complex point has D = 0 and grad D = 0 (Pai & Leu Thm 2)";
        verdict.certificate = "reduced Groebner basis {1}";
        return verdict;
      }
      auto point = find_real_point(summary.basis, joint_symbols, slices, budget, options.deadline);
      if (point.status == RealSearch::Status::found && !point.exact) {
        const auto snapped = snap_to_special_values(point, summary.basis, joint_symbols, slices, budget, options.deadline);
        if (vanishes_at(equations, snapped.point, snapped.exact)) point = snapped;
      }
      switch (point.status) {
        case RealSearch::Status::none:
          verdict.kind = VerdictKind::generic;
          verdict.method = "the ideal <D, grad D, circle relations> has complex but no real points: " + point.reason;
          verdict.certificate = "reduced Groebner basis " + list_text(summary.basis) + "; " + point.reason;
          return verdict;
        case RealSearch::Status::found:
          if (vanishes_at(equations, point.point, point.exact)) {
            verdict.kind = VerdictKind::non_generic;
            verdict.method = std::string("a real configuration with D = 0 and grad D = 0 was found from the Groebner basis (") +
                             (point.exact ? "exact" : "approximated within 1e-40") + ", checked by substitution)";
            verdict.certificate = "reduced Groebner basis " + list_text(summary.basis);
            set_witness(verdict, point, joints);
            return verdict;
          }
          verdict.method = "a candidate real point failed the substitution check; no verdict";
          return verdict;
        case RealSearch::Status::unknown:
          verdict.method = "undecided: " + point.reason;
          verdict.certificate = "reduced Groebner basis " + list_text(summary.basis);
          return verdict;
      }
      return verdict;
    }

    // Free parameters: degenerate values, then eliminate the joint variables.
    const auto coefficients = joint_coefficients(d, joint_symbols);
    ex content = 0;
    for (const auto& c : coefficients) content = GiNaC::gcd(content, c);
    const bool content_constant = GiNaC::is_a<numeric>(content);
    if (!content_constant) verdict.degenerate_if.push_back(equation(content));
    std::vector<ex> rest_coefficients;
    for (const auto& c : coefficients) rest_coefficients.push_back(GiNaC::normal(c / content).expand());
    std::vector<ex> coefficient_ideal = rest_coefficients;
    coefficient_ideal.insert(coefficient_ideal.end(), parameter_circles.begin(), parameter_circles.end());
    if (!is_unit_ideal(coefficient_ideal, free_parameters, options.deadline)) {
      std::string all;
      for (std::size_t i = 0; i < rest_coefficients.size(); ++i) {
        all += (i ? " and " : "") + equation(rest_coefficients[i]);
      }
      verdict.degenerate_if.push_back(all);
    }
    const symbol y("y");
    std::vector<ex> saturated = system;
    if (!content_constant) saturated.push_back(1 - y * content);
    std::vector<symbol> eliminated = joint_symbols;
    if (!content_constant) eliminated.push_back(y);
    const auto elimination = eliminate(saturated, eliminated, free_parameters, options.deadline);
    if (elimination.size() == 1 && elimination.front().is_equal(1)) {
      verdict.kind = VerdictKind::generic;
      verdict.method = "eliminating the joint variables from <D, grad D, circle relations> (content of D assumed nonzero) gives <1>: generic for every parameter value";
      verdict.certificate = "elimination ideal <1>";
      return verdict;
    }
    if (elimination.empty()) {
      // Non-generic points for every parameter value (over C): look for a witness valid for all.
      std::vector<std::vector<std::pair<symbol, numeric>>> grid{{}};
      for (const auto& j : present) {
        std::vector<std::vector<std::pair<symbol, numeric>>> next;
        for (const auto& g : grid) {
          if (j.type == JointType::revolute) {
            for (const auto& [c, s] : special_angles()) {
              auto h = g;
              h.emplace_back(j.cos, c);
              h.emplace_back(j.sin, s);
              next.push_back(h);
            }
          } else {
            for (const auto& v : special_lengths()) {
              auto h = g;
              h.emplace_back(j.variable, v);
              next.push_back(h);
            }
          }
        }
        grid = std::move(next);
      }
      for (const auto& g : grid) {
        exmap at;
        for (const auto& [x, v] : g) at[x] = v;
        bool all_zero = true;
        for (const auto& e : equations) all_zero = all_zero && reduce(e.subs(at), pairs).is_zero();
        if (!all_zero) continue;
        verdict.kind = VerdictKind::non_generic;
        verdict.method = "eliminating the joint variables gives the zero ideal, and a configuration with D = 0 and grad D = 0 for every parameter value exists (checked by substitution)";
        verdict.certificate = "elimination ideal <0>";
        const RealSearch point = found_at(at, true);
        set_witness(verdict, point, joints);
        return verdict;
      }
      verdict.method = "undecided: eliminating the joint variables gives the zero ideal (complex non-generic points for every parameter value), but no configuration valid for all parameter values was found";
      verdict.certificate = "elimination ideal <0>";
      return verdict;
    }
    // Non-generic parameter values that all make D/h vanish identically are degenerate designs:
    // V(E) is inside V(coefficients of D/h) iff each coefficient k is in rad(E), i.e.
    // 1 ∈ E + <1 - z k> (Rabinowitsch).
    {
      const symbol z("z");
      std::vector<symbol> with_z = free_parameters;
      with_z.push_back(z);
      bool inside = true;
      for (const auto& k : rest_coefficients) {
        if (!inside) break;
        std::vector<ex> test = elimination;
        test.push_back(1 - z * k);
        inside = is_unit_ideal(test, with_z, options.deadline);
      }
      if (inside) {
        verdict.kind = VerdictKind::generic;
        verdict.method = "eliminating the joint variables leaves only parameter values under which det J vanishes identically: every non-degenerate design is generic";
        verdict.certificate = "elimination ideal " + list_text(elimination) + ", whose radical contains every coefficient of D/h";
        return verdict;
      }
    }
    std::vector<ex> conditions;
    for (const auto& e : elimination) {
      bool is_circle = false;
      for (const auto& c : parameter_circles) {
        const ex ratio = GiNaC::normal(e / c);
        is_circle = is_circle || GiNaC::is_a<numeric>(ratio);
      }
      if (!is_circle) conditions.push_back(e);
    }
    for (const auto& c : conditions) verdict.conditions.push_back(equation(c));
    verdict.certificate = "elimination ideal " + list_text(elimination);
    // No real parameter value satisfies the conditions: generic for all real designs.
    std::vector<SliceVariable> parameter_slices;
    for (const auto& p : parameters) {
      if (p.value) continue;
      SliceVariable s;
      if (p.angle) {
        s.pair = true;
        s.cos = p.cos;
        s.sin = p.sin;
      } else {
        s.plain = p.symbol;
      }
      parameter_slices.push_back(s);
    }
    int budget = options.slice_budget;
    std::vector<ex> condition_system = elimination;
    condition_system.insert(condition_system.end(), parameter_circles.begin(), parameter_circles.end());
    const auto real = find_real_point(condition_system, free_parameters, parameter_slices, budget, options.deadline);
    if (real.status == RealSearch::Status::none) {
      verdict.kind = VerdictKind::generic;
      verdict.method = "the parameter conditions for non-genericity have no real solution: " + real.reason;
      verdict.conditions.clear();
      return verdict;
    }
    verdict.kind = VerdictKind::conditional;
    verdict.method = "eliminating the joint variables from <D, grad D, circle relations> (content of D assumed nonzero) leaves equations on the parameters: the family is non-generic only where they hold (Pai & Leu Thm 2)";
    return verdict;
  } catch (const LimitError& e) {
    verdict = Verdict{};
    verdict.method = std::string("undecided: ") + e.what();
    return verdict;
  }
}

}  // namespace singscope::symbolic
