// Pai & Leu's Theorem 2, the dispatcher: parameter values and number fields substituted, DH
// offsets removed by reparametrisation, the corank-1 system prepared (corank_one_system.hpp) and
// handed to the design or the family procedure (genericity.hpp states the method).
#include "singscope/symbolic/genericity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/symbolic/corank_one_system.hpp"
#include "singscope/symbolic/enclosures.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/interval_genericity.hpp"
#include "singscope/symbolic/number_field.hpp"
#include "singscope/symbolic/real_roots.hpp"
#include "singscope/symbolic/ring_arithmetic.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::numeric;
using GiNaC::symbol;

/// Reproducible text (GiNaC's own printing orders terms differently from run to run).

}  // namespace

std::string list_text(const std::vector<ex>& polys) {
  std::string text = "{";
  for (std::size_t i = 0; i < polys.size(); ++i) text += (i ? ", " : "") + to_text(polys[i]);
  return text + "}";
}

/// Why the Groebner stage is not attempted under options.max_groebner_terms, or nullopt.
std::optional<std::string> groebner_work_limit(const ex& D, const GenericityOptions& options) {
  if (!options.max_groebner_terms) return std::nullopt;
  const ex expanded = D.expand();
  const std::size_t terms = GiNaC::is_a<GiNaC::add>(expanded) ? expanded.nops() : 1;
  if (terms <= *options.max_groebner_terms) return std::nullopt;
  return "undecided: no witness from the factors of det J, and det J has " + std::to_string(terms) +
         " terms, more than the " + std::to_string(*options.max_groebner_terms) +
         " up to which the Groebner stage is attempted (a work limit on the input, the same on "
         "every machine)";
}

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
  v.method = "undecided: " + why +
             ", and the exact test works over the rationals and their square roots; give lengths "
             "as rationals or decimals (both are read exactly) and angles exactly (60deg, pi/3), "
             "or name the constant as a parameter without a value to get the family's conditions";
  return v;
}

/// The first atom of e that is neither a symbol nor a rational number (for the message).
ex first_irrational(const ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    const ex& x = *it;
    if (GiNaC::is_a<GiNaC::symbol>(x) || GiNaC::is_a<GiNaC::add>(x) || GiNaC::is_a<GiNaC::mul>(x))
      continue;
    if (GiNaC::is_a<numeric>(x) && x.info(GiNaC::info_flags::rational)) continue;
    if (GiNaC::is_a<GiNaC::power>(x) && x.op(1).info(GiNaC::info_flags::nonnegint)) continue;
    return x;
  }
  return e;
}

/// The constant angle whose cosine or sine `atom` holds when that cosine is not algebraic (a 0.3
/// rad twist): as a named constant of `parameters`, or as sin(0.3) left in a length expression.
std::optional<ex> transcendental_angle_in(const ex& atom,
                                          const std::vector<GenericityParameter>& parameters,
                                          const std::vector<std::string>& transcendental) {
  for (const auto& p : parameters) {
    if (!p.angle || !p.value ||
        std::find(transcendental.begin(), transcendental.end(), p.name) == transcendental.end())
      continue;
    if (atom.has(p.cos) || atom.has(p.sin) || atom.has(GiNaC::cos(*p.value)) ||
        atom.has(GiNaC::sin(*p.value)))
      return *p.value;
  }
  for (auto it = atom.preorder_begin(); it != atom.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::function>(*it) || it->nops() != 1) continue;
    const std::string name = GiNaC::ex_to<GiNaC::function>(*it).get_name();
    const ex angle = it->op(0);
    if ((name == "sin" || name == "cos") && GiNaC::is_a<numeric>(GiNaC::evalf(angle)) &&
        !algebraic_cos_sin(angle))
      return angle;
  }
  return std::nullopt;
}

/// Why D is not a polynomial over Q when the culprit `atom` involves a constant angle without an
/// algebraic cosine: the real reason and the fix, or nullopt for another culprit.
std::optional<std::string> transcendental_angle_reason(
    const ex& atom, const std::vector<GenericityParameter>& parameters,
    const std::vector<std::string>& transcendental) {
  const auto value = transcendental_angle_in(atom, parameters, transcendental);
  if (!value) return std::nullopt;
  const bool divides =
      GiNaC::is_a<GiNaC::power>(atom) && atom.op(1).info(GiNaC::info_flags::negative);
  const std::string angle = manipulators::to_decimal_string(*value, 12);
  // The nearest whole degree, when the decimal is within 0.01 degree of it (1.0472: 60deg).
  const double degrees = GiNaC::ex_to<numeric>(GiNaC::evalf(*value * 180 / GiNaC::Pi)).to_double();
  const double whole = std::round(degrees);
  const std::string example =
      std::abs(degrees - whole) < 0.01 && whole != 0
          ? manipulators::short_number(whole, 6) + "deg, if that is what " + angle + " stands for"
          : "60deg or pi/3";
  // Lindemann-Weierstrass: cos x and sin x are transcendental for a rational x != 0.
  const bool rational = value->info(GiNaC::info_flags::rational);
  return "det J " + std::string(divides ? "divides by " : "has ") +
         to_text(divides ? GiNaC::pow(atom.op(0), -atom.op(1)) : atom) + ": the angle " + angle +
         " rad has " +
         (rational ? "no algebraic cosine and sine (they are transcendental)"
                   : "no cosine and sine in square roots") +
         ", so they enter as named constants and det J is not a polynomial in them over the "
         "rationals, which the exact test needs; an exact angle such as " +
         example +
         ", makes the field exact, or name the angle as a parameter without a value to get the "
         "family's conditions";
}

}  // namespace

namespace {

/// Box evaluations allowed to the interval test: a 3R arm's generic design is proved in a few
/// thousand; the bound keeps a design with a common real zero (where boxes never clear) to about a
/// second.
constexpr std::size_t kIntervalBoxes = 200000;

/// The interval test (interval_genericity.hpp) of the design over its revolute joints' torus,
/// or nullopt where it does not apply (a prismatic joint: no compact range; square-root variables).
std::optional<IntervalCertificate> interval_test(
    const CorankOneSystem& s, const std::map<ex, Interval, GiNaC::ex_is_less>& enclosed) {
  std::vector<AnglePair> joint_pairs;
  for (const auto& j : s.present) {
    if (j.type != JointType::revolute) return std::nullopt;
    joint_pairs.push_back(AnglePair{j.cos, j.sin});
  }
  if (2 * joint_pairs.size() != s.joint_symbols.size()) return std::nullopt;
  const std::vector<ex> gradient(s.equations.begin() + 1, s.equations.end());
  return certify_no_common_zero(s.d, gradient, joint_pairs, enclosed, kIntervalBoxes);
}

std::string names_of(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// The generic verdict proved by the interval test.
Verdict proved_by_intervals(const IntervalCertificate& c, const CorankOneSystem& s, Verdict v) {
  v.kind = VerdictKind::generic;
  v.method = "certified by interval arithmetic: " + std::to_string(c.boxes) +
             " boxes covering every joint angle in [-pi, pi] each exclude D = 0 or some dD/dq = 0, "
             "with the cosine "
             "and sine of " +
             names_of(s.transcendental) +
             " enclosed (outward-rounded double intervals: a proof, computed numerically, where "
             "the exact test "
             "needs algebraic cosines)";
  v.certificate = "interval subdivision, " + std::to_string(c.boxes) + " boxes";
  v.named_constants.clear();  // the verdict is the design's, not the family's over these angles
  return v;
}

/// Why the interval test did not settle the design, appended to an undecided verdict.
void add_interval_reason(Verdict& v, const IntervalCertificate& c, const CorankOneSystem& s) {
  std::string near;
  for (std::size_t i = 0; i < c.near.size(); ++i) {
    near += (i ? ", " : "") + s.present[i].name + " = " + manipulators::short_number(c.near[i], 4);
  }
  v.method += "; interval arithmetic at the design's value of " + names_of(s.transcendental) +
              " did not settle it either: " + c.reason +
              (near.empty() ? "" : " (near " + near + ")");
}

Verdict decide_without_offsets(const ex& determinant, const std::vector<GenericityJoint>& joints,
                               const std::vector<GenericityParameter>& parameters,
                               const std::vector<DeterminantFactor>& factors,
                               const GenericityOptions& options) {
  // Parameters: substitute values, keep the free ones as ring variables.
  // Algebraic values (sqrt(3)/2, a length sqrt(0.2845^2 + 0.0535^2)) are polynomials in the
  // square-root atoms r_i of a real number field (number_field.hpp).
  exmap values;
  RadicalField field;
  std::vector<AnglePair> pairs;
  std::vector<symbol> free_parameters;
  std::vector<ex> parameter_circles;
  std::vector<std::string> transcendental;  // angles kept as named constants
  // Lindemann-Weierstrass: cos x is transcendental for algebraic x != 0 (0.3 rad, sqrt(2) rad),
  // so such an angle satisfies no polynomial equation in (cos x, sin x) but the circle's. When
  // the only free parameter is one such angle, a family condition that is a proper algebraic
  // subset of its circle cannot hold for the design.
  bool lindemann = true;
  // The transcendental angles' cosines and sines enclosed, for the interval test.
  std::map<ex, Interval, GiNaC::ex_is_less> enclosed;
  for (const auto& p : parameters) {
    if (p.value && !p.angle) {
      const auto v = field.embed(*p.value);
      if (!v)
        return over_q_only("parameter " + p.name + " = " + to_text(*p.value) +
                           " is not an algebraic number in square roots");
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
        enclosed[p.cos] = enclose(GiNaC::cos(*p.value));
        enclosed[p.sin] = enclose(GiNaC::sin(*p.value));
        lindemann = lindemann && is_radical_expression(p.value->expand()) && !p.value->is_zero();
      }
    } else {
      lindemann = false;  // a parameter without a value: the family's verdict is the answer
    }
    if (cs) {
      values[p.cos] = cs->first;
      values[p.sin] = cs->second;
    } else if (p.angle) {
      pairs.push_back(AnglePair{p.cos, p.sin});
      free_parameters.push_back(p.cos);
      free_parameters.push_back(p.sin);
      parameter_circles.push_back(circle_relation(pairs.back()));
    } else {
      free_parameters.push_back(p.symbol);
    }
  }
  std::vector<AnglePair> joint_pairs;
  for (const auto& j : joints) {
    if (j.type == JointType::revolute) joint_pairs.push_back(AnglePair{j.cos, j.sin});
  }
  pairs.insert(pairs.end(), joint_pairs.begin(), joint_pairs.end());
  // Over the field: each atom r_i = sqrt(b_i) becomes y_i^2 with y_i real and y_i^4 = b_i(y^2),
  // so that the real points of the ideal are exactly those of this real embedding (r_i > 0); the
  // y_i join the unknowns (never sliced, eliminated with the joints in the family test).
  const ex d_field = reduce_circles(field.reduce(determinant.subs(values)), pairs);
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
        (GiNaC::pow(roots[i], 4) - field.atoms()[used_atoms[i]].radicand.subs(atom_as_square))
            .expand());
  const ex d = d_field.subs(atom_as_square).expand();
  if (!polynomial_over_q(d)) {
    const ex atom = first_irrational(d);
    if (const auto why = transcendental_angle_reason(atom, parameters, transcendental)) {
      Verdict v;
      v.method = "undecided: " + *why;
      return v;
    }
    return over_q_only("det J has the constant " + to_text(atom));
  }

  Verdict verdict;
  if (!used_atoms.empty()) verdict.field = field.name_of(used_atoms);
  if (!used_atoms.empty() && options.max_groebner_terms) {
    // A work limit, counted on the input: the corank-1 ideal of an arm with 4 or more joints
    // already has up to 2n variables; each square root adds one of degree 4 (an xArm-like arm
    // with one root ran for minutes).
    verdict.method =
        "undecided: the corank-1 test over the number field " + verdict.field +
        " is not attempted (work limit: each square root adds a variable of degree 4 to an ideal "
        "that already has up to 2n variables)";
    return verdict;
  }
  for (const auto& name : transcendental) verdict.named_constants.push_back(name);
  if (d.is_zero()) {
    verdict.method =
        "det J vanishes identically: the arm is degenerate and Theorem 2 does not apply";
    verdict.degenerate_if.push_back("always");
    verdict.degenerate_pieces.push_back({});
    return verdict;
  }
  // Joints that D does not involve have zero derivative: they drop out (any value, witness 0).
  std::vector<GenericityJoint> present;
  std::vector<symbol> joint_symbols;
  std::vector<SliceVariable> slices;
  for (const auto& j : joints) {
    const bool in_d =
        j.type == JointType::revolute ? (d.has(j.cos) || d.has(j.sin)) : d.has(j.variable);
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
    verdict.method =
        "det J is free of the joint variables and not zero: the arm has no singular configuration";
    verdict.certificate = "det J = " + to_text(d);
    return verdict;
  }
  joint_symbols.insert(joint_symbols.end(), roots.begin(), roots.end());
  std::vector<ex> system{d};
  std::vector<ex> circles = field_relations;
  for (const auto& j : present) {
    system.push_back(reduce_circles(trig_derivative(d, j), pairs));
    if (j.type == JointType::revolute) circles.push_back(circle_relation(AnglePair{j.cos, j.sin}));
  }
  std::vector<ex> equations = system;  // D and grad D, for verifying witnesses
  system.insert(system.end(), circles.begin(), circles.end());
  system.insert(system.end(), parameter_circles.begin(), parameter_circles.end());

  CorankOneSystem s;
  s.d = d;
  s.pairs = std::move(pairs);
  s.angle_pairs.assign(s.pairs.begin(), s.pairs.end() - static_cast<long>(joint_pairs.size()));
  s.free_parameters = std::move(free_parameters);
  s.parameter_circles = std::move(parameter_circles);
  s.present = std::move(present);
  s.joint_symbols = std::move(joint_symbols);
  s.slices = std::move(slices);
  s.circles = std::move(circles);
  s.equations = std::move(equations);
  s.system = std::move(system);
  s.transcendental = std::move(transcendental);
  s.lindemann = lindemann;
  // Every free parameter a transcendental angle with a value (0.3 rad): the design itself is
  // tried by interval arithmetic first (milliseconds for a 3R arm); the family's exact verdict
  // over those angles follows only when that fails.
  std::optional<IntervalCertificate> intervals;
  if (!s.free_parameters.empty() && enclosed.size() == s.free_parameters.size()) {
    intervals = interval_test(s, enclosed);
    if (intervals && intervals->proved)
      return proved_by_intervals(*intervals, s, std::move(verdict));
  }
  Verdict decided = verdict;
  try {
    if (!s.free_parameters.empty()) {
      decided = decide_family(s, joints, parameters, options, std::move(verdict));
    } else {
      // The factors in the same ring: they give witnesses on small systems.
      for (const auto& f : factors) {
        const ex g = reduce_circles(field.reduce(f.factor.subs(values)), s.pairs)
                         .subs(atom_as_square)
                         .expand();
        bool has_joint = false;
        for (const auto& x : s.joint_symbols) has_joint = has_joint || g.has(x);
        if (has_joint) {
          s.joint_factors.push_back(g);
          s.multiplicities.push_back(f.multiplicity);
        }
      }
      return decide_design(s, joints, options, std::move(verdict));
    }
  } catch (const LimitError& e) {
    decided.kind = VerdictKind::undecided;
    decided.method = std::string("undecided: ") + e.what();
    decided.certificate.clear();
    decided.conditions.clear();
    decided.degenerate_if.clear();
    decided.degenerate_pieces.clear();
  }
  if (intervals && decided.kind != VerdictKind::generic && decided.kind != VerdictKind::non_generic)
    add_interval_reason(decided, *intervals, s);
  return decided;
}

/// A constant angle that enters D only through q_k + theta (a DH theta offset of joint k).
struct Offset {
  std::size_t joint;  ///< index into the joints
  GenericityParameter angle;
};

/// Shifts a witness of the offset-free D (in q' = q + theta) back to q = q' - theta.
void shift_back(Verdict& v, const std::vector<Offset>& offsets,
                const std::vector<GenericityJoint>& joints) {
  for (const Offset& o : offsets) {
    const GenericityJoint& j = joints[o.joint];
    const ex theta = *o.angle.value;
    auto w = std::find_if(v.witness.begin(), v.witness.end(),
                          [&](const WitnessValue& x) { return x.joint == j.name; });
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
      w->text = to_text((angle - theta).expand());
    }
    w->value -= GiNaC::ex_to<numeric>(GiNaC::evalf(theta)).to_double();
    // cos(q' - theta), sin(q' - theta): exact when theta's cosine and sine are rational.
    const auto cs = algebraic_cos_sin(theta);
    const bool rational = cs && cs->first.info(GiNaC::info_flags::rational) &&
                          cs->second.info(GiNaC::info_flags::rational);
    const ex ct = rational ? cs->first : GiNaC::evalf(GiNaC::cos(theta)),
             st = rational ? cs->second : GiNaC::evalf(GiNaC::sin(theta));
    const ex c = c1 * ct + s1 * st, s = s1 * ct - c1 * st;
    v.witness_point[j.cos] = rational ? c.expand() : GiNaC::evalf(c);
    v.witness_point[j.sin] = rational ? s.expand() : GiNaC::evalf(s);
    if (!rational) v.witness_exact = false;
    // A rotation by a rational (cos, sin) moves an error d in (c1, s1) by at most 2d.
    if (!rational)
      v.witness_distance = -1;
    else if (v.witness_distance > 0)
      v.witness_distance *= 2;
  }
}

}  // namespace

namespace {

Verdict decide_with_offsets(const ex& determinant, const std::vector<GenericityJoint>& joints,
                            const std::vector<GenericityParameter>& parameters,
                            const std::vector<DeterminantFactor>& factors,
                            const GenericityOptions& options) {
  // A constant angle theta that D contains only through some q_k + theta (a DH offset) is removed
  // by the reparametrisation q_k' = q_k + theta: the verdict then holds for every theta (0.3 rad
  // included, whose cosine is not algebraic), the witness moves back by -theta exactly, and the
  // joint limits move by +theta.
  std::vector<AnglePair> pairs;
  for (const auto& p : parameters)
    if (p.angle) pairs.push_back(AnglePair{p.cos, p.sin});
  for (const auto& j : joints)
    if (j.type == JointType::revolute) pairs.push_back(AnglePair{j.cos, j.sin});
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
        const exmap rotate{{j.cos, j.cos * p.cos + j.sin * p.sin},
                           {j.sin, j.sin * p.cos - j.cos * p.sin}};
        const ex moved = reduce_circles(d.subs(rotate), pairs);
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
  if (offsets.empty())
    return decide_without_offsets(determinant, joints, parameters, factors, options);
  // Quick-witness factors: those that lost the offset too (the others would not divide D').
  std::vector<DeterminantFactor> shifted_factors;
  for (const auto& f : factors) {
    ex g = f.factor;
    for (const Offset& o : offsets) {
      const GenericityJoint& j = joints[o.joint];
      g = reduce_circles(g.subs(exmap{{j.cos, j.cos * o.angle.cos + j.sin * o.angle.sin},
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
    v.named_constants.erase(
        std::remove(v.named_constants.begin(), v.named_constants.end(), o.angle.name),
        v.named_constants.end());
  }
  bool valued = true;
  for (const Offset& o : offsets) valued = valued && o.angle.value.has_value();
  if (valued && v.kind == VerdictKind::non_generic) shift_back(v, offsets, joints);
  v.method += "; det J depends on " + names +
              " only, so the constant offset was removed (q' = q + offset) and "
              "the verdict holds for every value of it";
  return v;
}

}  // namespace

Verdict decide_genericity(const ex& determinant, const std::vector<GenericityJoint>& joints,
                          const std::vector<GenericityParameter>& parameters,
                          const std::vector<DeterminantFactor>& factors,
                          const GenericityOptions& options) {
  std::optional<GroebnerWorkLimit> work;
  if (options.max_coefficient_bytes) work.emplace(*options.max_coefficient_bytes);
  return decide_with_offsets(determinant, joints, parameters, factors, options);
}

}  // namespace singscope::symbolic
