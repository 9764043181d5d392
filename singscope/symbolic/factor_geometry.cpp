#include "singscope/symbolic/factor_geometry.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <type_traits>
#include <variant>

#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/number_field.hpp"
#include "singscope/symbolic/numeric_form.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::symbolic {

using GiNaC::ex;
using GiNaC::numeric;
using NV = std::array<numeric, 3>;

namespace {

// Tolerances of the floating-point tests: lengths relative to the arm's size L, directions (unit
// vectors, so sines of angles) in radians, the derivative of a squared distance relative to L^2.
constexpr double kLengthTolerance = 1e-9, kDirectionTolerance = 1e-9, kRankTolerance = 1e-9;

/// The scalar of the floating-point tests: its 64-bit significand is that of GiNaC's default
/// 17-digit floats, which the tests used before they were done in hardware arithmetic.
using Real = long double;
template <class T>
using V3 = std::array<T, 3>;
using NV = V3<numeric>;

template <class T>
V3<T> sub(const V3<T>& a, const V3<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
V3<T> add(const V3<T>& a, const V3<T>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class T>
V3<T> scale(const T& s, const V3<T>& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
template <class T>
T dot(const V3<T>& a, const V3<T>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double to_d(const numeric& x) { return x.to_double(); }
double to_d(Real x) { return static_cast<double>(x); }
template <class T>
double norm(const V3<T>& a) {
  return std::sqrt(std::abs(to_d(dot(a, a))));
}

/// A real number as a Real, to its 64 bits: the double nearest, plus the double nearest the rest.
Real to_real(const numeric& x) {
  const double hi = x.to_double();
  if (hi == 0 || !std::isfinite(hi)) return hi;
  return static_cast<Real>(hi) + static_cast<Real>((x - numeric(hi)).to_double());
}

bool rational(const ex& e) {
  return GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_rational();
}

/// The kinematics at one point: base-frame axes, reference points and the task Jacobian. Exact
/// (rational numbers) with T = numeric, floating point with T = Real.
template <class T>
struct Evaluated {
  static constexpr bool exact = std::is_same_v<T, numeric>;
  std::vector<V3<T>> dir, point;  ///< per joint; unit directions in floating point
  V3<T> tool;
  std::optional<V3<T>> wrist;
};
using AnyEvaluated = std::variant<Evaluated<numeric>, Evaluated<Real>>;

/// A reference point the shoulder and elbow tests move: its name in the report and value.
template <class T>
struct NamedPoint {
  std::string name;
  V3<T> value;
};

struct Finding {
  FactorClass klass;
  std::string what;
};

/// Expanded polynomials with numeric coefficients, flattened to be evaluated at many points:
/// term t is coefficient_[t] times, for each of its factors, the value of a symbol to a power.
/// T = numeric: rational coefficients, exact evaluation; T = Real: real ones, floating point.
template <class T>
class FlatPolynomials {
 public:
  /// False (and nothing kept) if an entry is not such a polynomial (a function, a negative or
  /// fractional power, a coefficient that is complex or, for T = numeric, not rational).
  bool compile(const std::vector<ex>& entries) {
    for (const ex& e : entries) {
      const GiNaC::exvector terms =
          GiNaC::is_a<GiNaC::add>(e) ? GiNaC::exvector(e.begin(), e.end()) : GiNaC::exvector{e};
      for (const ex& term : terms)
        if (!add_term(term)) {
          *this = FlatPolynomials();
          return false;
        }
      entry_end_.push_back(static_cast<std::uint32_t>(coefficient_.size()));
    }
    return true;
  }

  /// The entries' values where the symbols take `at`'s values; false if `at` lacks a symbol the
  /// entries have or gives it a value that is not a number (for T = numeric: not a rational).
  bool evaluate(const GiNaC::exmap& at, std::vector<T>& out) const {
    std::vector<T> x;
    x.reserve(symbols_.size());
    for (const ex& s : symbols_) {
      const auto it = at.find(s);
      if (it == at.end()) return false;
      if constexpr (std::is_same_v<T, numeric>) {
        if (!rational(it->second)) return false;
        x.push_back(GiNaC::ex_to<numeric>(it->second));
      } else {
        const ex v = GiNaC::is_a<numeric>(it->second) ? it->second : GiNaC::evalf(it->second);
        if (!GiNaC::is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_real()) return false;
        x.push_back(to_real(GiNaC::ex_to<numeric>(v)));
      }
    }
    out.clear();
    std::size_t term = 0, factor = 0;
    for (const std::uint32_t end : entry_end_) {
      T sum = 0;
      for (; term < end; ++term) {
        T product = coefficient_[term];
        for (; factor < factor_end_[term]; ++factor)
          for (std::uint32_t k = 0; k < factors_[factor].power; ++k)
            product *= x[factors_[factor].symbol];
        sum += product;
      }
      out.push_back(sum);
    }
    return true;
  }

 private:
  struct Factor {
    std::uint32_t symbol, power;
  };

  bool add_term(const ex& term) {
    const GiNaC::exvector parts = GiNaC::is_a<GiNaC::mul>(term)
                                      ? GiNaC::exvector(term.begin(), term.end())
                                      : GiNaC::exvector{term};
    numeric c = 1;
    for (const ex& part : parts) {
      if (GiNaC::is_a<numeric>(part)) {
        c *= GiNaC::ex_to<numeric>(part);
        continue;
      }
      const bool power = GiNaC::is_a<GiNaC::power>(part);
      const ex base = power ? part.op(0) : part, exponent = power ? part.op(1) : ex(1);
      if (!GiNaC::is_a<GiNaC::symbol>(base) || !exponent.info(GiNaC::info_flags::posint))
        return false;
      const auto at = std::find_if(symbols_.begin(), symbols_.end(),
                                   [&](const ex& s) { return s.is_equal(base); });
      factors_.push_back({static_cast<std::uint32_t>(at - symbols_.begin()),
                          static_cast<std::uint32_t>(GiNaC::ex_to<numeric>(exponent).to_int())});
      if (at == symbols_.end()) symbols_.push_back(base);
    }
    if constexpr (std::is_same_v<T, numeric>) {
      if (!c.is_rational()) return false;
      coefficient_.push_back(c);
    } else {
      if (!c.is_real()) return false;
      coefficient_.push_back(to_real(c));
    }
    factor_end_.push_back(static_cast<std::uint32_t>(factors_.size()));
    return true;
  }

  std::vector<ex> symbols_;
  std::vector<T> coefficient_;             ///< per term
  std::vector<std::uint32_t> factor_end_;  ///< per term: one past its last factor
  std::vector<Factor> factors_;
  std::vector<std::uint32_t> entry_end_;  ///< per entry: one past its last term
};

}  // namespace

struct ArmGeometry::Impl {
  const Kinematics& kin;
  std::vector<TaskRow> rows;
  std::optional<int> wrist_frame;
  bool linear_rows = false;
  int n = 0;
  std::vector<char> revolute;
  std::vector<std::string> names;
  bool constants_exact = true;
  GiNaC::exmap exact_constants, float_constants;
  double size = 1;
  std::string free_parameter;  ///< a parameter without value (nothing can be evaluated)
  // The links A_1 ... A_end (12 entries each: R row by row, then p) and the joints' axes in their
  // axis frames, with the exact constants in (when they are rational) and with floating ones in:
  // a point's poses are composed from them in numbers. exact_chain / float_chain: they compiled.
  FlatPolynomials<numeric> exact_links;
  FlatPolynomials<Real> float_links;
  std::vector<V3<numeric>> exact_axes;
  std::vector<V3<Real>> float_axes;
  std::vector<char> z_axis;  ///< joint j's axis is (0, 0, 1) in its frame (DH)
  bool exact_chain = false, float_chain = false;
  // Ring expressions in the layout of values() (per joint its axis direction and a point on it,
  // the tool point, the wrist centre), with the constants in; made only for the points the
  // links cannot take (a joint without a value, say), where they give the answer they always did.
  mutable std::vector<ex> exact_entries, float_entries;
  mutable bool entries_made = false;

  Impl(const Kinematics& k, const std::vector<TaskRow>& r, std::optional<int> w)
      : kin(k), rows(r), wrist_frame(w) {
    const manipulators::Chain& chain = kin.chain();
    n = static_cast<int>(chain.size());
    for (TaskRow t : rows) linear_rows = linear_rows || row_index(t) < 3;
    for (const manipulators::Joint& j : chain.joints) {
      revolute.push_back(j.type == JointType::revolute);
      names.push_back(j.variable);
    }
    for (const manipulators::Parameter& p : chain.parameters)
      if (!p.value && free_parameter.empty()) free_parameter = p.name;
    if (!free_parameter.empty()) return;
    // Exact constants: rational parameter values, constant angles with rational cosine and sine.
    exact_constants = chain.parameter_values();
    for (const auto& [s, v] : exact_constants)
      if (!rational(GiNaC::evalf(v)) && !rational(v)) constants_exact = false;
    for (const TrigVariable& t : kin.ring().trig_variables()) {
      if (t.joint >= 0) continue;
      const manipulators::Parameter* p =
          GiNaC::is_a<GiNaC::symbol>(t.angle) ? chain.find_parameter(to_text(t.angle)) : nullptr;
      const auto cs = algebraic_cos_sin(p && p->value ? *p->value : t.angle);
      if (cs && rational(cs->first) && rational(cs->second)) {
        exact_constants[t.cos] = cs->first;
        exact_constants[t.sin] = cs->second;
      } else {
        constants_exact = false;
      }
    }
    if (!kin.ring().radical_constants().empty()) constants_exact = false;
    float_constants = design_values(kin.ring(), chain);
    std::vector<ex> links;
    for (int f = 1; f <= kin.end_frame(); ++f) {
      const Transform a = kin.relative(f - 1, f);
      for (const auto& row : a.R) links.insert(links.end(), row.begin(), row.end());
      links.insert(links.end(), a.p.begin(), a.p.end());
    }
    std::vector<ex> exact_in, float_in;
    for (const ex& e : links) {
      float_in.push_back(GiNaC::evalf(e.subs(float_constants)).expand());
      if (constants_exact) exact_in.push_back(e.subs(exact_constants).expand());
    }
    float_chain = float_links.compile(float_in);
    exact_chain = constants_exact && exact_links.compile(exact_in);
    for (int j = 0; j < n; ++j) {
      const manipulators::Vec3 a = kin.joint_axis(j);
      z_axis.push_back(a[0].is_zero() && a[1].is_zero() && (a[2] - 1).is_zero());
      V3<numeric> exact_axis;
      V3<Real> float_axis;
      for (std::size_t c = 0; c < 3; ++c) {
        const ex x = GiNaC::evalf(a[c].subs(float_constants));
        float_chain = float_chain && GiNaC::is_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_real();
        if (float_chain) float_axis[c] = to_real(GiNaC::ex_to<numeric>(x));
        const ex y = constants_exact ? a[c].subs(exact_constants).expand() : ex(0);
        exact_chain = exact_chain && rational(y);
        if (exact_chain) exact_axis[c] = GiNaC::ex_to<numeric>(y);
      }
      exact_axes.push_back(exact_axis);
      float_axes.push_back(float_axis);
    }
    // Arm size: the distances between consecutive frame origins at the zero configuration.
    GiNaC::exmap zero;
    for (int j = 0; j < n; ++j) {
      if (const TrigVariable* t = kin.ring().joint_pair(j)) {
        zero[t->cos] = 1;
        zero[t->sin] = 0;
      } else {
        zero[*kin.ring().joint_plain(j)] = 0;
      }
    }
    double total = 0;
    std::vector<Real> link_values;
    if (float_chain && float_links.evaluate(zero, link_values)) {
      const std::vector<std::array<Real, 12>> poses = compose(link_values);
      for (std::size_t f = 1; f < poses.size(); ++f)
        total += norm(sub(origin(poses[f]), origin(poses[f - 1])));
    } else {
      std::optional<NV> previous = NV{0, 0, 0};
      for (int f = 1; f <= kin.end_frame(); ++f) {
        const Transform pose = kin.relative(0, f);
        NV o;
        for (std::size_t c = 0; c < 3; ++c) {
          const ex x = GiNaC::evalf(pose.p[c].subs(float_constants).subs(zero));
          o[c] = GiNaC::is_a<numeric>(x) ? GiNaC::ex_to<numeric>(x) : numeric(0);
        }
        total += norm(sub(o, *previous));
        previous = o;
      }
    }
    size = total > 0 ? total : 1;
  }

  /// The poses of frames 0 ... end in the base (R row by row, then p) from the links' values.
  template <class T>
  static std::vector<std::array<T, 12>> compose(const std::vector<T>& link) {
    std::vector<std::array<T, 12>> pose(link.size() / 12 + 1);
    pose[0] = {T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0)};
    for (std::size_t f = 1; f < pose.size(); ++f) {
      const std::array<T, 12>& b = pose[f - 1];
      const T* a = &link[12 * (f - 1)];
      std::array<T, 12>& c = pose[f];
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j)
          c[3 * i + j] = b[3 * i] * a[j] + b[3 * i + 1] * a[3 + j] + b[3 * i + 2] * a[6 + j];
        c[9 + i] = b[3 * i] * a[9] + b[3 * i + 1] * a[10] + b[3 * i + 2] * a[11] + b[9 + i];
      }
    }
    return pose;
  }
  template <class T>
  static V3<T> origin(const std::array<T, 12>& pose) {
    return {pose[9], pose[10], pose[11]};
  }

  /// The entries at a point from the links' values there: per joint its axis direction and a
  /// point on it, the tool point, the wrist centre.
  template <class T>
  std::vector<T> values(const std::vector<T>& link, const std::vector<V3<T>>& axes) const {
    const std::vector<std::array<T, 12>> pose = compose(link);
    std::vector<T> out;
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const std::array<T, 12>& a = pose[static_cast<std::size_t>(kin.axis_frame(j))];
      const V3<T>& k = axes[uj];
      for (std::size_t i = 0; i < 3; ++i)
        out.push_back(z_axis[uj] ? a[3 * i + 2]
                                 : a[3 * i] * k[0] + a[3 * i + 1] * k[1] + a[3 * i + 2] * k[2]);
      for (std::size_t i = 0; i < 3; ++i) out.push_back(a[9 + i]);
    }
    for (std::size_t i = 0; i < 3; ++i) out.push_back(pose.back()[9 + i]);
    if (wrist_frame)
      for (std::size_t i = 0; i < 3; ++i)
        out.push_back(pose[static_cast<std::size_t>(*wrist_frame)][9 + i]);
    return out;
  }

  /// The ring expressions of values(), with the constants in (see exact_entries).
  void make_entries() const {
    if (entries_made) return;
    entries_made = true;
    std::vector<ex> entries;
    for (int j = 0; j < n; ++j) {
      const Transform pose = kin.relative(0, kin.axis_frame(j));
      const manipulators::Vec3 d = kin.axis_direction(pose, j);
      entries.insert(entries.end(), d.begin(), d.end());
      entries.insert(entries.end(), pose.p.begin(), pose.p.end());
    }
    const Transform tool = kin.forward();
    entries.insert(entries.end(), tool.p.begin(), tool.p.end());
    if (wrist_frame) {
      const Transform wc = kin.relative(0, *wrist_frame);
      entries.insert(entries.end(), wc.p.begin(), wc.p.end());
    }
    for (const ex& e : entries) {
      float_entries.push_back(GiNaC::evalf(e.subs(float_constants)).expand());
      if (constants_exact) exact_entries.push_back(e.subs(exact_constants).expand());
    }
  }

  double length_tolerance() const { return kLengthTolerance * size; }

  // Zero tests: exact values must be 0; floating-point ones at most `tolerance` in magnitude:
  // length_tolerance() (kLengthTolerance x arm size) for lengths, kDirectionTolerance for
  // products of unit vectors, kLengthTolerance x size^2 for derivatives of squared distances.
  static bool zero(const numeric& x, bool exact, double tolerance) {
    return exact ? x.is_zero() : std::abs(to_d(x)) <= tolerance;
  }
  static bool zero(Real x, bool /*exact: never*/, double tolerance) {
    return std::abs(x) <= tolerance;
  }
  template <class T>
  static bool zero(const V3<T>& v, bool exact, double tolerance) {
    return zero(v[0], exact, tolerance) && zero(v[1], exact, tolerance) &&
           zero(v[2], exact, tolerance);
  }

  /// The entries at an exact point, exactly; false if one is not a rational number there.
  bool exact_values(const ZeroSetPoint& p, std::vector<numeric>& out) const {
    std::vector<numeric> link;
    if (exact_chain && exact_links.evaluate(p.values, link)) {
      out = values(link, exact_axes);
      return true;
    }
    make_entries();
    out.clear();
    for (const ex& x : exact_entries) {
      const ex v = x.subs(p.values).expand();
      if (!rational(v)) return false;
      out.push_back(GiNaC::ex_to<numeric>(v));
    }
    return true;
  }

  /// The entries at a point in floating point; false if one is not a number there.
  bool float_values(const ZeroSetPoint& p, std::vector<Real>& out) const {
    std::vector<Real> link;
    if (float_chain && float_links.evaluate(p.values, link)) {
      out = values(link, float_axes);
      return true;
    }
    make_entries();
    out.clear();
    for (const ex& x : float_entries) {
      const ex v = GiNaC::evalf(x.subs(p.values));
      if (!GiNaC::is_a<numeric>(v)) return false;
      out.push_back(to_real(GiNaC::ex_to<numeric>(v)));
    }
    return true;
  }

  template <class T>
  Evaluated<T> assemble(const std::vector<T>& values) const {
    Evaluated<T> e;
    std::size_t at = 0;
    auto next = [&] {
      V3<T> v{values[at], values[at + 1], values[at + 2]};
      at += 3;
      return v;
    };
    for (int j = 0; j < n; ++j) {
      V3<T> d = next();
      if (!e.exact) d = scale(T(1.0 / norm(d)), d);
      e.dir.push_back(d);
      e.point.push_back(next());
    }
    e.tool = next();
    if (wrist_frame) e.wrist = next();
    return e;
  }

  /// The task Jacobian at the point (task rows x joints), about the tool point.
  template <class T>
  std::vector<std::vector<T>> jacobian(const Evaluated<T>& e) const {
    std::vector<std::vector<T>> out;
    for (TaskRow r : rows) {
      const int i = row_index(r);
      std::vector<T> row;
      for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        V3<T> column_v = revolute[uj] ? cross(e.dir[uj], sub(e.tool, e.point[uj])) : e.dir[uj];
        V3<T> column_w = revolute[uj] ? e.dir[uj] : V3<T>{T(0), T(0), T(0)};
        row.push_back(i < 3 ? column_v[static_cast<std::size_t>(i)]
                            : column_w[static_cast<std::size_t>(i - 3)]);
      }
      out.push_back(std::move(row));
    }
    return out;
  }

  /// Exactly when the point and the constants are exact (and the entries rational there), else
  /// in floating point; nullopt when an entry is not a number at the point.
  std::optional<AnyEvaluated> evaluate(const ZeroSetPoint& p) const {
    if (!free_parameter.empty()) return std::nullopt;
    if (p.exact && constants_exact) {
      std::vector<numeric> values;
      if (exact_values(p, values)) return AnyEvaluated(assemble(values));
    }
    std::vector<Real> values;
    if (!float_values(p, values)) return std::nullopt;
    return AnyEvaluated(assemble(values));
  }

  std::string axis(int j) const { return "the axis of " + names[static_cast<std::size_t>(j)]; }

  std::string list(const std::vector<int>& joints) const {
    std::string s;
    for (std::size_t k = 0; k < joints.size(); ++k) {
      if (k) s += k + 1 == joints.size() ? " and " : ", ";
      s += names[static_cast<std::size_t>(joints[k])];
    }
    return s;
  }

  /// Where two lines meet (they are not parallel and their distance is zero), else nullopt.
  template <class T>
  std::optional<V3<T>> meet(const Evaluated<T>& e, int a, int b) const {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    const V3<T> m = cross(e.dir[ua], e.dir[ub]);
    if (zero(m, e.exact, kDirectionTolerance)) return std::nullopt;
    const V3<T> offset = sub(e.point[ub], e.point[ua]);
    if (!zero(dot(offset, m), e.exact, length_tolerance())) return std::nullopt;
    const T t = dot(cross(offset, e.dir[ub]), m) / dot(m, m);
    return add(e.point[ua], scale(t, e.dir[ua]));
  }

  template <class T>
  bool parallel(const Evaluated<T>& e, int a, int b) const {
    return zero(cross(e.dir[static_cast<std::size_t>(a)], e.dir[static_cast<std::size_t>(b)]),
                e.exact, kDirectionTolerance);
  }

  template <class T>
  bool on_line(const Evaluated<T>& e, const V3<T>& x, int j) const {
    const auto uj = static_cast<std::size_t>(j);
    return zero(cross(sub(x, e.point[uj]), e.dir[uj]), e.exact, length_tolerance());
  }

  /// The points the shoulder and elbow tests move, in the arm's words.
  template <class T>
  std::vector<NamedPoint<T>> reference_points(const Evaluated<T>& e) const {
    std::vector<NamedPoint<T>> out;
    if (e.wrist) out.push_back({"the wrist centre", *e.wrist});
    std::vector<int> rev;
    for (int j = 0; j < n; ++j)
      if (revolute[static_cast<std::size_t>(j)]) rev.push_back(j);
    if (!e.wrist && rev.size() >= 4) {
      const int a = rev[rev.size() - 2], b = rev.back();
      if (const auto x = meet(e, a, b))
        out.push_back({"the point where the axes of " + list({a, b}) + " meet", *x});
    }
    out.push_back({"the tool point", e.tool});
    return out;
  }

  template <class T>
  std::optional<Finding> wrist_test(const Evaluated<T>& e) const {
    std::vector<int> rev;
    for (int j = 0; j < n; ++j)
      if (revolute[static_cast<std::size_t>(j)]) rev.push_back(j);
    for (std::size_t i = 0; i < rev.size(); ++i)
      for (std::size_t k = i + 1; k < rev.size(); ++k)
        if (parallel(e, rev[i], rev[k]) &&
            on_line(e, e.point[static_cast<std::size_t>(rev[k])], rev[i]))
          return Finding{FactorClass::wrist,
                         "the axes of " + list({rev[i], rev[k]}) + " are collinear"};
    for (std::size_t i = 0; i < rev.size(); ++i) {
      std::vector<int> group{rev[i]};
      for (std::size_t k = i + 1; k < rev.size(); ++k)
        if (parallel(e, rev[i], rev[k])) group.push_back(rev[k]);
      if (group.size() >= 4)
        return Finding{FactorClass::wrist, "the axes of " + list(group) + " are parallel"};
    }
    for (std::size_t i = 0; i < rev.size(); ++i)
      for (std::size_t k = i + 1; k < rev.size(); ++k)
        for (std::size_t l = k + 1; l < rev.size(); ++l) {
          std::array<int, 3> t{rev[i], rev[k], rev[l]};
          // A non-parallel pair (a, b) fixes the meeting point; c must pass through it.
          std::optional<V3<T>> x;
          int c = -1;
          for (int s = 0; s < 3 && !x; ++s) {
            x = meet(e, t[static_cast<std::size_t>(s)], t[static_cast<std::size_t>((s + 1) % 3)]);
            c = t[static_cast<std::size_t>((s + 2) % 3)];
          }
          if (!x || !on_line(e, *x, c)) continue;
          const T volume = dot(
              e.dir[static_cast<std::size_t>(t[0])],
              cross(e.dir[static_cast<std::size_t>(t[1])], e.dir[static_cast<std::size_t>(t[2])]));
          if (zero(volume, e.exact, kDirectionTolerance))
            return Finding{FactorClass::wrist, "the axes of " + list({t[0], t[1], t[2]}) +
                                                   " meet in one point and lie in one plane"};
        }
    return std::nullopt;
  }

  int first_revolute() const {
    for (int j = 0; j < n; ++j)
      if (revolute[static_cast<std::size_t>(j)]) return j;
    return -1;
  }

  template <class T>
  std::optional<Finding> shoulder_test(const Evaluated<T>& e) const {
    const int f = first_revolute();
    if (!linear_rows || f < 0 || f + 1 >= n) return std::nullopt;
    const auto uf = static_cast<std::size_t>(f);
    V3<T> m = cross(e.dir[uf], e.dir[uf + 1]);
    const bool plane = !zero(m, e.exact, kDirectionTolerance);
    if (plane && !e.exact) m = scale(T(1.0 / norm(m)), m);
    for (const NamedPoint<T>& p : reference_points(e)) {
      const V3<T> r = sub(p.value, e.point[uf]);
      if (plane ? zero(dot(r, m), e.exact, length_tolerance()) : on_line(e, p.value, f))
        return Finding{FactorClass::shoulder,
                       p.name + (plane ? " lies in the plane through " + axis(f) + " parallel to " +
                                             axis(f + 1)
                                       : " lies on " + axis(f))};
    }
    return std::nullopt;
  }

  /// Whether turning joint k leaves the squared distance from x to the corner (or to axis k-1)
  /// unchanged altogether (x and the target on axis k's line of rotation, say): then "stationary"
  /// says nothing. Sampled at three angles in floating point; it only guards the elbow test.
  template <class T>
  bool constant_distance(const Evaluated<T>& e, int k, const V3<T>& x,
                         const std::optional<V3<T>>& corner) const {
    auto d3 = [](const V3<T>& v) {
      return std::array<double, 3>{to_d(v[0]), to_d(v[1]), to_d(v[2])};
    };
    const auto uk = static_cast<std::size_t>(k);
    std::array<double, 3> axis = d3(e.dir[uk]), base = d3(e.point[uk]), p = d3(x);
    const double an = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    for (double& c : axis) c /= an;
    const std::array<double, 3> line = d3(e.dir[uk - 1]), on = d3(e.point[uk - 1]);
    const double ln = std::sqrt(line[0] * line[0] + line[1] * line[1] + line[2] * line[2]);
    std::optional<std::array<double, 3>> target;
    if (corner) target = d3(*corner);
    auto squared = [&](double angle) {  // Rodrigues: x turned about axis k by `angle`
      std::array<double, 3> v{p[0] - base[0], p[1] - base[1], p[2] - base[2]}, r;
      const double c = std::cos(angle), s = std::sin(angle);
      const double dv = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
      const std::array<double, 3> kv{axis[1] * v[2] - axis[2] * v[1],
                                     axis[2] * v[0] - axis[0] * v[2],
                                     axis[0] * v[1] - axis[1] * v[0]};
      for (std::size_t i = 0; i < 3; ++i)
        r[i] = base[i] + v[i] * c + kv[i] * s + axis[i] * dv * (1 - c);
      if (target) {
        double d = 0;
        for (std::size_t i = 0; i < 3; ++i) d += (r[i] - (*target)[i]) * (r[i] - (*target)[i]);
        return d;
      }
      std::array<double, 3> w{r[0] - on[0], r[1] - on[1], r[2] - on[2]};
      const double along = (w[0] * line[0] + w[1] * line[1] + w[2] * line[2]) / ln;
      return w[0] * w[0] + w[1] * w[1] + w[2] * w[2] - along * along;
    };
    const double d0 = squared(0), tolerance = kLengthTolerance * size * size;
    return std::abs(squared(0.7) - d0) <= tolerance && std::abs(squared(1.9) - d0) <= tolerance &&
           std::abs(squared(-2.6) - d0) <= tolerance;
  }

  template <class T>
  std::optional<Finding> elbow_test(const Evaluated<T>& e) const {
    if (!linear_rows) return std::nullopt;
    const double tolerance = kLengthTolerance * size * size;
    for (int k = 1; k < n; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      if (!revolute[uk] || !revolute[uk - 1]) continue;
      std::vector<NamedPoint<T>> moving;
      if (k + 1 < n && parallel(e, k + 1, k - 1))
        moving.push_back({axis(k + 1), e.point[uk + 1]});
      else
        moving = reference_points(e);
      std::optional<V3<T>> corner;
      if (k >= 2 && revolute[uk - 2]) corner = meet(e, k - 2, k - 1);
      for (const NamedPoint<T>& x : moving) {
        const V3<T> velocity = cross(e.dir[uk], sub(x.value, e.point[uk]));
        if (zero(velocity, e.exact, length_tolerance())) continue;  // q_k does not move it
        T g;
        std::string target;
        if (corner) {
          g = dot(sub(x.value, *corner), velocity);
          target = "the point where the axes of " + list({k - 2, k - 1}) + " meet";
        } else {
          const V3<T>& d = e.dir[uk - 1];
          g = dot(cross(d, cross(sub(x.value, e.point[uk - 1]), d)), velocity);
          target = axis(k - 1);
        }
        if (zero(g, e.exact, tolerance) && !constant_distance(e, k, x.value, corner))
          return Finding{FactorClass::elbow, "the distance from " + x.name + " to " + target +
                                                 " is stationary in " + names[uk] +
                                                 " (stretched or folded)"};
      }
    }
    return std::nullopt;
  }

  static int exact_rank(const std::vector<std::vector<numeric>>& m, int skip) {
    const std::size_t rows = m.size(), cols = rows ? m[0].size() : 0;
    GiNaC::matrix a(static_cast<unsigned>(rows), static_cast<unsigned>(cols - (skip >= 0 ? 1 : 0)));
    for (std::size_t i = 0; i < rows; ++i)
      for (std::size_t j = 0, c = 0; j < cols; ++j)
        if (static_cast<int>(j) != skip)
          a(static_cast<unsigned>(i), static_cast<unsigned>(c++)) = m[i][j];
    return static_cast<int>(a.rank());
  }

  /// The Jacobian in doubles without column `skip`, its linear rows' revolute entries divided by
  /// the arm size (so that all are of order 1).
  template <class T>
  Eigen::MatrixXd scaled(const std::vector<std::vector<T>>& jac, int skip) const {
    const std::size_t rows_n = jac.size();
    Eigen::MatrixXd J(static_cast<Eigen::Index>(rows_n), n - (skip >= 0 ? 1 : 0));
    for (std::size_t i = 0; i < rows_n; ++i)
      for (int j = 0, c = 0; j < n; ++j)
        if (j != skip)
          J(static_cast<Eigen::Index>(i), c++) =
              to_d(jac[i][static_cast<std::size_t>(j)]) /
              (row_index(rows[i]) < 3 && revolute[static_cast<std::size_t>(j)] ? size : 1.0);
    return J;
  }

  static int float_rank(const Eigen::MatrixXd& J, double reference) {
    if (J.cols() == 0) return 0;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    int r = 0;
    for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i)
      if (svd.singularValues()(i) > kRankTolerance * reference) ++r;
    return r;
  }

  template <class T>
  std::optional<Finding> prismatic_test(const Evaluated<T>& e) const {
    if (std::all_of(revolute.begin(), revolute.end(), [](char r) { return r; }))
      return std::nullopt;
    // Exact: ranks over Q. Floating point: singular values above kRankTolerance x the largest.
    const std::vector<std::vector<T>> jac = jacobian(e);
    double reference = 0;
    if constexpr (!Evaluated<T>::exact)
      reference = Eigen::JacobiSVD<Eigen::MatrixXd>(scaled(jac, -1)).singularValues()(0);
    auto rank = [&](int skip) {
      if constexpr (Evaluated<T>::exact)
        return exact_rank(jac, skip);
      else
        return float_rank(scaled(jac, skip), reference);
    };
    const int full = rank(-1);
    for (int j = 0; j < n; ++j) {
      if (revolute[static_cast<std::size_t>(j)]) continue;
      const int without = rank(j);
      if (without == full)
        return Finding{FactorClass::prismatic,
                       "the sliding direction of " + names[static_cast<std::size_t>(j)] +
                           " lies in the span of the other joints' columns of J"};
    }
    return std::nullopt;
  }

  /// The task direction J loses (left singular vector of the smallest singular value), in words.
  template <class T>
  std::string degenerate_direction(const Evaluated<T>& e) const {
    const Eigen::MatrixXd J = scaled(jacobian(e), -1);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const bool wide = J.rows() <= J.cols();
    const Eigen::VectorXd v = wide ? Eigen::VectorXd(svd.matrixU().col(J.rows() - 1))
                                   : Eigen::VectorXd(svd.matrixV().col(J.cols() - 1));
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    const double sign = v(big) < 0 ? -1 : 1;
    std::string s;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (std::abs(v(i)) < 0.05) continue;
      const std::string label = wide ? std::string(to_string(rows[static_cast<std::size_t>(i)]))
                                     : names[static_cast<std::size_t>(i)];
      s += (s.empty() ? "" : ", ") + label + " " + fmt::format("{:.3g}", sign * v(i));
    }
    return (wide ? "J loses the task direction ("
                 : "the joints move without moving the tool along (") +
           s + (wide ? ")" : ")") + (wide ? " (linear rows divided by the arm size)" : "");
  }

  template <class T>
  std::vector<Finding> findings(const Evaluated<T>& e) const {
    std::vector<Finding> out;
    for (const auto& test : {&Impl::wrist_test<T>, &Impl::shoulder_test<T>, &Impl::elbow_test<T>,
                             &Impl::prismatic_test<T>})
      if (auto f = (this->*test)(e)) out.push_back(*f);
    return out;
  }

  std::string tolerance_text(bool any_float) const {
    if (!any_float) return "";
    return fmt::format(
        "; floating-point tests with tolerance {:g} x arm size {:.4g} (sum of link lengths) for "
        "lengths, {:g} rad for directions, {:g} x size^2 for derivatives of squared distances, "
        "singular values above {:g} sigma_max for ranks",
        kLengthTolerance, size, kDirectionTolerance, kLengthTolerance, kRankTolerance);
  }
};

ArmGeometry::ArmGeometry(const Kinematics& kin, const std::vector<TaskRow>& rows,
                         std::optional<int> wrist_frame)
    : impl_(std::make_unique<Impl>(kin, rows, wrist_frame)) {}
ArmGeometry::~ArmGeometry() = default;

double ArmGeometry::arm_size() const { return impl_->size; }

GeometricClass ArmGeometry::classify_at(const std::vector<ZeroSetPoint>& points,
                                        const std::string& where) const {
  const Impl& m = *impl_;
  GeometricClass out;
  if (!m.free_parameter.empty()) {
    out.meaning = "class not checked: parameter " + m.free_parameter +
                  " has no value, so no point of the zero set can be evaluated";
    out.evidence = out.meaning;
    return out;
  }
  std::vector<AnyEvaluated> at;
  for (const ZeroSetPoint& p : points)
    if (auto e = m.evaluate(p)) at.push_back(std::move(*e));
  if (at.empty()) {
    out.meaning = "class not checked: no real point of the zero set was found";
    out.evidence = out.meaning;
    return out;
  }
  out.checked = true;
  out.points = static_cast<int>(at.size());
  out.exact_points =
      static_cast<int>(std::count_if(at.begin(), at.end(), [](const AnyEvaluated& e) {
        return std::holds_alternative<Evaluated<numeric>>(e);
      }));
  std::vector<std::vector<Finding>> all;
  for (const AnyEvaluated& e : at)
    all.push_back(std::visit([&](const auto& x) { return m.findings(x); }, e));
  const std::string counted =
      out.points == 1 ? where + (out.exact_points == 1 ? " (exact)" : " (floating point)")
                      : fmt::format("{} {} ({} exact, {} floating point)", out.points, where,
                                    out.exact_points, out.points - out.exact_points);
  const std::string tolerances = m.tolerance_text(out.exact_points < out.points);
  for (FactorClass c :
       {FactorClass::wrist, FactorClass::shoulder, FactorClass::elbow, FactorClass::prismatic}) {
    std::set<std::string> what;
    bool everywhere = true;
    for (const auto& fs : all) {
      const auto it =
          std::find_if(fs.begin(), fs.end(), [&](const Finding& f) { return f.klass == c; });
      if (it == fs.end()) {
        everywhere = false;
        break;
      }
      what.insert(it->what);
    }
    if (!everywhere) continue;
    std::string said;
    for (const auto& w : what) said += (said.empty() ? "" : "; ") + w;
    out.klass = c;
    out.evidence = said + ", checked at " + counted + tolerances;
    switch (c) {
      case FactorClass::wrist:
        out.meaning =
            "Wrist singularity: " + said + ", so these joints no longer give independent motions.";
        break;
      case FactorClass::shoulder:
        out.meaning = "Shoulder singularity: " + said +
                      ", so turning the first joint moves it only along a direction the next "
                      "joints already cover.";
        break;
      case FactorClass::elbow:
        out.meaning = "Elbow singularity: " + said + ": the arm is at the boundary of its reach.";
        break;
      default:
        out.meaning = "Prismatic singularity: " + said + ", so that joint adds no new direction.";
        break;
    }
    return out;
  }
  out.klass = FactorClass::coupled;
  const std::string direction =
      std::visit([&](const auto& x) { return m.degenerate_direction(x); }, at[0]);
  out.meaning =
      "Coupled singularity: none of the wrist, shoulder, elbow and prismatic conditions holds at "
      "all the tested points; " +
      direction + " at the first.";
  out.evidence =
      "none of the wrist, shoulder, elbow and prismatic conditions holds at all the points, "
      "checked at " +
      counted + tolerances + "; " + direction;
  return out;
}

namespace {

/// Trial rational values: half-angle tangents for revolute joints, lengths for prismatic ones.
const std::array<numeric, 7>& trial_values() {
  static const std::array<numeric, 7> t{numeric(1, 3), numeric(-1, 2), numeric(2),    numeric(1, 5),
                                        numeric(-3),   numeric(3, 4),  numeric(-2, 7)};
  return t;
}

void assign(GiNaC::exmap& m, const TrigRing& ring, int j, const numeric& t) {
  if (const TrigVariable* p = ring.joint_pair(j)) {
    m[p->cos] = (1 - t * t) / (1 + t * t);
    m[p->sin] = 2 * t / (1 + t * t);
  } else {
    m[*ring.joint_plain(j)] = t;
  }
}

/// g(c, s) at c = (1 - t^2) / (1 + t^2), s = 2t / (1 + t^2), times (1 + t^2)^D, D the total
/// degree of g in c and s: a polynomial in t whose real roots are the points of g = 0 on the
/// circle but (-1, 0) (the numerator of the substituted g times a power of 1 + t^2, which has no
/// real roots).
ex tangent_numerator(const ex& g, const GiNaC::symbol& c, const GiNaC::symbol& s,
                     const GiNaC::symbol& t) {
  const ex e = g.expand();
  const GiNaC::exvector terms =
      GiNaC::is_a<GiNaC::add>(e) ? GiNaC::exvector(e.begin(), e.end()) : GiNaC::exvector{e};
  int total = 0;
  for (const ex& term : terms) total = std::max(total, term.degree(c) + term.degree(s));
  ex h = 0;
  for (const ex& term : terms) {
    const int a = term.degree(c), b = term.degree(s);
    h += term.coeff(c, a).coeff(s, b) * GiNaC::pow(1 - t * t, a) * GiNaC::pow(2 * t, b) *
         GiNaC::pow(1 + t * t, total - a - b);
  }
  return h.expand();
}

/// Rational roots of a univariate polynomial over Q (its linear factors over Q).
std::vector<numeric> rational_roots(const ex& h, const GiNaC::symbol& x) {
  std::vector<numeric> out;
  const ex e = h.expand();
  // Degree at most 2 with rational coefficients: the roots by the formula, rational exactly when
  // the discriminant is the square of a rational; else the factorisation.
  const int degree = e.degree(x);
  std::array<numeric, 3> k;
  bool small = degree <= 2;
  for (int i = 0; i < 3 && small; ++i) {
    const ex c = e.coeff(x, i);
    small = rational(c);
    if (small) k[static_cast<std::size_t>(i)] = GiNaC::ex_to<numeric>(c);
  }
  if (small) {
    if (degree == 1) out.push_back(-k[0] / k[1]);
    if (degree == 2) {
      const numeric d = k[1] * k[1] - 4 * k[2] * k[0];
      if (d.is_zero()) out.push_back(-k[1] / (2 * k[2]));
      const numeric p = d.numer(), q = d.denom();
      const numeric rp = d.is_positive() ? GiNaC::isqrt(p) : 0, rq = GiNaC::isqrt(q);
      if (d.is_positive() && rp * rp == p && rq * rq == q) {
        out.push_back((-k[1] - rp / rq) / (2 * k[2]));
        out.push_back((-k[1] + rp / rq) / (2 * k[2]));
      }
    }
    return out;
  }
  const ex f = GiNaC::factor(e);
  const GiNaC::exvector parts =
      GiNaC::is_a<GiNaC::mul>(f) ? GiNaC::exvector(f.begin(), f.end()) : GiNaC::exvector{f};
  for (ex part : parts) {
    if (GiNaC::is_a<GiNaC::power>(part)) part = part.op(0);
    part = part.expand();
    if (part.degree(x) != 1) continue;
    const ex a = part.coeff(x, 1), b = part.coeff(x, 0);
    if (rational(a) && rational(b))
      out.push_back(-GiNaC::ex_to<numeric>(b) / GiNaC::ex_to<numeric>(a));
  }
  return out;
}

}  // namespace

namespace {
/// A double as a GiNaC number; subnormal values (a Newton step can land on 1e-320) are taken as
/// zero, since CLN's conversion of a subnormal double throws a floating-point underflow.
numeric numeric_of(double x) { return std::abs(x) < 1e-300 ? numeric(0) : numeric(x); }
/// Roots in ascending order: rational_roots follows GiNaC's factor order, which changes from one
/// process to the next, and the first points found are the ones the report describes.
std::vector<numeric> ascending(std::vector<numeric> roots) {
  std::sort(roots.begin(), roots.end(), [](const numeric& a, const numeric& b) { return a < b; });
  return roots;
}
}  // namespace

std::vector<ZeroSetPoint> ArmGeometry::zero_set_points(const ex& factor) const {
  const Impl& m = *impl_;
  std::vector<ZeroSetPoint> out;
  if (!m.free_parameter.empty()) return out;
  const TrigRing& ring = m.kin.ring();
  const std::vector<int> vars = ring.joints_in(factor);
  auto others = [&](GiNaC::exmap& p, std::size_t shift) {  // joints outside the factor
    for (int j = 0; j < m.n; ++j)
      if (std::find(vars.begin(), vars.end(), j) == vars.end())
        assign(p, ring, j,
               trial_values()[(static_cast<std::size_t>(j) + shift) % trial_values().size()]);
  };
  // Exact points: all factor variables but one at trial values, the last at a rational root.
  if (m.constants_exact) {
    const ex f0 = ring.normal_form(factor.subs(m.exact_constants));
    const GiNaC::symbol t("t");
    for (std::size_t v = 0; v < vars.size() && out.size() < 3; ++v)
      for (std::size_t shift = 0; shift < 4 && out.size() < 3; ++shift) {
        GiNaC::exmap p;
        for (std::size_t k = 0; k < vars.size(); ++k)
          if (k != v) assign(p, ring, vars[k], trial_values()[(k + shift) % trial_values().size()]);
        const ex g = f0.subs(p).expand();
        const int j = vars[v];
        std::vector<GiNaC::exmap> solutions;
        if (const TrigVariable* pair = ring.joint_pair(j)) {
          const ex h = tangent_numerator(g, pair->cos, pair->sin, t);
          if (!h.info(GiNaC::info_flags::rational_polynomial)) continue;
          if (g.subs(GiNaC::exmap{{pair->cos, -1}, {pair->sin, 0}}).expand().is_zero())
            solutions.push_back({{pair->cos, -1}, {pair->sin, 0}});
          for (const numeric& r : ascending(h.is_zero() ? std::vector<numeric>{numeric(1, 3)}
                                                        : rational_roots(h, t))) {
            GiNaC::exmap s;
            assign(s, ring, j, r);
            solutions.push_back(s);
          }
        } else {
          const GiNaC::symbol x = *ring.joint_plain(j);
          if (!g.info(GiNaC::info_flags::rational_polynomial)) continue;
          for (const numeric& r : ascending(g.is_zero() ? std::vector<numeric>{numeric(1, 3)}
                                                        : rational_roots(g.subs(x == t), t)))
            solutions.push_back({{x, r}});
        }
        for (const auto& s : solutions) {
          if (out.size() >= 3) break;
          ZeroSetPoint z{p, true};
          for (const auto& [k, val] : s) z.values[k] = val;
          others(z.values, shift + out.size());
          if (!ring.normal_form(f0.subs(z.values)).is_zero()) continue;  // guard: exact zero
          out.push_back(std::move(z));
        }
      }
  }
  if (out.size() >= 2) return out;
  // Floating-point points: Newton projection onto f = 0 from seeded random configurations.
  NumericTrigPolynomial poly;
  try {
    poly = to_numeric_polynomial(factor, ring, m.kin.chain());
  } catch (const InputError&) {
    return out;
  }
  const auto nj = static_cast<std::size_t>(m.n);
  auto eval = [&](const std::vector<double>& q, std::vector<double>& grad, double& magnitude) {
    double value = 0;
    magnitude = 0;
    std::fill(grad.begin(), grad.end(), 0.0);
    std::vector<double> f(nj), df(nj);
    for (const NumericTrigTerm& term : poly.terms) {
      for (std::size_t j = 0; j < nj; ++j) {
        const double c = std::cos(q[j]), s = std::sin(q[j]);
        const int a = term.cos_power[j], b = term.sin_power[j], p = term.plain_power[j];
        f[j] = std::pow(c, a) * std::pow(s, b) * std::pow(q[j], p);
        df[j] = 0;
        if (a) df[j] -= a * std::pow(c, a - 1) * std::pow(s, b + 1) * std::pow(q[j], p);
        if (b) df[j] += b * std::pow(c, a + 1) * std::pow(s, b - 1) * std::pow(q[j], p);
        if (p) df[j] += p * std::pow(c, a) * std::pow(s, b) * std::pow(q[j], p - 1);
      }
      double prod = term.coefficient;
      for (std::size_t j = 0; j < nj; ++j) prod *= f[j];
      for (std::size_t j = 0; j < nj; ++j) {  // product rule
        if (df[j] == 0) continue;
        double g = term.coefficient * df[j];
        for (std::size_t k = 0; k < nj; ++k)
          if (k != j) g *= f[k];
        grad[j] += g;
      }
      value += prod;
      magnitude += std::abs(prod);
    }
    return value;
  };
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), length(-m.size, m.size);
  for (int attempt = 0; attempt < 16 && out.size() < 4; ++attempt) {
    std::vector<double> q(nj), grad(nj);
    for (std::size_t j = 0; j < nj; ++j) q[j] = m.revolute[j] ? angle(rng) : length(rng);
    double magnitude = 0, value = 0;
    for (int it = 0; it < 60; ++it) {
      value = eval(q, grad, magnitude);
      if (std::abs(value) <= 1e-14 * magnitude) break;
      double g2 = 0;
      for (double g : grad) g2 += g * g;
      if (!(g2 > 0)) break;
      for (std::size_t j = 0; j < nj; ++j) q[j] -= value / g2 * grad[j];
    }
    value = eval(q, grad, magnitude);
    if (!(std::abs(value) <= 1e-12 * magnitude) || !std::isfinite(value)) continue;
    ZeroSetPoint z;
    for (int j = 0; j < m.n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      if (const TrigVariable* p = ring.joint_pair(j)) {
        z.values[p->cos] = numeric_of(std::cos(q[uj]));
        z.values[p->sin] = numeric_of(std::sin(q[uj]));
      } else {
        z.values[*ring.joint_plain(j)] = numeric_of(q[uj]);
      }
    }
    out.push_back(std::move(z));
  }
  return out;
}

GeometricClass ArmGeometry::classify_factor(const ex& factor) const {
  return classify_at(zero_set_points(factor), "points of the zero set");
}

}  // namespace singscope::symbolic
