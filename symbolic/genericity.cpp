// Pai & Leu's Theorem 2 decided with Groebner bases, elimination and certified real roots
// (genericity.hpp states the method; the rule: no verdict without a reason).
#include "symbolic/genericity.hpp"

#include "symbolic/certified_rank.hpp"
#include "symbolic/factor_real_zeros.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "manipulators/errors.hpp"
#include "symbolic/expression_text.hpp"
#include "symbolic/number_field.hpp"
#include "symbolic/real_roots.hpp"
#include "symbolic/ring_arithmetic.hpp"

namespace singscope::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::numeric;
using GiNaC::symbol;

/// Reproducible text (GiNaC's own printing orders terms differently from run to run).
std::string text_of(const ex& e) { return to_text(e); }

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
  /// found, not exact: a proved bound on |value - true value| in every coordinate; negative when
  /// the search that made the point did not bound it.
  numeric distance = -1;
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

/// A slice of a system: `fix` substituted into `basis`, and the variables it leaves free.
struct Slice {
  std::vector<ex> generators;
  std::vector<symbol> remaining;
};

Slice slice_at(const std::vector<ex>& basis, const std::vector<symbol>& variables, const exmap& fix) {
  Slice out;
  for (const auto& g : basis) out.generators.push_back(g.subs(fix).expand());
  for (const auto& v : variables)
    if (!fix.count(v)) out.remaining.push_back(v);
  return out;
}

/// A point found on a slice, completed by the slice's own (exact) values.
RealSearch completed(RealSearch result, const exmap& fix) {
  for (const auto& [v, value] : fix) {
    result.point[v] = value;
    result.exact_coordinates.insert(v);
  }
  return result;
}

bool is_univariate_in(const ex& p, const symbol& x, const std::vector<symbol>& variables) {
  for (const auto& v : variables) {
    if (!v.is_equal(x) && p.has(v)) return false;
  }
  return true;
}

/// All real zeros of a zero-dimensional ideal through a rational univariate representation: with
/// the square-free parts of all univariate eliminants added (Seidenberg: the ideal is then
/// radical) and t = sum lambda_i x_i separating, the reduced basis for dp(x) > dp(t) is
/// {a_i x_i - g_i(t), f(t)}, and the real zeros correspond one to one to the real roots of f
/// (Rouillier 1999), certified by Sturm counting. `complete` false: not found, see `reason`;
/// with no real zero, `certificate` says why.
struct AllRealPoints {
  bool complete = false;
  std::vector<RealSearch> points;
  std::string reason;
  std::string certificate;
};
AllRealPoints zero_dimensional_real_points(const std::vector<ex>& generators, const std::vector<symbol>& variables,
                                           const std::vector<ex>& eliminants, Deadline deadline);

/// One real zero of a zero-dimensional ideal (a rational one when there is one), or a proof
/// that there is none (see zero_dimensional_real_points).
RealSearch zero_dimensional_real_point(const std::vector<ex>& generators, const std::vector<symbol>& variables,
                                       const std::vector<ex>& eliminants, Deadline deadline) {
  const AllRealPoints all = zero_dimensional_real_points(generators, variables, eliminants, deadline);
  if (!all.complete) return unknown_because("zero-dimensional, but " + all.reason);
  if (all.points.empty()) return none_because(all.certificate);
  for (const RealSearch& p : all.points)
    if (p.exact) return p;
  return all.points.front();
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
      const Slice sl = slice_at(summary.basis, variables, fix);
      auto result = find_real_point(sl.generators, sl.remaining, rest, budget, deadline);
      if (result.status == RealSearch::Status::found) return completed(std::move(result), fix);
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

// ---- Joint limits: placing witnesses, and deciding whether any non-generic point is inside ----

enum class Placement { inside, outside, unclear };

/// Where a joint value lies relative to its limits: inside within 1e-12 (closed interval),
/// outside by more than 1e-9, else unclear. Revolute values are compared modulo 2 pi.
Placement place(double value, const GenericityJoint& joint) {
  if (!joint.limits) return Placement::inside;
  const auto [lo, hi] = *joint.limits;
  Placement best = Placement::outside;
  const int turns = joint.type == JointType::revolute ? 4 : 0;
  for (int k = -turns; k <= turns; ++k) {
    const double v = value + 2 * std::numbers::pi * k;
    if (v >= lo - 1e-12 && v <= hi + 1e-12) return Placement::inside;
    if (v >= lo - 1e-9 && v <= hi + 1e-9) best = Placement::unclear;
  }
  return best;
}

/// True when the limits do not restrict the joint (none, or a revolute range of at least 2 pi).
bool unrestricted(const GenericityJoint& j) {
  return !j.limits || (j.type == JointType::revolute && j.limits->second - j.limits->first >= 2 * std::numbers::pi - 1e-12);
}

double to_double_value(const ex& e) { return static_cast<double>(to_long_double(GiNaC::ex_to<numeric>(e))); }

/// The joint's value at `point` (atan2 for a pair), if the point fixes it.
std::optional<double> joint_value(const exmap& point, const GenericityJoint& j) {
  if (j.type == JointType::revolute) {
    const auto c = point.find(j.cos), s = point.find(j.sin);
    if (c == point.end() || s == point.end()) return std::nullopt;
    return std::atan2(to_double_value(s->second), to_double_value(c->second));
  }
  const auto v = point.find(j.variable);
  if (v == point.end()) return std::nullopt;
  return to_double_value(v->second);
}

/// The placement of a point of the joints it fixes: inside only if every joint is inside.
Placement place_point(const exmap& point, const std::vector<GenericityJoint>& joints) {
  Placement result = Placement::inside;
  for (const auto& j : joints) {
    const auto v = joint_value(point, j);
    if (!v) continue;
    const Placement p = place(*v, j);
    if (p == Placement::outside) return Placement::outside;
    if (p == Placement::unclear) result = Placement::unclear;
  }
  return result;
}

/// A rational near x (continued-fraction convergent with denominator <= 10^6).
numeric rational_near(double x) {
  const long long scale = 1000000;
  return numeric(static_cast<long>(std::llround(x * scale)), static_cast<long>(scale));
}

/// Exact values of a joint inside its limits to slice at: the special angles (lengths) inside
/// the limits, then points at 1/4, 1/2, 3/4 of the range (a rational tan(q/2) for an angle).
std::vector<exmap> values_inside(const GenericityJoint& j) {
  std::vector<exmap> out;
  if (j.type == JointType::revolute) {
    for (const auto& [c, s] : special_angles()) {
      if (place(std::atan2(s.to_double(), c.to_double()), j) == Placement::inside) out.push_back({{j.cos, c}, {j.sin, s}});
    }
    if (j.limits) {
      for (double f : {0.25, 0.5, 0.75}) {
        const double q = j.limits->first + f * (j.limits->second - j.limits->first);
        if (std::abs(std::cos(q / 2)) < 1e-3) continue;
        const numeric t = rational_near(std::tan(q / 2));
        const numeric c = (1 - t * t) / (1 + t * t), s = 2 * t / (1 + t * t);
        if (place(std::atan2(s.to_double(), c.to_double()), j) == Placement::inside) out.push_back({{j.cos, c}, {j.sin, s}});
      }
    }
  } else {
    for (const auto& v : special_lengths()) {
      if (place(v.to_double(), j) == Placement::inside) out.push_back({{j.variable, v}});
    }
    if (j.limits) {
      for (double f : {0.25, 0.5, 0.75}) {
        const numeric v = rational_near(j.limits->first + f * (j.limits->second - j.limits->first));
        if (place(v.to_double(), j) == Placement::inside) out.push_back({{j.variable, v}});
      }
    }
  }
  return out;
}

AllRealPoints zero_dimensional_real_points(const std::vector<ex>& generators, const std::vector<symbol>& variables,
                                           const std::vector<ex>& eliminants, Deadline deadline) {
  AllRealPoints all;
  std::vector<ex> radical = generators;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (eliminants[i].is_zero()) {
      all.reason = "no univariate eliminant in " + text_of(variables[i]);
      return all;
    }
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
      all.complete = true;
      all.certificate = "reduced Groebner basis {1}";
      return all;
    }
    if (basis.size() != variables.size() + 1) continue;
    std::optional<ex> f;
    exmap parametrisation;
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
    const auto rational = rational_roots(*f, t);
    const auto roots = isolate_real_roots(*f, t);
    if (roots.empty())
      all.certificate = "rational univariate representation with t = " + text_of(separating) + ": " + text_of(*f) +
                        " = 0 has no real root (Sturm count 0)";
    for (const auto& root : roots) {
      numeric t0;
      bool exact = false;
      for (const auto& r : rational) {
        if (r >= root.lower && r <= root.upper) {
          t0 = r;
          exact = true;
        }
      }
      if (!exact) {
        const auto refined = refine_real_root(*f, t, root, numeric(1, 10).power(45));
        t0 = (refined.lower + refined.upper) / 2;
      }
      RealSearch point = found_at({}, exact);
      point.distance = 0;
      for (const auto& [x, g] : parametrisation) {
        point.point[x] = g.subs(t == t0).expand();
        if (!g.has(t)) point.exact_coordinates.insert(x);
        // |t* - t0| <= half the refined interval's width; x = g(t) moves by at most this much.
        if (!exact) {
          const auto moved = polynomial_perturbation(g, GiNaC::exmap{{t, t0}}, numeric(1, 2) * numeric(1, 10).power(45));
          point.distance = moved ? std::max(point.distance, *moved) : numeric(-1);
          if (!moved) break;
        }
      }
      all.points.push_back(point);
    }
    all.complete = true;
    return all;
  }
  all.reason = "no separating linear form in shape position was found";
  return all;
}

/// Eliminant of each variable (0 where the elimination ideal is zero).
std::vector<ex> univariate_eliminants(const std::vector<ex>& basis, const std::vector<symbol>& variables,
                                      Deadline deadline) {
  std::vector<ex> eliminants(variables.size(), 0);
  for (std::size_t i = 0; i < variables.size(); ++i) {
    std::vector<symbol> others;
    for (std::size_t j = 0; j < variables.size(); ++j) {
      if (j != i) others.push_back(variables[j]);
    }
    const auto elimination = eliminate(basis, others, {variables[i]}, deadline);
    if (!elimination.empty()) eliminants[i] = elimination.front();
  }
  return eliminants;
}

/// Approximate real roots of p (refined to 1e-30).
std::vector<double> real_root_values(const ex& p, const symbol& x) {
  std::vector<double> out;
  for (auto r : isolate_real_roots(p, x)) {
    if (!r.exact()) r = refine_real_root(p, x, r, numeric(1, 10).power(30));
    out.push_back(to_double_value((r.lower + r.upper) / 2));
  }
  return out;
}

/// A real zero of <generators> inside the limits of `joints` (those whose symbols are among
/// `variables`), or the proof that none is inside, or why that is unknown. Zero-dimensional:
/// every real zero is enumerated. Positive-dimensional: a joint whose projection (the real roots
/// of its eliminants) lies wholly outside its limits proves there is none; else slices at exact
/// values inside the limits are searched.
RealSearch real_point_inside(const std::vector<ex>& generators, const std::vector<symbol>& variables,
                             const std::vector<GenericityJoint>& joints, int& budget, Deadline deadline) {
  --budget;
  const auto summary = summarize_ideal(generators, variables, deadline);
  if (summary.dimension < 0) return none_because("no complex point at all (basis {1})");
  std::vector<GenericityJoint> here;  // joints still variable
  for (const auto& j : joints) {
    for (const auto& v : variables) {
      if (v.is_equal(j.type == JointType::revolute ? j.cos : j.variable)) here.push_back(j);
    }
  }
  const auto eliminants = univariate_eliminants(summary.basis, variables, deadline);
  auto index_of = [&](const symbol& x) {
    for (std::size_t i = 0; i < variables.size(); ++i) {
      if (variables[i].is_equal(x)) return i;
    }
    return variables.size();
  };
  if (summary.dimension == 0) {
    const auto all = zero_dimensional_real_points(summary.basis, variables, eliminants, deadline);
    if (!all.complete) return unknown_because("zero-dimensional, but " + all.reason);
    std::optional<RealSearch> best;
    bool unclear = false;
    for (const auto& p : all.points) {
      const Placement where = place_point(p.point, here);
      if (where == Placement::unclear) unclear = true;
      if (where == Placement::inside && (!best || (p.exact && !best->exact))) best = p;
    }
    if (best) return *best;
    if (unclear) return unknown_because("a real point lies within 1e-9 of a joint limit");
    return none_because("all " + std::to_string(all.points.size()) +
                        " real points of the zero-dimensional set were enumerated (rational univariate representation, Sturm isolation) and lie outside the limits");
  }
  // Projections: candidate values of each limited joint.
  for (const auto& j : here) {
    if (unrestricted(j)) continue;
    std::vector<double> candidates;
    bool known = false;
    if (j.type == JointType::revolute) {
      const ex& fc = eliminants[index_of(j.cos)];
      const ex& fs = eliminants[index_of(j.sin)];
      if (!fc.is_zero()) {
        known = true;
        for (double r : real_root_values(fc, j.cos)) {
          if (r < -1 - 1e-12 || r > 1 + 1e-12) continue;
          const double a = std::acos(std::max(-1.0, std::min(1.0, r)));
          candidates.push_back(a);
          candidates.push_back(-a);
        }
      } else if (!fs.is_zero()) {
        known = true;
        for (double r : real_root_values(fs, j.sin)) {
          if (r < -1 - 1e-12 || r > 1 + 1e-12) continue;
          const double a = std::asin(std::max(-1.0, std::min(1.0, r)));
          candidates.push_back(a);
          candidates.push_back(std::numbers::pi - a);
        }
      }
    } else {
      const ex& f = eliminants[index_of(j.variable)];
      if (!f.is_zero()) {
        known = true;
        candidates = real_root_values(f, j.variable);
      }
    }
    if (!known) continue;
    bool all_outside = true;
    for (double v : candidates) all_outside = all_outside && place(v, j) == Placement::outside;
    if (all_outside) {
      const ex& f = j.type == JointType::revolute
                        ? (eliminants[index_of(j.cos)].is_zero() ? eliminants[index_of(j.sin)] : eliminants[index_of(j.cos)])
                        : eliminants[index_of(j.variable)];
      std::ostringstream range;
      range << "[" << j.limits->first << ", " << j.limits->second << "]";
      return none_because("on every real point " + j.name + " is a root of " + text_of(GiNaC::factor(f)) +
                          ", and all of them lie outside its limits " + range.str());
    }
  }
  // Slices at exact values inside the limits.
  for (const auto& j : here) {
    for (const auto& fix : values_inside(j)) {
      if (budget <= 0) break;
      const Slice sl = slice_at(summary.basis, variables, fix);
      RealSearch result;
      if (sl.remaining.empty()) {
        bool zero = true;
        for (const auto& g : sl.generators) zero = zero && g.is_zero();
        if (!zero) continue;
        result = found_at({}, true);
      } else {
        std::vector<GenericityJoint> rest;
        for (const auto& k : here) {
          if (k.name != j.name) rest.push_back(k);
        }
        result = real_point_inside(sl.generators, sl.remaining, rest, budget, deadline);
      }
      if (result.status == RealSearch::Status::found) return completed(std::move(result), fix);
    }
  }
  return unknown_because("the non-generic set has dimension " + std::to_string(summary.dimension) +
                         " and no joint's projection excludes the limits; no point inside them was found on slices");
}

/// A value inside the joint's limits for a joint the determinant does not involve (any value
/// is a witness): 0 when allowed, else a special angle or an exact point inside.
exmap free_joint_value(const GenericityJoint& j) {
  const auto inside = values_inside(j);
  if (!inside.empty()) {
    for (const auto& v : inside) {
      const auto it = v.find(j.type == JointType::revolute ? j.sin : j.variable);
      if (it != v.end() && it->second.is_zero() &&
          (j.type != JointType::revolute || v.at(j.cos).is_equal(1))) return v;
    }
    return inside.front();
  }
  if (j.type == JointType::revolute) return {{j.cos, 1}, {j.sin, 0}};
  return {{j.variable, 0}};
}

/// An approximate real point with some coordinates near special values (angles 0, ±pi/2, pi;
/// integer lengths): fixes those exactly and solves again for the others. The result, if any,
/// is verified by the caller like any witness; the fixed coordinates become exact.
RealSearch snap_to_special_values(const RealSearch& approximate, const std::vector<ex>& basis,
                                  const std::vector<symbol>& variables, const std::vector<SliceVariable>& slices,
                                  int& budget, Deadline deadline,
                                  const std::vector<GenericityJoint>* inside_of = nullptr) {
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
  const Slice sl = slice_at(basis, variables, fix);
  auto result = inside_of ? real_point_inside(sl.generators, sl.remaining, *inside_of, budget, deadline)
                          : find_real_point(sl.generators, sl.remaining, rest, budget, deadline);
  if (result.status != RealSearch::Status::found) return approximate;
  return completed(std::move(result), fix);
}

/// Fills the witness of `verdict` from a real point of the present joints; joints absent from D
/// (any value is a witness) get 0, or an exact value inside their limits when 0 is not.
void set_witness(Verdict& verdict, const RealSearch& point, const std::vector<GenericityJoint>& joints) {
  verdict.witness.clear();
  verdict.witness_exact = point.exact;
  verdict.witness_point = point.point;
  verdict.witness_distance = point.exact ? numeric(0) : point.distance;
  for (const auto& j : joints) {
    WitnessValue w{j.name, "0", true};
    if (j.type == JointType::revolute) {
      const auto c_it = point.point.find(j.cos);
      const auto s_it = point.point.find(j.sin);
      if (c_it != point.point.end() && s_it != point.point.end()) {
        const numeric c = GiNaC::ex_to<numeric>(c_it->second), s = GiNaC::ex_to<numeric>(s_it->second);
        w.exact = point.exact || (point.exact_coordinates.count(j.cos) && point.exact_coordinates.count(j.sin));
        w.text = w.exact ? angle_text(c, s) : decimal_angle(c, s);
        w.value = std::atan2(to_double_value(s), to_double_value(c));
      } else {
        const exmap any = free_joint_value(j);
        const numeric c = GiNaC::ex_to<numeric>(any.at(j.cos)), s = GiNaC::ex_to<numeric>(any.at(j.sin));
        verdict.witness_point[j.cos] = c;
        verdict.witness_point[j.sin] = s;
        w.text = angle_text(c, s);
        w.value = std::atan2(to_double_value(s), to_double_value(c));
      }
    } else {
      const auto it = point.point.find(j.variable);
      if (it != point.point.end()) {
        const numeric v = GiNaC::ex_to<numeric>(it->second);
        w.exact = point.exact || point.exact_coordinates.count(j.variable);
        w.text = w.exact ? text_of(v) : to_decimal(v, 18);
        w.value = to_double_value(v);
      } else {
        const exmap any = free_joint_value(j);
        verdict.witness_point[j.variable] = any.at(j.variable);
        w.text = text_of(any.at(j.variable));
        w.value = to_double_value(any.at(j.variable));
      }
    }
    verdict.witness.push_back(w);
  }
}

/// Settles Verdict::witness_inside_limits for a non-generic verdict: keeps a witness inside the
/// limits; else (when `search`) looks for a real point of V(system) inside them, verified on
/// `equations` (D and grad D), or proves there is none.
void settle_limits(Verdict& verdict, const std::vector<ex>& system, const std::vector<ex>& equations,
                   const std::vector<symbol>& joint_symbols, const std::vector<GenericityJoint>& present,
                   const std::vector<GenericityJoint>& joints, bool search, Deadline deadline) {
  bool any_limits = false, restricting = false;
  for (const auto& j : joints) {
    any_limits = any_limits || j.limits.has_value();
    restricting = restricting || !unrestricted(j);
  }
  if (!any_limits) return;
  if (!restricting) {
    verdict.witness_inside_limits = true;
    verdict.limits_method = "no joint limit excludes any configuration";
    return;
  }
  if (place_point(verdict.witness_point, present) == Placement::inside) {
    verdict.witness_inside_limits = true;
    verdict.limits_method = "the witness lies inside the joint limits";
    return;
  }
  if (!search) {
    verdict.limits_method = "the witness (valid for every parameter value) lies outside the joint limits; other non-generic points were not examined";
    return;
  }
  try {
    int budget = 48;
    RealSearch point = real_point_inside(system, joint_symbols, present, budget, deadline);
    if (point.status == RealSearch::Status::found && !point.exact) {
      std::vector<SliceVariable> slices;
      for (const auto& j : present) {
        SliceVariable sv;
        sv.pair = j.type == JointType::revolute;
        sv.cos = j.cos;
        sv.sin = j.sin;
        sv.plain = j.variable;
        slices.push_back(sv);
      }
      const auto snapped = snap_to_special_values(point, system, joint_symbols, slices, budget, deadline, &present);
      if (snapped.status == RealSearch::Status::found && vanishes_at(equations, snapped.point, snapped.exact) &&
          place_point(snapped.point, present) == Placement::inside) {
        point = snapped;
      }
    }
    switch (point.status) {
      case RealSearch::Status::found:
        if (!vanishes_at(equations, point.point, point.exact) || place_point(point.point, present) != Placement::inside) {
          verdict.limits_method = "a candidate point inside the joint limits failed the substitution check; whether one exists is undecided";
          return;
        }
        set_witness(verdict, point, joints);
        verdict.witness_inside_limits = true;
        verdict.limits_method = "the first witness found lay outside the joint limits; this one, a real point of V(D, grad D) inside them, replaced it (checked by substitution)";
        return;
      case RealSearch::Status::none:
        verdict.witness_inside_limits = false;
        verdict.limits_method = "no real point of V(D, grad D) lies inside the joint limits: " + point.reason;
        return;
      case RealSearch::Status::unknown:
        verdict.limits_method = "whether a non-generic point lies inside the joint limits is undecided: " + point.reason;
        return;
    }
  } catch (const LimitError& e) {
    verdict.limits_method = std::string("whether a non-generic point lies inside the joint limits is undecided: ") + e.what();
  }
}

/// One piece of a parameter zero set as text: its generators minus those implied by the others
/// and the angle relations, each "g = 0", joined by " and ".
std::string piece_text(const std::vector<ex>& piece, const std::vector<ex>& circles, const std::vector<symbol>& variables,
                       Deadline deadline) {
  std::vector<ex> kept = piece;
  // Try to drop the longest generators first, so that "cos(alpha2) = 0" stays rather than
  // "sin(alpha2)^2 - 1 = 0".
  std::stable_sort(kept.begin(), kept.end(), [](const ex& a, const ex& b) {
    return a.nops() != b.nops() ? a.nops() > b.nops() : text_of(a).size() > text_of(b).size();
  });
  for (std::size_t i = 0; i < kept.size();) {
    std::vector<ex> others = circles;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      if (k != i) others.push_back(kept[k]);
    }
    if (in_radical(kept[i], others, variables, deadline)) {
      kept.erase(kept.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
  std::string text;
  for (const auto& g : kept) text += (text.empty() ? "" : " and ") + text_of(GiNaC::factor(g)) + " = 0";
  return text;
}

/// The pieces of V(generators) (zero_set_pieces, angle pairs kept whole), each with the angle
/// relations added back.
std::vector<std::vector<ex>> parameter_pieces(const std::vector<ex>& generators, const std::vector<ex>& circles,
                                              const std::vector<symbol>& variables, const std::vector<Pair>& angle_pairs,
                                              Deadline deadline) {
  std::vector<ex> all = generators;
  all.insert(all.end(), circles.begin(), circles.end());
  std::vector<std::vector<symbol>> keep;
  for (const auto& p : angle_pairs) keep.push_back({p.cos, p.sin});
  return zero_set_pieces(all, variables, keep, deadline);
}

/// The distinct non-constant irreducible factors of e.
std::vector<ex> distinct_factors(const ex& e) {
  const ex f = GiNaC::factor(e.expand());
  std::vector<ex> operands;
  if (GiNaC::is_a<GiNaC::mul>(f)) {
    for (const auto& op : f) operands.push_back(op);
  } else {
    operands.push_back(f);
  }
  std::vector<ex> out;
  for (auto op : operands) {
    if (GiNaC::is_a<GiNaC::power>(op)) op = op.op(0);
    if (!GiNaC::is_a<numeric>(op)) out.push_back(op);
  }
  // GiNaC's operand order changes from one process to the next; the printed order does not.
  std::sort(out.begin(), out.end(), [](const ex& a, const ex& b) { return to_text(a) < to_text(b); });
  return out;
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

/// Why the Groebner stage is not attempted under options.max_groebner_terms, or nullopt.
std::optional<std::string> groebner_work_limit(const ex& D, const GenericityOptions& options) {
  if (!options.max_groebner_terms) return std::nullopt;
  const ex expanded = D.expand();
  const std::size_t terms = GiNaC::is_a<GiNaC::add>(expanded) ? expanded.nops() : 1;
  if (terms <= *options.max_groebner_terms) return std::nullopt;
  return "undecided: no witness from the factors of det J, and det J has " + std::to_string(terms) +
         " terms, more than the " + std::to_string(*options.max_groebner_terms) +
         " up to which the Groebner stage is attempted (a work limit on the input, the same on every machine)";
}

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

namespace {

/// The verdict for an input outside the exact test's reach: Groebner bases and real-root
/// certificates here are over Q, so an irrational constant leaves the design undecided.
Verdict over_q_only(const std::string& why) {
  Verdict v;
  v.method = "undecided: " + why + ", and the exact test works over the rationals; give rational values "
             "(decimals are exact), or name the constant as a parameter without a value to get the family's conditions";
  return v;
}

/// The first atom of e that is neither a symbol nor a rational number (for the message).
std::string first_irrational(const ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    const ex& x = *it;
    if (GiNaC::is_a<GiNaC::symbol>(x) || GiNaC::is_a<GiNaC::add>(x) || GiNaC::is_a<GiNaC::mul>(x)) continue;
    if (GiNaC::is_a<numeric>(x) && x.info(GiNaC::info_flags::rational)) continue;
    if (GiNaC::is_a<GiNaC::power>(x) && x.op(1).info(GiNaC::info_flags::nonnegint)) continue;
    return text_of(x);
  }
  return text_of(e);
}

}  // namespace

namespace {

Verdict decide_without_offsets(const ex& determinant, const std::vector<GenericityJoint>& joints,
                               const std::vector<GenericityParameter>& parameters,
                               const std::vector<DeterminantFactor>& factors, const GenericityOptions& options) {
  // Parameters: substitute values, keep the free ones as ring variables.
  // Algebraic values (sqrt(3)/2, a length sqrt(0.2845^2 + 0.0535^2)) are polynomials in the
  // square-root atoms r_i of a real number field (number_field.hpp).
  exmap values;
  RadicalField field;
  std::vector<Pair> pairs;
  std::vector<symbol> free_parameters;
  std::vector<ex> parameter_circles;
  std::vector<std::string> transcendental;  // angles kept as named constants
  // Lindemann-Weierstrass: cos x is transcendental for algebraic x != 0 (0.3 rad, sqrt(2) rad),
  // so such an angle satisfies no polynomial equation in (cos x, sin x) but the circle's. When
  // the only free parameter is one such angle, a family condition that is a proper algebraic
  // subset of its circle cannot hold for the design.
  bool lindemann = true;
  for (const auto& p : parameters) {
    if (p.value && !p.angle) {
      const auto v = field.embed(*p.value);
      if (!v) return over_q_only("parameter " + p.name + " = " + text_of(*p.value) + " is not an algebraic number in square roots");
      values[p.symbol] = *v;
      continue;
    }
    std::optional<std::pair<ex, ex>> cs;
    if (p.value) {
      if (const auto exact = algebraic_cos_sin(*p.value)) {
        const auto c = field.embed(exact->first), s = field.embed(exact->second);
        if (c && s) cs = std::pair<ex, ex>{*c, *s};
      }
      if (!cs) {
        transcendental.push_back(p.name);
        lindemann = lindemann && is_radical_expression(p.value->expand()) && !p.value->is_zero();
      }
    } else {
      lindemann = false;  // a parameter without a value: the family's verdict is the answer
    }
    if (cs) {
      values[p.cos] = cs->first;
      values[p.sin] = cs->second;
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
  // Over the field: each atom r_i = sqrt(b_i) becomes y_i^2 with y_i real and y_i^4 = b_i(y^2),
  // so that the real points of the ideal are exactly those of this real embedding (r_i > 0); the
  // y_i join the unknowns (never sliced, eliminated with the joints in the family test).
  const ex d_field = reduce(field.reduce(determinant.subs(values)), pairs);
  exmap atom_as_square;
  std::vector<symbol> roots;
  const std::vector<std::size_t> used_atoms = field.atoms_in(d_field);
  for (std::size_t i : used_atoms) {
    const auto& a = field.atoms()[i];
    // Named so that printed certificates read back: (3^(1/4))^2 is sqrt(3).
    const std::string b = to_text(field.to_radicals(a.radicand));
    const bool integer = a.radicand.info(GiNaC::info_flags::posint);
    roots.emplace_back("(" + (integer ? b : "(" + b + ")") + "^(1/4))");
    atom_as_square[a.symbol] = GiNaC::pow(roots.back(), 2);
  }
  std::vector<ex> field_relations;
  for (std::size_t i = 0; i < roots.size(); ++i)
    field_relations.push_back(
        (GiNaC::pow(roots[i], 4) - field.atoms()[used_atoms[i]].radicand.subs(atom_as_square)).expand());
  const ex d = d_field.subs(atom_as_square).expand();
  if (!polynomial_over_q(d)) return over_q_only("det J has the constant " + first_irrational(d));

  Verdict verdict;
  if (!used_atoms.empty()) verdict.field = field.name_of(used_atoms);
  if (!used_atoms.empty() && options.max_groebner_terms) {
    // A work limit, counted on the input: the corank-1 ideal of an arm with 4 or more joints
    // already has up to 2n variables; each square root adds one of degree 4 (an xArm-like arm
    // with one root ran for minutes).
    verdict.method = "undecided: the corank-1 test over the number field " + verdict.field +
                     " is not attempted (work limit: each square root adds a variable of degree 4 to an ideal "
                     "that already has up to 2n variables)";
    return verdict;
  }
  for (const auto& name : transcendental) verdict.named_constants.push_back(name);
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
  joint_symbols.insert(joint_symbols.end(), roots.begin(), roots.end());
  std::vector<ex> system{d};
  std::vector<ex> circles = field_relations;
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
        const ex g = reduce(field.reduce(f.factor.subs(values)), pairs).subs(atom_as_square).expand();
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
        if (options.settle_limits) settle_limits(verdict, system, equations, joint_symbols, present, joints, true, options.deadline);
        return true;
      };
      for (std::size_t i = 0; i < joint_factors.size(); ++i) {
        if (multiplicities[i] >= 2 &&
            try_structure({joint_factors[i]}, "the repeated factor (" + text_of(joint_factors[i]) + ")^" +
                                                  std::to_string(multiplicities[i]) + " has a real zero")) {
          return verdict;
        }
      }
      // Pairs of factors, the smallest first (their common zeros are found fastest and are
      // most often exact, e.g. sin(q3) = sin(q5) = 0 rather than a shoulder factor).
      std::vector<std::pair<std::size_t, std::size_t>> factor_pairs;
      for (std::size_t i = 0; i < joint_factors.size(); ++i) {
        for (std::size_t k = i + 1; k < joint_factors.size(); ++k) factor_pairs.emplace_back(i, k);
      }
      auto size_of = [&](const std::pair<std::size_t, std::size_t>& p) {
        return text_of(joint_factors[p.first]).size() + text_of(joint_factors[p.second]).size();
      };
      std::stable_sort(factor_pairs.begin(), factor_pairs.end(),
                       [&](const auto& x, const auto& y) { return size_of(x) < size_of(y); });
      for (const auto& [i, k] : factor_pairs) {
        if (try_structure({joint_factors[i], joint_factors[k]}, "the factors " + text_of(joint_factors[i]) +
                                                                  " and " + text_of(joint_factors[k]) +
                                                                  " have a common real zero")) {
          return verdict;
        }
      }
      if (const auto too_big = groebner_work_limit(d, options)) {
        verdict.kind = VerdictKind::undecided;
        verdict.method = *too_big;
        return verdict;
      }
      const auto summary = summarize_ideal(system, joint_symbols, options.deadline);
      if (summary.dimension < 0) {
        verdict.kind = VerdictKind::generic;
        verdict.method = "the reduced Groebner basis of <D, grad D, circle relations> is {1}: no complex point has D = 0 and grad D = 0 (Pai & Leu Thm 2; the corank-1 test for any number of joints)";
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
            if (options.settle_limits) settle_limits(verdict, system, equations, joint_symbols, present, joints, true, options.deadline);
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
    std::vector<Pair> angle_pairs(pairs.begin(), pairs.end() - static_cast<long>(joint_pairs.size()));
    // Degenerate designs, as alternatives: each factor of the content, then each piece of the
    // zero set of the coefficients of D/h not already inside V(content).
    const std::vector<ex> content_factors = content_constant ? std::vector<ex>{} : distinct_factors(content);
    for (const auto& f : content_factors) verdict.degenerate_if.push_back(text_of(f) + " = 0");
    std::vector<ex> rest_coefficients;
    for (const auto& c : coefficients) rest_coefficients.push_back(GiNaC::normal(c / content).expand());
    for (const auto& piece : parameter_pieces(rest_coefficients, parameter_circles, free_parameters, angle_pairs, options.deadline)) {
      bool covered = false;
      for (const auto& f : content_factors) covered = covered || in_radical(f, piece, free_parameters, options.deadline);
      if (!covered) verdict.degenerate_if.push_back(piece_text(piece, parameter_circles, free_parameters, options.deadline));
    }
    std::sort(verdict.degenerate_if.begin(), verdict.degenerate_if.end());  // as the conditions below
    if (const auto too_big = groebner_work_limit(d, options)) {
      verdict.kind = VerdictKind::undecided;
      verdict.method = *too_big;
      return verdict;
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
    // An elimination ideal inside the angle relations is the zero ideal on the parameter circles.
    bool only_circles = !elimination.empty() && !angle_pairs.empty();
    for (const auto& g : elimination) only_circles = only_circles && reduce(g, angle_pairs).is_zero();
    if (elimination.empty() || only_circles) {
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
        if (options.settle_limits) settle_limits(verdict, system, equations, joint_symbols, present, joints, false, options.deadline);
        return verdict;
      }
      verdict.method = "undecided: eliminating the joint variables gives the zero ideal (complex non-generic points for every parameter value), but no configuration valid for all parameter values was found";
      verdict.certificate = "elimination ideal <0>";
      return verdict;
    }
    // The pieces of V(E): a piece on which every coefficient of D/h vanishes holds degenerate
    // designs only (k ∈ rad P for every coefficient k, Rabinowitsch), and a piece without real
    // points holds no real design; the others are the conditions.
    verdict.certificate = "elimination ideal " + list_text(elimination);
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
    int degenerate_pieces = 0, unreal_pieces = 0;
    std::string unreal_reason;
    for (const auto& piece : parameter_pieces(elimination, parameter_circles, free_parameters, angle_pairs, options.deadline)) {
      bool degenerate = true;
      for (const auto& k : rest_coefficients) degenerate = degenerate && in_radical(k, piece, free_parameters, options.deadline);
      if (degenerate) {
        ++degenerate_pieces;
        continue;
      }
      int budget = options.slice_budget;
      const auto real = find_real_point(piece, free_parameters, parameter_slices, budget, options.deadline);
      if (real.status == RealSearch::Status::none) {
        ++unreal_pieces;
        unreal_reason = real.reason;
        continue;
      }
      verdict.conditions.push_back(piece_text(piece, parameter_circles, free_parameters, options.deadline));
    }
    // The pieces come in an order that follows GiNaC's hash values, which vary between runs.
    std::sort(verdict.conditions.begin(), verdict.conditions.end());
    if (verdict.conditions.empty()) {
      verdict.kind = VerdictKind::generic;
      verdict.method = std::string("eliminating the joint variables from <D, grad D, circle relations> leaves parameter values ") +
                       (unreal_pieces == 0 ? "under which det J vanishes identically only"
                                           : (degenerate_pieces == 0 ? "without real solutions only (" + unreal_reason + ")"
                                                                     : "that are degenerate or not real only (" + unreal_reason + ")")) +
                       ": every non-degenerate real design is generic";
      return verdict;
    }
    verdict.kind = VerdictKind::conditional;
    verdict.method = "eliminating the joint variables from <D, grad D, circle relations> (content of D assumed nonzero) leaves equations on the parameters: the family is non-generic only where they hold (Pai & Leu Thm 2)";
    // One angle only: two rational angles (0.3, 0.7) have algebraically dependent cosines.
    if (lindemann && transcendental.size() == 1) {
      std::string names;
      for (const auto& n : transcendental) names += (names.empty() ? "" : ", ") + n;
      verdict.kind = VerdictKind::generic;
      verdict.method += "; the angle(s) " + names +
                        " are algebraic numbers of radians, so their cosines are transcendental "
                        "(Lindemann-Weierstrass) and satisfy none of these equations, nor those of degenerate_if: "
                        "the design is generic";
      verdict.certificate = "family " + verdict.certificate + "; Lindemann-Weierstrass for " + names;
    }
    return verdict;
  } catch (const LimitError& e) {
    verdict = Verdict{};
    verdict.method = std::string("undecided: ") + e.what();
    return verdict;
  }
}

/// A constant angle that enters D only through q_k + theta (a DH theta offset of joint k).
struct Offset {
  std::size_t joint;  ///< index into the joints
  GenericityParameter angle;
};

/// Shifts a witness of the offset-free D (in q' = q + theta) back to q = q' - theta.
void shift_back(Verdict& v, const std::vector<Offset>& offsets, const std::vector<GenericityJoint>& joints) {
  for (const Offset& o : offsets) {
    const GenericityJoint& j = joints[o.joint];
    const ex theta = *o.angle.value;
    auto w = std::find_if(v.witness.begin(), v.witness.end(), [&](const WitnessValue& x) { return x.joint == j.name; });
    if (w == v.witness.end()) continue;
    const auto c_it = v.witness_point.find(j.cos), s_it = v.witness_point.find(j.sin);
    if (c_it == v.witness_point.end() || s_it == v.witness_point.end()) continue;
    const ex c1 = c_it->second, s1 = s_it->second;
    if (w->exact) {
      const ex angle = c1.is_equal(1) && s1.is_zero()    ? ex(0)
                       : c1.is_zero() && s1.is_equal(1)  ? GiNaC::Pi / 2
                       : c1.is_equal(-1) && s1.is_zero() ? ex(GiNaC::Pi)
                       : c1.is_zero() && s1.is_equal(-1) ? -GiNaC::Pi / 2
                                                         : ex(GiNaC::atan2(s1, c1));
      w->text = text_of((angle - theta).expand());
    }
    w->value -= GiNaC::ex_to<numeric>(GiNaC::evalf(theta)).to_double();
    // cos(q' - theta), sin(q' - theta): exact when theta's cosine and sine are rational.
    const auto cs = algebraic_cos_sin(theta);
    const bool rational = cs && cs->first.info(GiNaC::info_flags::rational) && cs->second.info(GiNaC::info_flags::rational);
    const ex ct = rational ? cs->first : GiNaC::evalf(GiNaC::cos(theta)), st = rational ? cs->second : GiNaC::evalf(GiNaC::sin(theta));
    const ex c = c1 * ct + s1 * st, s = s1 * ct - c1 * st;
    v.witness_point[j.cos] = rational ? c.expand() : GiNaC::evalf(c);
    v.witness_point[j.sin] = rational ? s.expand() : GiNaC::evalf(s);
    if (!rational) v.witness_exact = false;
    // A rotation by a rational (cos, sin) moves an error d in (c1, s1) by at most 2d.
    if (!rational) v.witness_distance = -1;
    else if (v.witness_distance > 0) v.witness_distance *= 2;
  }
}

}  // namespace

Verdict decide_genericity(const ex& determinant, const std::vector<GenericityJoint>& joints,
                          const std::vector<GenericityParameter>& parameters,
                          const std::vector<DeterminantFactor>& factors, const GenericityOptions& options) {
  // A constant angle theta that D contains only through some q_k + theta (a DH offset) is removed
  // by the reparametrisation q_k' = q_k + theta: the verdict then holds for every theta (0.3 rad
  // included, whose cosine is not algebraic), the witness moves back by -theta exactly, and the
  // joint limits move by +theta.
  std::vector<Pair> pairs;
  for (const auto& p : parameters)
    if (p.angle) pairs.push_back(Pair{p.cos, p.sin});
  for (const auto& j : joints)
    if (j.type == JointType::revolute) pairs.push_back(Pair{j.cos, j.sin});
  ex d = determinant;
  std::vector<GenericityJoint> shifted_joints = joints;
  std::vector<GenericityParameter> rest;
  std::vector<Offset> offsets;
  std::vector<bool> used(joints.size(), false);
  for (const auto& p : parameters) {
    bool removed = false;
    if (p.angle && (d.has(p.cos) || d.has(p.sin))) {
      for (std::size_t k = 0; k < joints.size() && !removed; ++k) {
        const GenericityJoint& j = joints[k];
        if (used[k] || j.type != JointType::revolute || !(d.has(j.cos) || d.has(j.sin))) continue;
        const exmap rotate{{j.cos, j.cos * p.cos + j.sin * p.sin}, {j.sin, j.sin * p.cos - j.cos * p.sin}};
        const ex moved = reduce(d.subs(rotate), pairs);
        if (moved.has(p.cos) || moved.has(p.sin)) continue;
        d = moved;
        used[k] = removed = true;
        offsets.push_back(Offset{k, p});
        auto& limits = shifted_joints[k].limits;
        if (limits && p.value) {
          const double t = GiNaC::ex_to<numeric>(GiNaC::evalf(*p.value)).to_double();
          limits = std::pair{limits->first + t, limits->second + t};
        } else {
          limits.reset();
        }
      }
    }
    if (!removed) rest.push_back(p);
  }
  if (offsets.empty()) return decide_without_offsets(determinant, joints, parameters, factors, options);
  // Quick-witness factors: those that lost the offset too (the others would not divide D').
  std::vector<DeterminantFactor> shifted_factors;
  for (const auto& f : factors) {
    ex g = f.factor;
    for (const Offset& o : offsets) {
      const GenericityJoint& j = joints[o.joint];
      g = reduce(g.subs(exmap{{j.cos, j.cos * o.angle.cos + j.sin * o.angle.sin},
                              {j.sin, j.sin * o.angle.cos - j.cos * o.angle.sin}}),
                 pairs);
    }
    bool clean = true;
    for (const Offset& o : offsets) clean = clean && !g.has(o.angle.cos) && !g.has(o.angle.sin);
    if (clean) shifted_factors.push_back({g, f.multiplicity});
  }
  Verdict v = decide_without_offsets(d, shifted_joints, rest, shifted_factors, options);
  std::string names;
  for (const Offset& o : offsets) {
    names += (names.empty() ? "" : ", ") + joints[o.joint].name + " + " + o.angle.name;
    if (!o.angle.value) continue;
    v.named_constants.erase(std::remove(v.named_constants.begin(), v.named_constants.end(), o.angle.name),
                            v.named_constants.end());
  }
  bool valued = true;
  for (const Offset& o : offsets) valued = valued && o.angle.value.has_value();
  if (valued && v.kind == VerdictKind::non_generic) shift_back(v, offsets, joints);
  v.method += "; det J depends on " + names + " only, so the constant offset was removed (q' = q + offset) and "
              "the verdict holds for every value of it";
  return v;
}

RealZeroSearch search_real_zero(const std::vector<ex>& generators, const std::vector<symbol>& variables,
                                const std::vector<std::pair<symbol, symbol>>& pairs, int budget,
                                Deadline deadline) {
  std::vector<SliceVariable> slices;
  for (const auto& [c, s] : pairs) slices.push_back(SliceVariable{true, c, s, {}});
  for (const auto& v : variables) {
    const bool in_pair = std::any_of(pairs.begin(), pairs.end(), [&](const auto& p) {
      return p.first.is_equal(v) || p.second.is_equal(v);
    });
    if (!in_pair) slices.push_back(SliceVariable{false, {}, {}, v});
  }
  const RealSearch r = find_real_point(generators, variables, slices, budget, deadline);
  RealZeroSearch out;
  out.status = r.status == RealSearch::Status::found  ? RealZeroSearch::Status::found
               : r.status == RealSearch::Status::none ? RealZeroSearch::Status::none
                                                      : RealZeroSearch::Status::unknown;
  out.reason = r.reason;
  out.point = r.point;
  out.exact = r.exact;
  return out;
}

}  // namespace singscope::symbolic
