// The singular set of a non-square (or square) Jacobian as families with witnesses; the method is
// described in singular_set.hpp.
#include "singscope/symbolic/singular_set.hpp"

#include <cln/float.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "singscope/symbolic/compound_angles.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/minimal_primes.hpp"
#include "singscope/symbolic/polynomial_factors.hpp"
#include "singscope/symbolic/real_roots.hpp"
#include "singscope/symbolic/real_zero_in_limits.hpp"
#include "singscope/symbolic/trig_factorization.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::numeric;
using GiNaC::symbol;

/// Thrown inside when the Groebner-basis budget is spent.
struct BudgetSpent {};

/// Every Groebner basis of this stage goes through here: counted against the budget of bases,
/// and (GroebnerWorkLimit, in scope around the whole stage) against the bytes of big-integer
/// coefficients they allocate; either limit ends the decomposition with BudgetSpent.
class Work {
 public:
  /// `stage`: the coefficient limit around the whole stage; a tighter limit nested inside it (a
  /// family's prime decomposition) is not the stage's and its WorkLimitError passes through.
  Work(int budget, Deadline deadline, const GroebnerWorkLimit* stage = nullptr)
      : budget_(budget), deadline_(deadline), stage_(stage) {}
  std::vector<ex> basis(const std::vector<ex>& g, const std::vector<symbol>& v,
                        MonomialOrder order = MonomialOrder::degrevlex) {
    spend();
    return counted([&] { return groebner_basis(g, v, order, 0, deadline_); });
  }
  IdealSummary summary(const std::vector<ex>& g, const std::vector<symbol>& v) {
    spend();
    return counted([&] { return summarize_ideal(g, v, deadline_); });
  }
  std::vector<ex> eliminate_z(const std::vector<ex>& g, const symbol& z,
                              const std::vector<symbol>& keep) {
    spend();
    return counted([&] { return eliminate(g, {z}, keep, deadline_); });
  }
  /// f in <g>: adding f leaves the reduced basis unchanged (reduced bases are canonical).
  bool ideal_member(const ex& f, const std::vector<ex>& g, const std::vector<symbol>& v) {
    const auto without = basis(g, v);
    std::vector<ex> more = g;
    more.push_back(f);
    const auto with = basis(more, v);
    if (with.size() != without.size()) return false;
    for (std::size_t i = 0; i < with.size(); ++i) {
      if (!(with[i] - without[i]).expand().is_zero()) return false;
    }
    return true;
  }
  /// Block order dp(eliminated) dp(keep): the elements free of `eliminated`.
  std::vector<ex> eliminate_all(const std::vector<ex>& g, const std::vector<symbol>& eliminated,
                                const std::vector<symbol>& keep) {
    spend();
    return counted([&] { return eliminate(g, eliminated, keep, deadline_); });
  }
  /// Counted as one basis; the procedure's own work is bounded by `steps` (minimal_primes.hpp).
  MinimalPrimes primes(const std::vector<ex>& g, const std::vector<symbol>& v,
                       std::uint64_t steps) {
    spend();
    return counted([&] { return minimal_primes(g, v, steps, deadline_); });
  }
  /// Singular's factorising algorithm (factorising_bases), counted as one basis.
  std::vector<std::vector<ex>> factorising(const std::vector<ex>& g, const std::vector<symbol>& v) {
    spend();
    return counted([&] { return factorising_bases(g, v, deadline_); });
  }
  bool radical_member(const ex& f, const std::vector<ex>& g, const std::vector<symbol>& v) {
    spend();
    return counted([&] { return in_radical(f, g, v, deadline_); });
  }
  int used() const { return used_; }
  /// True once the coefficient limit (rather than the count of bases) stopped a computation.
  bool coefficients_spent() const { return coefficients_spent_; }

 private:
  void spend() {
    if (used_ >= budget_ || coefficients_spent_) throw BudgetSpent{};
    ++used_;
  }
  template <class F>
  auto counted(F&& f) -> decltype(f()) {
    try {
      return f();
    } catch (const WorkLimitError&) {
      if (stage_ != nullptr && !stage_->exhausted()) throw;  // a nested limit's
      coefficients_spent_ = true;
      throw BudgetSpent{};
    }
  }
  bool coefficients_spent_ = false;
  int budget_;
  int used_ = 0;
  Deadline deadline_;
  const GroebnerWorkLimit* stage_;
};

/// The ring's joint variables as polynomial variables, with the circle relations.
struct Variables {
  std::vector<symbol> all;
  std::vector<ex> circles;
  /// per joint: (cos, sin) for revolute, plain variable for prismatic
  std::vector<std::optional<std::pair<symbol, symbol>>> pair;
  std::vector<std::optional<symbol>> plain;
};

Variables variables_of(const TrigRing& ring) {
  Variables v;
  for (int j = 0; j < ring.joints(); ++j) {
    if (const TrigVariable* p = ring.joint_pair(j)) {
      v.all.push_back(p->cos);
      v.all.push_back(p->sin);
      v.circles.push_back(p->cos * p->cos + p->sin * p->sin - 1);
      v.pair.emplace_back(std::make_pair(p->cos, p->sin));
      v.plain.emplace_back();
    } else {
      v.plain.push_back(ring.joint_plain(j));
      v.all.push_back(*v.plain.back());
      v.pair.emplace_back();
    }
  }
  return v;
}

std::vector<ex> with_circles(std::vector<ex> g, const Variables& v) {
  g.insert(g.end(), v.circles.begin(), v.circles.end());
  return g;
}

/// True iff the variables of e belong to one joint.
bool single_joint(const ex& e, const Variables& v) {
  int seen = -1;
  for (std::size_t j = 0; j < v.pair.size(); ++j) {
    const bool has =
        v.pair[j] ? (e.has(v.pair[j]->first) || e.has(v.pair[j]->second)) : e.has(*v.plain[j]);
    if (!has) continue;
    if (seen >= 0) return false;
    seen = static_cast<int>(j);
  }
  return true;
}

/// The distinct non-constant irreducible factors of e over Q.
std::vector<ex> irreducible_factors(const ex& e) { return polynomial_factors(e).factors; }

std::vector<ex> by_text(std::vector<ex> list) {
  std::vector<std::pair<std::string, ex>> keyed;
  for (auto& e : list) keyed.emplace_back(to_text(e), e);
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) {
    return a.first.size() != b.first.size() ? a.first.size() < b.first.size() : a.first < b.first;
  });
  list.clear();
  for (auto& [text, e] : keyed) list.push_back(e);
  return list;
}

/// Factorising Groebner decomposition: leaves are reduced bases none of whose elements (other
/// than ones in a single joint's variables, kept whole like the circle relations) factors.
void split(const std::vector<ex>& generators, const std::vector<symbol>& vars, const Variables& v,
           Work& work, std::set<std::string>& seen, std::vector<std::vector<ex>>& leaves,
           bool keep_single_joint) {
  const std::vector<ex> basis = work.basis(generators, vars);
  if (basis.size() == 1 && basis.front().is_equal(1)) return;
  // Reduced bases are canonical: an ideal met before (by another branch) is skipped.
  std::string key;
  for (const auto& b : basis) key += to_text(b) + ";";
  if (!seen.insert(key).second) return;
  // Elements and factors in the order of their text, so that the pieces do not depend on
  // GiNaC's run-dependent term order.
  for (const auto& b : by_text(basis)) {
    if (keep_single_joint && single_joint(b, v)) continue;
    const PolynomialFactors found = polynomial_factors(b);
    if (found.irreducible || found.factors.empty()) continue;
    const auto factors = by_text(found.factors);
    for (const auto& g : factors) {
      std::vector<ex> next = basis;
      next.push_back(g);
      split(next, vars, v, work, seen, leaves, keep_single_joint);
    }
    return;
  }
  leaves.push_back(basis);
}

bool same_list(const std::vector<ex>& a, const std::vector<ex>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_equal(b[i])) return false;
  }
  return true;
}

/// V(a) ⊆ V(b): every element of b vanishes on V(a).
bool contained(const std::vector<ex>& a, const std::vector<ex>& b, const Variables& v, Work& work) {
  const auto ga = with_circles(a, v);
  for (const auto& f : b) {
    if (!work.radical_member(f, ga, v.all)) return false;
  }
  return true;
}

/// A short irredundant set of equations generating the same ideal as `basis` with the circle
/// relations (ideal membership, not radical membership: 1 - cos q4 alone has the zero set of
/// {sin q4, 1 - cos q4} but a double root, which would make projections onto it ill-conditioned).
std::vector<ex> short_equations(std::vector<ex> basis, const TrigRing& ring, const Variables& v,
                                Work& work) {
  for (auto& b : basis) b = ring.normal_form(b);
  basis.erase(std::remove_if(basis.begin(), basis.end(), [](const ex& b) { return b.is_zero(); }),
              basis.end());
  std::stable_sort(basis.begin(), basis.end(), [](const ex& a, const ex& b) {
    const auto size = [](const ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; };
    return size(a) < size(b);
  });
  std::vector<ex> kept;
  for (const auto& b : basis) {
    if (kept.empty() || !work.ideal_member(b, with_circles(kept, v), v.all)) kept.push_back(b);
  }
  // A later equation may make an earlier one redundant.
  for (std::size_t i = kept.size(); i-- > 0 && kept.size() > 1;) {
    std::vector<ex> others = kept;
    others.erase(others.begin() + static_cast<long>(i));
    if (work.ideal_member(kept[i], with_circles(others, v), v.all)) kept = others;
  }
  // Canonical sign and integer content, as factor_trig prints factors.
  for (auto& k : kept) {
    const TrigFactorization f = factor_trig(k, ring);
    if (f.factors.size() == 1 && f.factors.front().multiplicity == 1)
      k = f.factors.front().expression;
  }
  return kept;
}

// ---------------------------------------------------------------------------------------------
// Witnesses

/// A random rational in [-range, range] with a small denominator.
/// A random rational in [-range, range], never 0 or +-1 (as a half-angle tangent those are the
/// special angles 0 and +-pi/2, where families of arms meet).
numeric random_rational(std::mt19937_64& rng, int range = 2) {
  std::uniform_int_distribution<int> den(3, 11);
  const int d = den(rng);
  std::uniform_int_distribution<int> num(-range * d, range * d);
  for (;;) {
    const numeric t(num(rng), d);
    if (!t.is_zero() && t != 1 && t != -1) return t;
  }
}

/// The angle with half-angle tangent t: cos = (1 - t^2)/(1 + t^2), sin = 2t/(1 + t^2).
std::pair<numeric, numeric> rational_angle(const numeric& t) {
  const numeric d = 1 + t * t;
  return {(1 - t * t) / d, 2 * t / d};
}

std::string angle_text(const numeric& c, const numeric& s) {
  if (s.is_zero()) return c.is_positive() ? "0" : "pi";
  if (c.is_zero()) return s.is_positive() ? "pi/2" : "-pi/2";
  return "atan2(" + to_text(s) + ", " + to_text(c) + ")";
}

/// The double x exactly, as a rational.
numeric exact_rational(double x) {
  int exponent = 0;
  const double mantissa = std::frexp(x, &exponent);
  const auto digits = static_cast<long>(std::ldexp(mantissa, 53));
  return numeric(digits) * numeric(2).power(exponent - 53);
}

/// Floating-point underflow in CLN (GiNaC's numbers) gives zero instead of an exception while
/// alive: the numeric witness search evaluates far from any solution.
class UnderflowToZero {
 public:
  UnderflowToZero() : saved_(cln::cl_inhibit_floating_point_underflow) {
    cln::cl_inhibit_floating_point_underflow = true;
  }
  ~UnderflowToZero() { cln::cl_inhibit_floating_point_underflow = saved_; }
  UnderflowToZero(const UnderflowToZero&) = delete;
  UnderflowToZero& operator=(const UnderflowToZero&) = delete;

 private:
  bool saved_;
};

double to_double(const ex& e) { return GiNaC::ex_to<numeric>(GiNaC::evalf(e)).to_double(); }

/// Solves the zero-dimensional system `eqs` in the joints `open` (the others fixed in `fix`)
/// for a real solution with rational half-angle tangents (shifted by a random rational angle per
/// joint so that no solution sits at the chart's point at infinity). Adds it to `fix`.
bool solve_rational(const std::vector<ex>& eqs, const std::vector<int>& open, const Variables& v,
                    exmap& fix, Work& work, std::mt19937_64& rng) {
  std::vector<symbol> u;
  exmap to_u;
  std::vector<std::pair<numeric, numeric>> shift;
  for (int j : open) {
    const symbol uj("u" + std::to_string(j));
    u.push_back(uj);
    if (v.pair[static_cast<std::size_t>(j)]) {
      const auto [c0, s0] = rational_angle(random_rational(rng, 3));
      shift.emplace_back(c0, s0);
      const ex d = 1 + uj * uj;
      const ex c = (1 - uj * uj) / d, s = 2 * uj / d;  // angle 2 atan(u), then + shift
      to_u[v.pair[static_cast<std::size_t>(j)]->first] = c0 * c - s0 * s;
      to_u[v.pair[static_cast<std::size_t>(j)]->second] = s0 * c + c0 * s;
    } else {
      shift.emplace_back(1, 0);
      to_u[*v.plain[static_cast<std::size_t>(j)]] = uj;
    }
  }
  std::vector<ex> polys;
  for (const auto& e : eqs) {
    const ex p = GiNaC::numer(GiNaC::normal(e.subs(fix).subs(to_u)));
    if (!p.is_zero()) polys.push_back(p.expand());
  }
  if (polys.empty()) return false;
  const auto lex = work.basis(polys, u, MonomialOrder::lex);
  if (lex.size() == 1 && lex.front().is_equal(1)) return false;
  // Back substitution from the last variable: the elements in u_i, ..., u_k only, evaluated at
  // the values found, have the value of u_i among the rational roots of their gcd.
  exmap values;
  for (std::size_t i = u.size(); i-- > 0;) {
    ex g = 0;
    for (const auto& b : lex) {
      bool later_only = b.has(u[i]);
      for (std::size_t k = 0; k < i && later_only; ++k) later_only = !b.has(u[k]);
      if (!later_only) continue;
      g = GiNaC::gcd(g, b.subs(values).expand());
    }
    if (g.is_zero()) return false;  // u_i is not determined: the slice was not zero-dimensional
    const auto roots = rational_roots(g, u[i]);
    if (roots.empty()) return false;
    values[u[i]] = roots[std::uniform_int_distribution<std::size_t>(0, roots.size() - 1)(rng)];
  }
  for (const auto& [sym, value] : to_u) fix[sym] = value.subs(values);
  for (const auto& e : eqs) {
    if (!e.subs(fix).expand().is_zero())
      return false;  // a spurious root (e.g. cleared denominator)
  }
  return true;
}

/// The largest absolute coefficient of the polynomial e (1 for 0), to make tolerances relative.
double coefficient_scale(const ex& e, const Variables& v) {
  exmap ones;
  for (const auto& x : v.all) ones[x] = 1;
  double largest = 0;
  const ex expanded = e.expand();
  const auto absorb = [&](const ex& term) {
    largest = std::max(largest, std::abs(to_double(term.subs(ones))));
  };
  if (GiNaC::is_a<GiNaC::add>(expanded)) {
    for (const auto& term : expanded) absorb(term);
  } else {
    absorb(expanded);
  }
  return largest > 0 ? largest : 1;
}

/// Gauss-Newton in the joint angles on `eqs` with `fixed` joints held: a numeric real point.
/// Starting angles of the open joints are drawn from `ranges` (per joint) when given, else from
/// [-pi, pi].
std::optional<std::vector<double>> solve_numeric(
    const std::vector<ex>& given, const std::vector<int>& open, const Variables& v,
    const std::vector<double>& start, const TrigRing& ring, std::mt19937_64& rng,
    const std::vector<std::pair<double, double>>* ranges = nullptr, int attempts = 8) {
  // Each equation square-free (a double root stalls Newton) and scaled to largest coefficient 1.
  exmap ones;
  for (const auto& x : v.all) ones[x] = 1;
  std::vector<ex> eqs;
  for (const auto& e : given) {
    ex expanded = 1;
    for (const auto& f : irreducible_factors(e)) expanded *= f;
    expanded = expanded.expand();
    numeric largest = 0;
    const auto absorb = [&](const ex& term) {
      const numeric c = GiNaC::abs(GiNaC::ex_to<numeric>(term.subs(ones)));
      if (largest < c) largest = c;
    };
    if (GiNaC::is_a<GiNaC::add>(expanded)) {
      for (const auto& term : expanded) absorb(term);
    } else {
      absorb(expanded);
    }
    if (!largest.is_zero()) eqs.push_back((expanded / largest).expand());
  }
  const UnderflowToZero underflow;
  std::vector<std::vector<ex>> derivative(eqs.size());
  for (std::size_t i = 0; i < eqs.size(); ++i) {
    for (int j : open) derivative[i].push_back(ring.d_dq(eqs[i], j).expand());
  }
  const auto point_of = [&](const std::vector<double>& q) {
    exmap m;
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (v.pair[j]) {
        m[v.pair[j]->first] = std::cos(q[j]);
        m[v.pair[j]->second] = std::sin(q[j]);
      } else {
        m[*v.plain[j]] = q[j];
      }
    }
    return m;
  };
  for (int attempt = 0; attempt < attempts; ++attempt) {
    std::vector<double> q = start;
    for (int j : open) {
      const auto idx = static_cast<std::size_t>(j);
      std::uniform_real_distribution<double> angle(ranges ? (*ranges)[idx].first : -M_PI,
                                                   ranges ? (*ranges)[idx].second : M_PI);
      q[idx] = angle(rng);
    }
    for (int iteration = 0; iteration < 60; ++iteration) {
      const exmap m = point_of(q);
      Eigen::VectorXd f(static_cast<Eigen::Index>(eqs.size()));
      Eigen::MatrixXd d(static_cast<Eigen::Index>(eqs.size()),
                        static_cast<Eigen::Index>(open.size()));
      for (std::size_t i = 0; i < eqs.size(); ++i) {
        f(static_cast<Eigen::Index>(i)) = to_double(eqs[i].subs(m));
        for (std::size_t k = 0; k < open.size(); ++k) {
          d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
              to_double(derivative[i][k].subs(m));
        }
      }
      if (f.norm() < 1e-14) {
        for (int j : open) {  // angles into (-pi, pi]
          if (v.pair[static_cast<std::size_t>(j)]) {
            double& x = q[static_cast<std::size_t>(j)];
            x = std::remainder(x, 2 * M_PI);
          }
        }
        return q;
      }
      const Eigen::VectorXd step = d.completeOrthogonalDecomposition().solve(-f);
      for (std::size_t k = 0; k < open.size(); ++k)
        q[static_cast<std::size_t>(open[k])] += step(static_cast<Eigen::Index>(k));
    }
  }
  return std::nullopt;
}

int numeric_rank(const ExMatrix& M, const exmap& point) {
  const UnderflowToZero underflow;
  Eigen::MatrixXd m(static_cast<Eigen::Index>(M.size()),
                    static_cast<Eigen::Index>(M.front().size()));
  for (std::size_t r = 0; r < M.size(); ++r) {
    for (std::size_t c = 0; c < M[r].size(); ++c) {
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          to_double(M[r][c].subs(point));
    }
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const auto& sigma = svd.singularValues();
  const double scale = std::max(1.0, sigma.size() ? sigma(0) : 0.0);
  int rank = 0;
  for (Eigen::Index i = 0; i < sigma.size(); ++i) rank += sigma(i) > 1e-8 * scale ? 1 : 0;
  return rank;
}

/// True when some polynomial of `polys` in one joint's variables has no real zero: a revolute
/// joint's by a Sturm count of its half-angle form (t = tan(q/2)) plus the value at q = pi, a
/// prismatic joint's by a Sturm count. Then V(polys) has no real point.
bool proved_no_real_point(const std::vector<ex>& polys, const Variables& v) {
  const symbol t("t");
  for (const auto& p : polys) {
    if (GiNaC::is_a<numeric>(p) || !single_joint(p, v)) continue;
    for (std::size_t j = 0; j < v.pair.size(); ++j) {
      if (v.pair[j] && (p.has(v.pair[j]->first) || p.has(v.pair[j]->second))) {
        const auto& [c, s] = *v.pair[j];
        const ex at_pi = p.subs(exmap{{c, -1}, {s, 0}}).expand();
        const ex half = GiNaC::numer(
            GiNaC::normal(p.subs(exmap{{c, (1 - t * t) / (1 + t * t)}, {s, 2 * t / (1 + t * t)}})));
        if (!at_pi.is_zero() &&
            (GiNaC::is_a<numeric>(half) || count_real_roots(half.expand(), t) == 0))
          return true;
      } else if (v.plain[j] && p.has(*v.plain[j])) {
        if (count_real_roots(p.subs(*v.plain[j] == t).expand(), t) == 0) return true;
      }
    }
  }
  return false;
}

struct WitnessSearch {
  const ExMatrix& M;
  const TrigRing& ring;
  const Variables& v;
  Work& work;
  std::mt19937_64& rng;
  const std::vector<std::string>& names;
  const SingularSetOptions& options;

  /// A slice of V(eqs): values for the fixed joints, the joints left open, its dimension.
  struct Slice {
    exmap fix;
    std::vector<int> open;
  };

  void fix_joint(int j, exmap& into) {
    if (v.pair[static_cast<std::size_t>(j)]) {
      const auto [c, s] = rational_angle(random_rational(rng));
      into[v.pair[static_cast<std::size_t>(j)]->first] = c;
      into[v.pair[static_cast<std::size_t>(j)]->second] = s;
    } else {
      into[*v.plain[static_cast<std::size_t>(j)]] = random_rational(rng);
    }
  }

  /// Krull dimension of V(eqs) with `at` substituted, in the joints `still_open`.
  int slice_dimension(const std::vector<ex>& eqs, const exmap& at,
                      const std::vector<int>& still_open) {
    std::vector<ex> g;
    std::vector<symbol> vars;
    for (int j : still_open) {
      if (v.pair[static_cast<std::size_t>(j)]) {
        const auto& [c, s] = *v.pair[static_cast<std::size_t>(j)];
        vars.push_back(c);
        vars.push_back(s);
        g.push_back(c * c + s * s - 1);
      } else {
        vars.push_back(*v.plain[static_cast<std::size_t>(j)]);
      }
    }
    for (const auto& e : eqs) g.push_back(e.subs(at).expand());
    if (vars.empty()) {
      return std::all_of(g.begin(), g.end(), [](const ex& e) { return e.is_zero(); }) ? 0 : -1;
    }
    return work.summary(g, vars).dimension;
  }

  /// Free joints at random rational angles, then joints of the equations fixed the same way
  /// (in a random order after the first try) while the dimension drops, down to zero.
  std::optional<Slice> slice(const std::vector<ex>& eqs, const std::vector<int>& involved,
                             bool shuffle) {
    Slice sl;
    for (int j = 0; j < ring.joints(); ++j) {
      if (std::find(involved.begin(), involved.end(), j) == involved.end()) fix_joint(j, sl.fix);
    }
    sl.open = involved;
    if (shuffle) std::shuffle(sl.open.begin(), sl.open.end(), rng);
    int dim = slice_dimension(eqs, sl.fix, sl.open);
    if (dim < 0) return std::nullopt;
    for (std::size_t k = 0; dim > 0 && k < sl.open.size();) {
      bool fixed = false;
      for (int tries = 0; tries < 3 && !fixed; ++tries) {
        exmap trial = sl.fix;
        fix_joint(sl.open[k], trial);
        std::vector<int> rest = sl.open;
        rest.erase(rest.begin() + static_cast<long>(k));
        const int d = slice_dimension(eqs, trial, rest);
        if (d == dim - 1) {
          sl.fix = trial;
          sl.open = rest;
          dim = d;
          fixed = true;
        }
      }
      if (!fixed) ++k;
    }
    if (dim != 0) return std::nullopt;
    return sl;
  }

  SingularWitness exact_witness(const exmap& solved) const {
    SingularWitness w;
    w.exact = true;
    w.point = solved;
    for (int j = 0; j < ring.joints(); ++j) {
      if (v.pair[static_cast<std::size_t>(j)]) {
        const auto& [c, s] = *v.pair[static_cast<std::size_t>(j)];
        const numeric cn = GiNaC::ex_to<numeric>(solved.at(c)),
                      sn = GiNaC::ex_to<numeric>(solved.at(s));
        w.values.push_back({names[static_cast<std::size_t>(j)], angle_text(cn, sn), true});
        w.q.push_back(std::atan2(sn.to_double(), cn.to_double()));
      } else {
        const numeric x = GiNaC::ex_to<numeric>(solved.at(*v.plain[static_cast<std::size_t>(j)]));
        w.values.push_back({names[static_cast<std::size_t>(j)], to_text(x), true});
        w.q.push_back(x.to_double());
      }
    }
    return w;
  }

  /// Gauss-Newton on a slice: the open joints numerically, the fixed ones exact.
  std::optional<SingularWitness> numeric_witness(const std::vector<ex>& eqs, const Slice& sl) {
    const int n = ring.joints();
    std::vector<double> start(static_cast<std::size_t>(n), 0.0);
    auto is_open = [&](int j) {
      return std::find(sl.open.begin(), sl.open.end(), j) != sl.open.end();
    };
    for (int j = 0; j < n; ++j) {
      if (is_open(j)) continue;
      const auto idx = static_cast<std::size_t>(j);
      start[idx] = v.pair[idx] ? std::atan2(to_double(sl.fix.at(v.pair[idx]->second)),
                                            to_double(sl.fix.at(v.pair[idx]->first)))
                               : to_double(sl.fix.at(*v.plain[idx]));
    }
    const auto found = solve_numeric(eqs, sl.open, v, start, ring, rng);
    if (!found) return std::nullopt;
    return snap(eqs, sl, *found);
  }

  /// The numeric point q of a slice with every open angle within 1e-7 of a multiple of pi/2 made
  /// exact; exact throughout when the rest then has a rational solution.
  std::optional<SingularWitness> snap(const std::vector<ex>& eqs, const Slice& given,
                                      const std::vector<double>& q) {
    const int n = ring.joints();
    Slice sl = given;
    for (std::size_t k = 0; k < sl.open.size();) {
      const auto idx = static_cast<std::size_t>(sl.open[k]);
      const double quarter = std::round(q[idx] / (M_PI / 2));
      if (!v.pair[idx] || std::abs(q[idx] - quarter * M_PI / 2) > 1e-7) {
        ++k;
        continue;
      }
      static const int cosines[4] = {1, 0, -1, 0}, sines[4] = {0, 1, 0, -1};
      const int r = ((static_cast<int>(quarter) % 4) + 4) % 4;
      sl.fix[v.pair[idx]->first] = cosines[r];
      sl.fix[v.pair[idx]->second] = sines[r];
      sl.open.erase(sl.open.begin() + static_cast<long>(k));
    }
    if (sl.open.size() < given.open.size()) {
      exmap solved = sl.fix;
      if (sl.open.empty()) {
        if (std::all_of(eqs.begin(), eqs.end(),
                        [&](const ex& e) { return e.subs(solved).expand().is_zero(); })) {
          return exact_witness(solved);
        }
      } else if (solve_rational(eqs, sl.open, v, solved, work, rng)) {
        return exact_witness(solved);
      }
    }
    auto is_open = [&](int j) {
      return std::find(sl.open.begin(), sl.open.end(), j) != sl.open.end();
    };
    SingularWitness w;
    w.q = q;
    for (int j = 0; j < n; ++j) {
      const auto idx = static_cast<std::size_t>(j);
      const double x = q[idx] + 0.0;
      if (v.pair[idx]) {
        const auto& [c, s] = *v.pair[idx];
        if (!is_open(j)) {
          w.point[c] = sl.fix.at(c);
          w.point[s] = sl.fix.at(s);
          w.values.push_back(
              {names[idx],
               angle_text(GiNaC::ex_to<numeric>(sl.fix.at(c)), GiNaC::ex_to<numeric>(sl.fix.at(s))),
               true});
        } else {
          w.point[c] = exact_rational(std::cos(x));
          w.point[s] = exact_rational(std::sin(x));
          w.values.push_back({names[idx], to_decimal(exact_rational(x), 17), false});
        }
      } else if (!is_open(j)) {
        w.point[*v.plain[idx]] = sl.fix.at(*v.plain[idx]);
        w.values.push_back({names[idx], to_text(sl.fix.at(*v.plain[idx])), true});
      } else {
        w.point[*v.plain[idx]] = exact_rational(x);
        w.values.push_back({names[idx], to_decimal(exact_rational(x), 17), false});
      }
    }
    return w;
  }

  /// A real point of V(eqs): exact (rational cos/sin) when some slice has a rational solution,
  /// else numeric on one of the slices tried.
  std::optional<SingularWitness> find(const std::vector<ex>& eqs, const std::vector<int>& involved,
                                      const std::vector<ex>& numeric_eqs) {
    std::vector<Slice> tried;
    for (int attempt = 0; attempt < 6; ++attempt) {
      auto sl = slice(eqs, involved, attempt > 0);
      if (!sl) continue;
      exmap solved = sl->fix;
      if (sl->open.empty() || solve_rational(eqs, sl->open, v, solved, work, rng))
        return exact_witness(solved);
      tried.push_back(std::move(*sl));
    }
    for (const auto& sl : tried) {
      if (auto w = numeric_witness(numeric_eqs, sl)) return w;
    }
    return std::nullopt;
  }

  /// The rank of J at w: exact at an exact witness, else from singular values.
  int rank_at(const SingularWitness& w) const {
    if (!w.exact) return numeric_rank(M, w.point);
    GiNaC::matrix m(static_cast<unsigned>(M.size()), static_cast<unsigned>(M.front().size()));
    for (std::size_t r = 0; r < M.size(); ++r) {
      for (std::size_t k = 0; k < M[r].size(); ++k)
        m(static_cast<unsigned>(r), static_cast<unsigned>(k)) = M[r][k];
    }
    const auto rank = exact_rank_at(m, w.point);
    if (!rank) throw std::logic_error("singular set: J is not rational at an exact witness");
    return *rank;
  }

  /// settle() for a family whose equations are too big for Groebner bases in the trig ring (one
  /// found in half-angle charts): numeric witnesses only, on slices that fix all but
  /// `c.codimension` of its joints at random rational angles (Gauss-Newton on the rest).
  void settle_numerically(SingularComponent& c, int full) {
    c.rank_on_component = -1;
    int found = 0;
    for (int attempt = 0; attempt < 12 && found < 2; ++attempt) {
      Slice sl;
      for (int j = 0; j < ring.joints(); ++j)
        if (std::find(c.joints.begin(), c.joints.end(), j) == c.joints.end()) fix_joint(j, sl.fix);
      std::vector<int> order = c.joints;
      std::shuffle(order.begin(), order.end(), rng);
      for (std::size_t k = 0; k < order.size(); ++k) {
        if (k < static_cast<std::size_t>(c.codimension))
          sl.open.push_back(order[k]);
        else
          fix_joint(order[k], sl.fix);
      }
      auto w = numeric_witness(c.equations, sl);
      if (!w) continue;
      ++found;
      const int rank = rank_at(*w);
      if (!c.witness || rank > c.rank_on_component) {
        c.witness = std::move(w);
        c.rank_on_component = rank;
      }
    }
    accept_witness(c, full);
  }

  /// Fills dimension-independent fields: witness, real, rank (checked below full).
  void settle(SingularComponent& c, int full) {
    c.rank_on_component = -1;
    std::vector<ex> polys = work.basis(with_circles(c.equations, v), v.all);
    polys.insert(polys.end(), c.equations.begin(), c.equations.end());
    if (proved_no_real_point(polys, v)) {
      c.real = false;
      return;
    }
    // The rank on the family is the largest rank at its points: of two witnesses (random
    // slices), the one with the larger rank is kept.
    for (int round = 0; round < 2; ++round) {
      auto w = find(c.equations, c.joints, polys);
      if (!w) break;
      const int rank = rank_at(*w);
      if (!c.witness || rank > c.rank_on_component ||
          (rank == c.rank_on_component && w->exact && !c.witness->exact)) {
        c.witness = std::move(w);
        c.rank_on_component = rank;
      }
    }
    accept_witness(c, full);
  }

  /// The family is real at its witness, if found; J must have rank below `full` there.
  void accept_witness(SingularComponent& c, int full) {
    if (!c.witness) return;
    c.real = true;
    c.witness_exact = c.witness->exact;
    if (c.witness_exact) c.transversality = transversality_at(M, ring, c.witness->point);
    if (c.rank_on_component >= full) {
      std::string text;
      for (const auto& e : c.equations) text += (text.empty() ? "" : ", ") + to_text(e);
      for (const auto& w : c.witness->values) text += " " + w.joint + "=" + w.text;
      throw std::logic_error(std::string("singular set: J has full rank at the ") +
                             (c.witness_exact ? "exact" : "numeric") + " witness of the family {" +
                             text + "} (a failed check)");
    }
  }
};

/// Joint limits of the families (SingularSetOptions::limits): a real point of a family inside
/// them, or the proof that there is none.
struct LimitsSearch {
  WitnessSearch& search;
  const std::vector<std::pair<double, double>>& limits;

  bool revolute(int j) const { return search.v.pair[static_cast<std::size_t>(j)].has_value(); }

  /// x in [lo - slack, hi + slack] (a revolute joint's value modulo 2 pi); a negative slack asks
  /// for a margin.
  bool inside(int j, double x, double slack) const {
    const auto [lo, hi] = limits[static_cast<std::size_t>(j)];
    const int turns = revolute(j) ? 3 : 0;
    for (int k = -turns; k <= turns; ++k) {
      const double y = x + 2 * M_PI * k;
      if (y >= lo - slack && y <= hi + slack) return true;
    }
    return false;
  }

  /// An exact value of joint j inside its limits: 0 when allowed, else a rational angle (or
  /// length) near the middle of the range.
  void free_value(int j, exmap& into) const {
    const auto idx = static_cast<std::size_t>(j);
    const auto [lo, hi] = limits[idx];
    const double mid = 0.5 * (lo + hi);
    for (long den : {1L, 1000L, 1000000L}) {
      if (revolute(j)) {
        const numeric t =
            den == 1 ? numeric(0) : numeric(std::lround(std::tan(mid / 2) * den), den);
        const auto [c, sn] = rational_angle(t);
        if (!inside(j, std::atan2(sn.to_double(), c.to_double()), -1e-9)) continue;
        into[search.v.pair[idx]->first] = c;
        into[search.v.pair[idx]->second] = sn;
        return;
      }
      const numeric x = den == 1 ? numeric(0) : numeric(std::lround(mid * den), den);
      if (!inside(j, x.to_double(), -1e-9)) continue;
      into[*search.v.plain[idx]] = x;
      return;
    }
    // A range narrower than 1e-6: its lower end, as a rational.
    if (revolute(j)) {
      into[search.v.pair[idx]->first] = exact_rational(std::cos(lo));
      into[search.v.pair[idx]->second] = exact_rational(std::sin(lo));
    } else {
      into[*search.v.plain[idx]] = exact_rational(lo);
    }
  }

  /// The configuration with the family's joints from `found` and the other joints inside their
  /// limits; exact joints (rational cos and sin with c^2 + s^2 = 1, or rational lengths given
  /// as such) are written exactly, the others with 17 digits.
  SingularWitness point_of(const exmap& found, const std::vector<int>& involved) const {
    SingularWitness w;
    w.exact = true;
    for (int j = 0; j < search.ring.joints(); ++j) {
      const auto idx = static_cast<std::size_t>(j);
      const bool in = std::find(involved.begin(), involved.end(), j) != involved.end();
      exmap here;
      if (in) {
        if (revolute(j)) {
          here[search.v.pair[idx]->first] = found.at(search.v.pair[idx]->first);
          here[search.v.pair[idx]->second] = found.at(search.v.pair[idx]->second);
        } else {
          here[*search.v.plain[idx]] = found.at(*search.v.plain[idx]);
        }
      } else {
        free_value(j, here);
      }
      for (const auto& [sym, value] : here) w.point[sym] = value;
      if (revolute(j)) {
        const numeric c = GiNaC::ex_to<numeric>(here.at(search.v.pair[idx]->first));
        const numeric sn = GiNaC::ex_to<numeric>(here.at(search.v.pair[idx]->second));
        // The angle in the joint's range (atan2 gives (-pi, pi]; a range such as the Panda's
        // q6 in [-0.0175, 3.7525] may need + 2 pi).
        const double principal = std::atan2(sn.to_double(), c.to_double());
        int turns = 0;
        const auto [lo, hi] = limits[idx];
        for (int k : {0, 1, -1})
          if (principal + 2 * M_PI * k >= lo - 1e-12 && principal + 2 * M_PI * k <= hi + 1e-12) {
            turns = k;
            break;
          }
        const double q = principal + 2 * M_PI * turns;
        w.q.push_back(q);
        const bool exact = (c * c + sn * sn - 1).is_zero() && (!in || exact_joint(found, j));
        w.exact = w.exact && exact;
        const std::string shift = turns == 0 ? "" : turns > 0 ? " + 2*pi" : " - 2*pi";
        w.values.push_back({search.names[idx],
                            exact ? angle_text(c, sn) + shift : to_decimal(exact_rational(q), 17),
                            exact, q});
      } else {
        const numeric x = GiNaC::ex_to<numeric>(here.at(*search.v.plain[idx]));
        const bool exact = !in || exact_joint(found, j);
        w.exact = w.exact && exact;
        w.q.push_back(x.to_double());
        w.values.push_back(
            {search.names[idx], exact ? to_text(x) : to_decimal(x, 17), exact, x.to_double()});
      }
    }
    return w;
  }

  /// Set by the caller for each candidate: which joints of `found` are exact.
  std::set<int> exact_joints;
  bool exact_joint(const exmap&, int j) const { return exact_joints.count(j) > 0; }

  /// The family's equations vanish at w (exactly at an exact point, else below 1e-10 of their
  /// largest coefficient) and J has rank below full there (exactly at an exact point).
  bool on_family(SingularComponent& c, const SingularWitness& w, int full) const {
    for (const auto& e : c.equations) {
      const ex value = e.subs(w.point).expand();
      if (w.exact ? !value.is_zero()
                  : std::abs(to_double(value)) > 1e-10 * coefficient_scale(e, search.v))
        return false;
    }
    c.limits_point_rank = search.rank_at(w);
    return c.limits_point_rank < full;
  }

  void settle(SingularComponent& c, int full) {
    if (limits.empty()) return;
    if (c.real == std::optional<bool>(false)) {
      c.within_limits = false;
      c.limits_method = "the family has no real point";
      return;
    }
    // 1. The witness, if its joints in the equations lie inside (with a margin of 1e-9).
    if (c.witness) {
      bool in = true;
      for (int j : c.joints) in = in && inside(j, c.witness->q[static_cast<std::size_t>(j)], -1e-9);
      if (in) {
        exact_joints.clear();
        if (c.witness->exact) exact_joints.insert(c.joints.begin(), c.joints.end());
        for (const auto& wv : c.witness->values)
          if (wv.exact)
            for (std::size_t j = 0; j < search.names.size(); ++j)
              if (search.names[j] == wv.joint) exact_joints.insert(static_cast<int>(j));
        SingularWitness w = point_of(c.witness->point, c.joints);
        if (on_family(c, w, full)) {
          c.within_limits = true;
          c.limits_method = std::string("the family's ") + (w.exact ? "exact" : "numeric") +
                            " witness lies inside the joint limits (joints the equations do not "
                            "involve set inside theirs), rank below full checked there";
          c.limits_point = std::move(w);
          return;
        }
      }
    }
    // 2. The exact search: a point inside, or a proof that none is inside.
    std::vector<symbol> vars;
    std::vector<ex> generators = c.equations;
    std::vector<GenericityJoint> joints;
    for (int j : c.joints) {
      const auto idx = static_cast<std::size_t>(j);
      if (revolute(j)) {
        const auto& [cj, sj] = *search.v.pair[idx];
        vars.push_back(cj);
        vars.push_back(sj);
        generators.push_back(cj * cj + sj * sj - 1);
        joints.push_back(GenericityJoint::revolute(search.names[idx], cj, sj));
      } else {
        vars.push_back(*search.v.plain[idx]);
        joints.push_back(GenericityJoint::prismatic(search.names[idx], *search.v.plain[idx]));
      }
      joints.back().limits = limits[idx];
    }
    const RealZeroSearch r = search_real_zero_in_limits(
        generators, vars, joints, search.options.limits_budget, search.options.deadline);
    if (r.status == RealZeroSearch::Status::none) {
      c.within_limits = false;
      c.limits_method = "no real point of the family lies inside the joint limits: " + r.reason;
      return;
    }
    if (r.status == RealZeroSearch::Status::found) {
      exact_joints.clear();
      for (int j : c.joints) {
        const auto idx = static_cast<std::size_t>(j);
        bool exact = true;
        if (revolute(j)) {
          const numeric cj = GiNaC::ex_to<numeric>(r.point.at(search.v.pair[idx]->first));
          const numeric sj = GiNaC::ex_to<numeric>(r.point.at(search.v.pair[idx]->second));
          exact = r.exact || (cj * cj + sj * sj - 1).is_zero();
        } else {
          exact = r.exact;
        }
        if (exact) exact_joints.insert(j);
      }
      // A joint with an equation of its own (cos(q5) = 0) takes one of that equation's finitely
      // many roots: an approximation within 1e-30 of a multiple of pi/2 that is such a root is
      // that root (the roots of these small equations lie far further apart).
      exmap snapped = r.point;
      std::set<int> snapped_joints = exact_joints;
      for (int j : c.joints) {
        if (!revolute(j) || exact_joints.count(j)) continue;
        const auto& [cj, sj] = *search.v.pair[static_cast<std::size_t>(j)];
        std::vector<ex> own;
        for (const auto& e : c.equations)
          if (single_joint(e, search.v) && (e.has(cj) || e.has(sj))) own.push_back(e);
        if (own.empty()) continue;
        const numeric cv = GiNaC::ex_to<numeric>(r.point.at(cj));
        const numeric sv = GiNaC::ex_to<numeric>(r.point.at(sj));
        for (const auto& [c0, s0] : {std::pair{1, 0}, {0, 1}, {-1, 0}, {0, -1}}) {
          if (GiNaC::abs(cv - c0) > numeric(1, 10).power(30) ||
              GiNaC::abs(sv - s0) > numeric(1, 10).power(30))
            continue;
          const exmap at{{cj, c0}, {sj, s0}};
          if (!std::all_of(own.begin(), own.end(),
                           [&](const ex& e) { return e.subs(at).expand().is_zero(); }))
            continue;
          snapped[cj] = c0;
          snapped[sj] = s0;
          snapped_joints.insert(j);
        }
      }
      for (const auto& [point, joints_exact] :
           {std::pair{snapped, snapped_joints}, std::pair{r.point, exact_joints}}) {
        exact_joints = joints_exact;
        SingularWitness w = point_of(point, c.joints);
        if (!on_family(c, w, full)) continue;
        c.within_limits = true;
        c.limits_method = std::string("a real point of the family inside the joint limits, ") +
                          (w.exact ? "exact" : "isolated by Sturm sequences to 1e-45") +
                          " (slices at values inside the limits), rank below full checked there";
        c.limits_point = std::move(w);
        return;
      }
    }
    // 3. Gauss-Newton from starts inside the limits.
    std::vector<double> start(search.names.size(), 0.0);
    const int attempts = 24;
    if (const auto q = solve_numeric(c.equations, c.joints, search.v, start, search.ring,
                                     search.rng, &limits, attempts)) {
      bool in = true;
      for (int j : c.joints) in = in && inside(j, (*q)[static_cast<std::size_t>(j)], -1e-9);
      if (in) {
        exmap found;
        for (int j : c.joints) {
          const auto idx = static_cast<std::size_t>(j);
          const double x = (*q)[idx];
          if (revolute(j)) {
            found[search.v.pair[idx]->first] = exact_rational(std::cos(x));
            found[search.v.pair[idx]->second] = exact_rational(std::sin(x));
          } else {
            found[*search.v.plain[idx]] = exact_rational(x);
          }
        }
        exact_joints.clear();
        SingularWitness w = point_of(found, c.joints);
        if (on_family(c, w, full)) {
          c.within_limits = true;
          c.limits_method =
              "a point of the family inside the joint limits found numerically (Gauss-Newton from "
              "starts inside the limits; the equations below 1e-10 of their largest coefficient "
              "and J of rank below full by singular values there); not exact";
          c.limits_point = std::move(w);
          return;
        }
      }
    }
    c.limits_method =
        "not known whether the family meets the joint limits: " +
        (r.reason.empty() ? std::string("the exact search found no point") : r.reason) +
        "; Gauss-Newton from " + std::to_string(attempts) +
        " starts inside the limits found no point inside them either";
  }
};

/// Proves a family irreducible, or splits it into its prime components (Irreducibility), in the
/// charts of half-angle tangents, where the circle relations are gone: for each set S of the
/// family's revolute joints, those joints at pi and the others' t_j = tan(q_j / 2), the family's
/// equations become polynomials in the t_j (numerators), whose minimal primes minAssGTZ finds.
/// Every chart is isomorphic to an open set of the torus (c_j = -1 exactly for j in S, and
/// 1 + t_j^2 = 2 / (1 + c_j) invertible), so each prime P maps back to the prime of its closure:
/// <P, (1 + c_j) t_j - s_j, circles, c_j + 1 and s_j for j in S, 1 - w prod (1 + c_j)> with t and
/// w eliminated (the unit ideal when P contains some 1 + t_j^2, which has no point of the torus).
/// Every component of the family is the closure of a component of the chart of the joints at pi
/// on all of it, so the family's components are those primes none of which contains another.
struct PrimeSplit {
  const TrigRing& ring;
  const Variables& v;
  Work& work;
  const SingularSetOptions& options;
  int joints = 0;

  /// The minimal primes when the reduced basis of <polys> is univariate polynomials in distinct
  /// variables (t4, 1 - t3^2): one prime per choice of an irreducible factor of each, prime
  /// because at most one chosen factor is not linear (Q[x]/f tensor Q[y]/(y - a) is a field;
  /// two quadratics need not give one, x^2 - 2 and y^2 - 2). nullopt: not of this form.
  std::optional<std::vector<std::vector<ex>>> evident_primes(const std::vector<ex>& polys,
                                                             const std::vector<symbol>& chart) {
    const std::vector<ex> basis = work.basis(polys, chart);
    if (basis.size() == 1 && basis.front().is_equal(1)) return std::vector<std::vector<ex>>{};
    std::vector<std::vector<ex>> factors;
    std::set<std::size_t> used;
    for (const auto& b : basis) {
      std::size_t var = chart.size();
      for (std::size_t i = 0; i < chart.size(); ++i) {
        if (!b.has(chart[i])) continue;
        if (var != chart.size() || used.count(i)) return std::nullopt;
        var = i;
      }
      if (var == chart.size()) return std::nullopt;
      used.insert(var);
      factors.push_back(irreducible_factors(b));
    }
    std::vector<std::vector<ex>> primes{{}};
    for (const auto& list : factors) {
      std::vector<std::vector<ex>> next;
      for (const auto& p : primes)
        for (const auto& f : list) {
          std::vector<ex> q = p;
          q.push_back(f);
          next.push_back(std::move(q));
        }
      primes = std::move(next);
    }
    for (const auto& p : primes) {
      int nonlinear = 0;
      for (std::size_t k = 0; k < p.size(); ++k) {
        for (const auto& x : chart)
          if (p[k].has(x) && p[k].degree(x) > 1) ++nonlinear;
      }
      if (nonlinear > 1) return std::nullopt;
    }
    return primes;
  }

  /// The outcomes of a decomposition, with `how` it was found.
  static void proved(SingularComponent& c, const std::string& how) {
    c.irreducible = Irreducibility::proved;
    c.irreducible_reason =
        "irreducible over Q: the radical of its ideal with the circle relations is prime" + how;
  }
  static void reducible(SingularComponent& c, std::vector<PrimeComponent> primes,
                        const std::string& how) {
    std::stable_sort(primes.begin(), primes.end(), [](const auto& a, const auto& b) {
      std::string ta, tb;
      for (const auto& e : a.equations) ta += to_text(e) + ";";
      for (const auto& e : b.equations) tb += to_text(e) + ";";
      return a.dimension != b.dimension ? a.dimension > b.dimension : ta < tb;
    });
    c.primes = std::move(primes);
    c.irreducible = Irreducibility::reducible;
    c.irreducible_reason =
        "reducible: the union of " + std::to_string(c.primes.size()) + " prime components" + how;
  }
  static constexpr const char* budget_spent =
      "not proved irreducible: the stage's budget of Groebner bases or coefficient bytes ran out";

  static std::string how(std::size_t revolute, int decompositions, std::uint64_t steps) {
    return " (" + std::to_string(1u << revolute) + " half-angle charts, " +
           (decompositions == 0 ? std::string("each given by univariate equations")
                                : std::to_string(decompositions) + " decomposed by minAssGTZ in " +
                                      std::to_string(steps) + " S-polynomial reductions") +
           ")";
  }

  /// A family with a one-joint equation whose zeros on the circle (over C) are some of the four
  /// points q_j = 0, pi/2, pi, -pi/2 (sin q6 = 0: q6 = 0 or pi) is the disjoint union of its
  /// slices at those values; each slice has one revolute joint fewer, so a quarter of the charts,
  /// and is settled on its own (recursively). The family's primes are the slices' primes with
  /// q_j's value added: slices at different values of q_j cannot contain one another. False when
  /// there is no such equation (the caller then reports the chart limit).
  bool split_at_fixed_joint(SingularComponent& c) {
    static const std::array<std::pair<int, int>, 4> points{{{1, 0}, {0, 1}, {-1, 0}, {0, -1}}};
    static const std::array<const char*, 4> angles{"0", "pi/2", "pi", "-pi/2"};
    for (const ex& e : c.equations) {
      const std::vector<int> js = ring.joints_in(e);
      if (js.size() != 1 || !v.pair[static_cast<std::size_t>(js.front())]) continue;
      const int j = js.front();
      const auto& [cj, sj] = *v.pair[static_cast<std::size_t>(j)];
      std::vector<std::size_t> roots;
      for (std::size_t k = 0; k < points.size(); ++k)
        if (e.subs(exmap{{cj, points[k].first}, {sj, points[k].second}}).expand().is_zero())
          roots.push_back(k);
      if (roots.empty()) continue;
      // V(e, c^2 + s^2 - 1) lies in those points: the product of their ideals vanishes on it.
      std::vector<ex> product{1};
      for (std::size_t k : roots) {
        std::vector<ex> next;
        for (const ex& g : product)
          for (const ex& h : {cj - points[k].first, sj - points[k].second})
            next.push_back((g * h).expand());
        product = std::move(next);
      }
      const std::vector<ex> on_circle{e, cj * cj + sj * sj - 1};
      if (!std::all_of(product.begin(), product.end(), [&](const ex& g) {
            return work.radical_member(g, on_circle, {cj, sj});
          }))
        continue;
      std::vector<PrimeComponent> primes;
      std::vector<std::string> slices;
      for (std::size_t k : roots) {
        const exmap at{{cj, points[k].first}, {sj, points[k].second}};
        SingularComponent slice;
        bool empty = false;
        for (const ex& f : c.equations) {
          const ex g = ring.normal_form(f.subs(at));
          if (GiNaC::is_a<numeric>(g) && !g.is_zero()) empty = true;
          if (!g.is_zero()) slice.equations.push_back(g);
        }
        if (empty) continue;
        std::set<int> joints_here;
        for (const ex& f : slice.equations)
          for (int i : ring.joints_in(f)) joints_here.insert(i);
        slice.joints.assign(joints_here.begin(), joints_here.end());
        std::vector<symbol> vars;
        std::vector<ex> with_circle = slice.equations;
        for (int i : slice.joints) {
          if (const auto& pair = v.pair[static_cast<std::size_t>(i)]) {
            vars.push_back(pair->first);
            vars.push_back(pair->second);
            with_circle.push_back(pair->first * pair->first + pair->second * pair->second - 1);
          } else {
            vars.push_back(*v.plain[static_cast<std::size_t>(i)]);
          }
        }
        const int free_joints = joints - 1 - static_cast<int>(slice.joints.size());
        const int dimension = slice.equations.empty()
                                  ? joints - 1
                                  : work.summary(with_circle, vars).dimension + free_joints;
        if (!slice.equations.empty() && dimension < free_joints) continue;  // no point
        slice.dimension = dimension;
        PrimeSplit{ring, v, work, options, joints - 1}.settle(slice);
        if (slice.irreducible == Irreducibility::not_proved) {
          c.irreducible_reason = slice.irreducible_reason + " (in its slice q" +
                                 std::to_string(j + 1) + " = " + angles[k] + ")";
          return true;
        }
        std::vector<PrimeComponent> here = slice.primes;
        if (slice.irreducible == Irreducibility::proved)
          here = {PrimeComponent{slice.equations, slice.dimension}};
        for (PrimeComponent& p : here) {
          p.equations.push_back(cj - points[k].first);
          p.equations.push_back(sj - points[k].second);
          p.equations = short_equations(p.equations, ring, v, work);
          primes.push_back(std::move(p));
        }
        slices.push_back(std::string("q") + std::to_string(j + 1) + " = " + angles[k]);
      }
      int top = -1;
      for (const auto& p : primes) top = std::max(top, p.dimension);
      if (top != c.dimension)
        throw std::logic_error("singular set: the slices of a family have dimension " +
                               std::to_string(top) + ", the family " + std::to_string(c.dimension) +
                               " (a failed check)");
      std::string where;
      for (std::size_t i = 0; i < slices.size(); ++i)
        where += (i ? (i + 1 == slices.size() ? " and " : ", ") : "") + slices[i];
      const std::string how = " (" + to_text(e) + " = 0 holds only at " + where +
                              "; each slice decomposed on its own in half-angle charts)";
      if (primes.size() == 1)
        proved(c, how);
      else
        reducible(c, std::move(primes), how);
      return true;
    }
    return false;
  }

  void settle(SingularComponent& c) {
    if (c.equations.empty()) {
      c.irreducible = Irreducibility::proved;
      c.irreducible_reason =
          "the whole joint space, a product of circles and lines, is irreducible";
      return;
    }
    std::vector<int> revolute, prismatic;
    for (int j : c.joints)
      (v.pair[static_cast<std::size_t>(j)] ? revolute : prismatic).push_back(j);
    const bool too_many_charts =
        revolute.size() > 20 || (1u << revolute.size()) > options.max_prime_charts;
    if (too_many_charts) {
      // Its Groebner bases count against the stage's budget like the charts' below.
      try {
        if (split_at_fixed_joint(c)) return;
      } catch (const WorkLimitError& e) {
        c.irreducible_reason = std::string("not proved irreducible: ") + e.what();
        return;
      } catch (const BudgetSpent&) {
        c.irreducible_reason = budget_spent;
        return;
      }
    }
    if (too_many_charts) {
      c.irreducible_reason = "not proved irreducible: the family's equations involve " +
                             std::to_string(revolute.size()) + " revolute joints, " +
                             std::to_string(1ull << std::min<std::size_t>(revolute.size(), 20)) +
                             " half-angle charts, more than the limit of " +
                             std::to_string(options.max_prime_charts);
      return;
    }
    std::vector<symbol> cs;
    std::vector<ex> circles;
    for (int j : revolute) {
      const auto& [cj, sj] = *v.pair[static_cast<std::size_t>(j)];
      cs.push_back(cj);
      cs.push_back(sj);
      circles.push_back(cj * cj + sj * sj - 1);
    }
    for (int j : prismatic) cs.push_back(*v.plain[static_cast<std::size_t>(j)]);
    struct Candidate {
      std::vector<ex> basis;
      int dimension = -1;
    };
    std::vector<Candidate> found;
    struct Pending {
      std::vector<ex> gens;  ///< of the map back to the trig ring
      std::vector<symbol> eliminated;
      int dimension = -1;  ///< in the chart
    };
    std::vector<Pending> pending;
    std::uint64_t steps = 0;
    int decompositions = 0;
    try {
      const GroebnerWorkLimit limit(options.max_prime_coefficient_bytes);
      const symbol w("singular_set_w");
      for (unsigned mask = 0; mask < (1u << revolute.size()); ++mask) {
        exmap sub;
        std::vector<symbol> ts, chart;
        std::vector<ex> back = circles;  // generators of the map back, besides P
        ex open = 1;
        for (std::size_t k = 0; k < revolute.size(); ++k) {
          const auto& [cj, sj] = *v.pair[static_cast<std::size_t>(revolute[k])];
          if (mask & (1u << k)) {
            sub[cj] = -1;
            sub[sj] = 0;
            back.push_back(cj + 1);
            back.push_back(sj);
          } else {
            const symbol t("singular_set_t" + std::to_string(revolute[k]));
            ts.push_back(t);
            sub[cj] = (1 - t * t) / (1 + t * t);
            sub[sj] = 2 * t / (1 + t * t);
            back.push_back((1 + cj) * t - sj);
            open *= 1 + cj;
          }
        }
        chart = ts;
        for (int j : prismatic) chart.push_back(*v.plain[static_cast<std::size_t>(j)]);
        std::vector<ex> polys;
        bool empty = false;
        for (const auto& e : c.equations) {
          const ex p = GiNaC::numer(GiNaC::normal(e.subs(sub))).expand();
          if (p.is_zero()) continue;
          if (GiNaC::is_a<numeric>(p)) empty = true;
          polys.push_back(p);
        }
        if (empty) continue;
        std::vector<std::vector<ex>> chart_primes;
        if (polys.empty()) {
          chart_primes.emplace_back();  // the whole chart
        } else if (auto evident = evident_primes(polys, chart)) {
          chart_primes = std::move(*evident);
        } else {
          MinimalPrimes mp = work.primes(polys, chart, options.max_prime_steps);
          steps += mp.steps;
          ++decompositions;
          chart_primes = std::move(mp.primes);
        }
        std::vector<symbol> eliminated = ts;
        if (!ts.empty()) {
          eliminated.push_back(w);
          back.push_back(1 - w * open.expand());
        }
        for (const auto& P : chart_primes) {
          // A prime containing some 1 + t_j^2 has no point of the torus.
          const bool on_torus = std::none_of(ts.begin(), ts.end(), [&](const symbol& t) {
            return !P.empty() && work.ideal_member(1 + t * t, P, chart);
          });
          if (!on_torus) continue;
          Pending next;
          next.gens = back;
          next.gens.insert(next.gens.end(), P.begin(), P.end());
          next.eliminated = eliminated;
          next.dimension = chart.empty() ? 0
                           : P.empty()   ? static_cast<int>(chart.size())
                                         : work.summary(P, chart).dimension;
          pending.push_back(std::move(next));
        }
      }
      const int free_joints = joints - static_cast<int>(c.joints.size());
      // One prime in all charts: the family is its closure, irreducible (no map back needed).
      if (pending.size() == 1) {
        if (pending.front().dimension + free_joints != c.dimension)
          throw std::logic_error("singular set: the prime component of a family has dimension " +
                                 std::to_string(pending.front().dimension + free_joints) +
                                 ", the family " + std::to_string(c.dimension) +
                                 " (a failed check)");
        proved(c, how(revolute.size(), decompositions, steps));
        return;
      }
      for (const auto& next : pending) {
        const std::vector<ex> closure = next.eliminated.empty()
                                            ? next.gens
                                            : work.eliminate_all(next.gens, next.eliminated, cs);
        if (closure.size() == 1 && closure.front().is_equal(1)) continue;
        const IdealSummary summary = work.summary(closure, cs);
        if (summary.dimension < 0) continue;
        found.push_back(Candidate{summary.basis, summary.dimension});
      }
      // Drop a prime that contains another (its zero set lies inside), and repeats.
      std::vector<bool> drop(found.size(), false);
      const auto inside = [&](const Candidate& a, const Candidate& b) {  // V(a) in V(b)
        if (a.dimension > b.dimension) return false;
        for (const auto& g : b.basis)
          if (!work.ideal_member(g, a.basis, cs)) return false;
        return true;
      };
      for (std::size_t i = 0; i < found.size(); ++i)
        for (std::size_t k = 0; k < found.size() && !drop[i]; ++k)
          if (k != i && !drop[k] && inside(found[i], found[k])) drop[i] = true;
      std::vector<Candidate> kept;
      for (std::size_t i = 0; i < found.size(); ++i)
        if (!drop[i]) kept.push_back(std::move(found[i]));
      int top = -1;
      for (const auto& k : kept) top = std::max(top, k.dimension + free_joints);
      if (top != c.dimension)
        throw std::logic_error("singular set: the prime components of a family have dimension " +
                               std::to_string(top) + ", the family " + std::to_string(c.dimension) +
                               " (a failed check)");
      if (kept.size() == 1) {
        proved(c, how(revolute.size(), decompositions, steps));
        return;
      }
      std::vector<PrimeComponent> primes;
      for (auto& k : kept) {
        PrimeComponent p;
        p.dimension = k.dimension + free_joints;
        p.equations = short_equations(k.basis, ring, v, work);
        primes.push_back(std::move(p));
      }
      reducible(c, std::move(primes), how(revolute.size(), decompositions, steps));
    } catch (const WorkLimitError& e) {
      c.irreducible_reason = std::string("not proved irreducible: ") + e.what();
    } catch (const BudgetSpent&) {
      c.irreducible_reason = budget_spent;
    }
  }
};

std::string count_text(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

/// After a failed proof: a real exact point of the set left (its chart variable eliminated)
/// where J is not transversal, tested by transversality_at (SingularSet::non_transversal_point).
/// The search has its own small work limits; running out of them leaves the field empty.
void search_non_transversal_point(SingularSet& out, const ExMatrix& M, const TrigRing& ring,
                                  const Variables& v, const std::vector<std::string>& names,
                                  const SingularSetOptions& options) {
  const TransversalityProof& proof = *out.transversality;
  GroebnerWorkLimit limit(options.transversality.max_coefficient_bytes);
  Work work(200, options.deadline);
  std::mt19937_64 rng(options.seed + 1);
  WitnessSearch search{M, ring, v, work, rng, names, options};
  try {
    std::vector<ex> left =
        work.eliminate_z(with_circles(proof.failure, v), proof.chart_variable, v.all);
    if (left.size() == 1 && left.front().is_equal(1)) return;
    left.erase(std::remove_if(left.begin(), left.end(),
                              [&](const ex& e) { return ring.normal_form(e).is_zero(); }),
               left.end());
    std::set<int> joints;
    for (const auto& e : left)
      for (int j : ring.joints_in(e)) joints.insert(j);
    std::vector<ex> polys = work.basis(with_circles(left, v), v.all);
    polys.insert(polys.end(), left.begin(), left.end());
    if (proved_no_real_point(polys, v)) return;
    for (int attempt = 0; attempt < 2; ++attempt) {
      auto w = search.find(left, std::vector<int>(joints.begin(), joints.end()), polys);
      if (!w || !w->exact) continue;
      const auto t = transversality_at(M, ring, w->point);
      if (!t || t->normal_dimension == 0 || t->transversal()) continue;
      out.non_transversal_point = std::move(w);
      out.non_transversal_test = t;
      return;
    }
  } catch (const BudgetSpent&) {
  }
}

}  // namespace

/// The rank-drop set away from the common factors (product `common`, 1 if none) in half-angle
/// charts, for a J whose every component has codimension at most 2 (Eagon-Northcott bound 2:
/// 6 x 7 and 6 x 5), used when the trig ring's decomposition is too big (the circle relations
/// are what makes it slow). Chart S puts the joints of S at pi and writes the other revolute
/// joints in t = tan(q/2); the minors' numerators are split by the same factorising Groebner
/// decomposition. A component of codimension 2 lies in {q_j = pi} for no j (the main chart sees
/// a dense part of it), for exactly one j (chart {j}) or is {q_j = q_k = pi} itself, so the charts
/// with |S| <= 2 see every component. Pieces of dimension n - 2 are kept, a piece inside another of
/// its chart dropped; pieces of different charts cannot contain one another (a component meets
/// the chart it was found in, and has the dimension of every kept piece). Each kept piece becomes
/// a family: the closure of its chart piece, by elimination of t (or, when it is the only piece,
/// comes from the main chart and there is no common factor, the zero set of the minors).
struct ChartFamilies {
  std::vector<SingularComponent> families;
  std::size_t charts = 0, pieces = 0, dropped = 0;
  /// Families mapped back without elimination (hypersurface_closure).
  std::size_t hypersurfaces = 0;
  /// Pieces too large to map back to (cos, sin): not families, so more may exist.
  std::size_t unmapped = 0;
  std::size_t unmapped_terms = 0;  ///< terms of the largest such piece's basis
};

/// A joint written in a chart's variable t = tan(q/2), with its cosine and sine in the ring.
struct ChartJoint {
  symbol t;
  ex c, s;
};

/// Terms of a list of expanded polynomials (term_count of each).
std::size_t terms_of(const std::vector<ex>& list) {
  std::size_t terms = 0;
  for (const ex& b : list) terms += static_cast<std::size_t>(term_count(b));
  return terms;
}

/// Largest chart piece (terms of its basis) mapped back to (cos, sin) by elimination of t. The
/// elimination is a Groebner basis whose work Singular cannot stop inside one long reduction (nor
/// does it allocate coefficients that the work limit would count when they stay machine
/// integers): the YuMi's five-joint main-chart piece, 24 elements with 7 397 terms, did not finish
/// in 400 s. A size bound decided before the computation keeps the outcome independent of time.
constexpr std::size_t max_closure_terms = 1000;

/// e over its integer content (GiNaC's gcd of the numerators over the lcm of the denominators).
ex primitive(const ex& e) {
  const numeric content = e.integer_content();
  return content.is_zero() ? e : (e / content).expand();
}

/// g(t) cos(q/2)^(2m) as a trig polynomial, for each chart variable t = tan(q/2) of `charted`
/// with its m (deg_t g <= 2m): t^k cos^2m = s^k (1 + c)^(m - k) / 2^m for k <= m, and
/// s^(2m - k) (1 - c)^(k - m) / 2^m above (with (1 + c)(1 - c) = s^2). Exact at q = pi too.
ex trig_of_half_angle(const ex& g, const std::vector<ChartJoint>& charted,
                      const std::vector<int>& m, const TrigRing& ring) {
  ex image = g.expand();
  for (std::size_t i = 0; i < charted.size(); ++i) {
    const auto& [t, c, s] = charted[i];
    const int half = m[i];
    ex next = 0;
    for (int k = 0; k <= image.degree(t); ++k) {
      const ex coefficient = image.coeff(t, k);
      if (coefficient.is_zero()) continue;
      const ex power = k <= half ? GiNaC::pow(s, k) * GiNaC::pow(1 + c, half - k)
                                 : GiNaC::pow(s, 2 * half - k) * GiNaC::pow(1 - c, k - half);
      next += coefficient * power;
    }
    image = (next / GiNaC::pow(2, half)).expand();
  }
  return ring.normal_form(image);
}

/// The closure in (cos, sin) of a chart piece {t_j = r_j, ...} ∩ V(f) without eliminating t:
/// every element but one is linear in one chart variable t_j (a rational angle 2 atan(r_j)), and
/// the last, f, is one hypersurface of the others (free of those t_j: the basis is reduced). With
/// m = deg f / 2 in each variable of even degree, F = f cos^2m (trig_of_half_angle) vanishes on
/// the closure of V(f) and, at q = pi, only where f's leading coefficient does: V(F) is the
/// closure (no component of V(F) lies in q = pi, which would make that hyperplane divide it).
/// Each variable of odd degree adds the whole hyperplane q = pi instead; there F_a = f prod (t -
/// a) cos^2m (m = (deg + 1) / 2) vanishes on the closure and on the hyperplanes t = a, and for
/// k such variables the k + 1 equations a = infinity (no product), 0, 1, -1, ... have only the
/// closure in common (a point off it lies on a hyperplane of each equation, k variables cannot
/// cover k + 1 values). The piece's closure adds c_j - c(r_j), s_j - s(r_j). nullopt when the
/// piece is not of this form.
std::optional<std::vector<ex>> hypersurface_closure(const std::vector<ex>& basis,
                                                    const std::vector<ChartJoint>& charted,
                                                    const TrigRing& ring) {
  std::vector<ex> out;
  std::optional<ex> f;
  for (const ex& b : basis) {
    const ex e = b.expand();
    std::optional<ChartJoint> only;
    int in = 0;
    for (const ChartJoint& joint : charted)
      if (e.has(joint.t)) {
        ++in;
        only = joint;
      }
    if (in == 1 && e.degree(only->t) == 1) {
      const auto& [t, c, s] = *only;
      const ex r = -e.coeff(t, 0) / e.coeff(t, 1);
      if (!GiNaC::is_a<numeric>(r)) return std::nullopt;
      out.push_back(c - (1 - r * r) / (1 + r * r));
      out.push_back(s - 2 * r / (1 + r * r));
      continue;
    }
    if (f) return std::nullopt;  // a second element that is not a fixed angle
    f = e;
  }
  if (!f) return std::nullopt;
  std::vector<ChartJoint> in_f;
  std::vector<int> m;
  ex odd = 1;  // prod (t - a) over the variables of odd degree, with a a symbol set below
  const symbol a("singular_set_a");
  int odd_count = 0;
  for (const ChartJoint& joint : charted) {
    const int d = f->degree(joint.t);
    if (d == 0) continue;
    in_f.push_back(joint);
    m.push_back((d + 1) / 2);
    if (d % 2 == 1) {
      odd *= joint.t - a;
      ++odd_count;
    }
  }
  out.push_back(primitive(trig_of_half_angle(*f, in_f, m, ring)));
  for (int k = 0; k < odd_count; ++k) {
    const int value = k == 0 ? 0 : (k % 2 == 1 ? (k + 1) / 2 : -(k / 2));  // 0, 1, -1, 2, ...
    const ex g = (*f * odd.subs(a == value)).expand();
    out.push_back(primitive(trig_of_half_angle(g, in_f, m, ring)));
  }
  return out;
}

ChartFamilies families_in_charts(const std::vector<ex>& minors, const ex& common,
                                 const TrigRing& ring, const Variables& v, Work& work, int n) {
  ChartFamilies out;
  std::vector<int> revolute;
  std::vector<symbol> plain;
  for (int j = 0; j < n; ++j) {
    if (v.pair[static_cast<std::size_t>(j)])
      revolute.push_back(j);
    else
      plain.push_back(*v.plain[static_cast<std::size_t>(j)]);
  }
  // A joint no minor depends on needs no chart at pi: every component is a cylinder along it.
  std::vector<int> bound_joints;
  for (int j : revolute) {
    const auto& [cj, sj] = *v.pair[static_cast<std::size_t>(j)];
    if (std::any_of(minors.begin(), minors.end(),
                    [&](const ex& m) { return m.has(cj) || m.has(sj); }))
      bound_joints.push_back(j);
  }
  std::vector<std::vector<int>> sets{{}};
  for (std::size_t a = 0; a < bound_joints.size(); ++a) sets.push_back({bound_joints[a]});
  for (std::size_t a = 0; a < bound_joints.size(); ++a)
    for (std::size_t b = a + 1; b < bound_joints.size(); ++b)
      sets.push_back({bound_joints[a], bound_joints[b]});
  struct Piece {
    std::vector<ex> basis;
    std::vector<ex> fixed;            ///< circle relations, and c + 1, s for the joints at pi
    std::vector<ChartJoint> charted;  ///< the other revolute joints, in t
    bool main = false;
  };
  std::vector<Piece> kept;
  const symbol z("singular_set_z"), w("singular_set_w");
  for (const std::vector<int>& S : sets) {
    exmap sub;
    std::vector<symbol> ts;
    std::vector<ex> fixed;
    std::vector<ChartJoint> charted;
    for (int j : revolute) {
      const auto& [cj, sj] = *v.pair[static_cast<std::size_t>(j)];
      fixed.push_back(cj * cj + sj * sj - 1);
      if (std::find(S.begin(), S.end(), j) != S.end()) {
        sub[cj] = -1;
        sub[sj] = 0;
        fixed.push_back(cj + 1);
        fixed.push_back(sj);
      } else {
        const symbol t("singular_set_t" + std::to_string(j));
        ts.push_back(t);
        charted.push_back({t, cj, sj});
        sub[cj] = (1 - t * t) / (1 + t * t);
        sub[sj] = 2 * t / (1 + t * t);
      }
    }
    std::vector<symbol> chart = ts;
    chart.insert(chart.end(), plain.begin(), plain.end());
    ++out.charts;
    std::vector<ex> polys;
    bool empty = false;
    for (const ex& m : minors) {
      const ex p = GiNaC::numer(GiNaC::normal(m.subs(sub))).expand();
      if (p.is_zero()) continue;
      if (GiNaC::is_a<numeric>(p)) empty = true;
      polys.push_back(p);
    }
    const ex g = GiNaC::numer(GiNaC::normal(common.subs(sub))).expand();
    if (empty || g.is_zero()) continue;  // no rank drop here, or all inside a common factor
    std::vector<std::vector<ex>> leaves;
    std::vector<symbol> vars = chart;
    const bool saturate = !GiNaC::is_a<numeric>(g);
    if (polys.empty()) {
      leaves.emplace_back();  // the whole chart
    } else if (S.size() == 2) {
      continue;  // a component here is the whole chart (codimension 2 already)
    } else if (S.size() == 1) {
      // Codimension 1 in the chart: the hypersurfaces all numerators share, the irreducible
      // factors of their gcd (those dividing g lie in a common factor's family).
      ex shared = polys.front();
      for (std::size_t i = 1; i < polys.size() && !GiNaC::is_a<numeric>(shared); ++i)
        shared = GiNaC::gcd(shared, polys[i]);
      if (GiNaC::is_a<numeric>(shared)) continue;
      for (const ex& f : irreducible_factors(shared)) {
        ex quotient;
        if (saturate && GiNaC::divide(g, f, quotient)) continue;
        leaves.push_back({f});
      }
      for (auto& leaf : leaves) {
        ++out.pieces;
        const ex& f = leaf.front();
        const bool off_torus = std::any_of(ts.begin(), ts.end(), [&](const symbol& t) {
          return GiNaC::is_a<numeric>(GiNaC::normal(f / (1 + t * t)));
        });
        if (off_torus) {
          ++out.dropped;
          continue;
        }
        kept.push_back({leaf, fixed, charted});
      }
      continue;
    } else {
      if (saturate) {
        vars.insert(vars.begin(), z);
        polys.push_back(1 - z * g);
      }
      leaves = work.factorising(polys, vars);
    }
    std::vector<std::vector<ex>> here;
    for (auto& leaf : leaves) {
      ++out.pieces;
      std::vector<ex> basis = saturate && !leaf.empty() ? work.eliminate_z(leaf, z, chart) : leaf;
      if (basis.size() == 1 && basis.front().is_equal(1)) continue;
      const int dimension =
          basis.empty() ? static_cast<int>(chart.size()) : work.summary(basis, chart).dimension;
      // Kept: codimension 2 in the torus (the chart has n - |S| coordinates), with torus points.
      // basis is a reduced degree-compatible Groebner basis, so 1 + t^2 can lie in its ideal only
      // when an element has total degree at most 2 (whose leading monomial divides t^2).
      const auto total_degree = [&](const ex& e) {
        int top = 0;
        const ex x = e.expand();
        for (std::size_t i = 0; i < (GiNaC::is_a<GiNaC::add>(x) ? x.nops() : 1); ++i) {
          const ex term = GiNaC::is_a<GiNaC::add>(x) ? x.op(i) : x;
          int d = 0;
          for (const symbol& u : chart) d += term.degree(u);
          top = std::max(top, d);
        }
        return top;
      };
      const bool low = std::any_of(basis.begin(), basis.end(),
                                   [&](const ex& b) { return total_degree(b) <= 2; });
      const bool on_torus = !low || std::none_of(ts.begin(), ts.end(), [&](const symbol& t) {
        return !basis.empty() && work.ideal_member(1 + t * t, basis, chart);
      });
      if (dimension != n - 2 || !on_torus) {
        ++out.dropped;
        continue;
      }
      here.push_back(std::move(basis));
    }
    // V(a) in V(b), in the chart. Not tested for a piece too large to map back (its radical
    // membership tests cost as much as its elimination): such a piece is reported, not a family,
    // so the pieces beside it are kept even if they lie inside it.
    const auto inside = [&](const std::vector<ex>& a, const std::vector<ex>& b) {
      if (terms_of(a) > max_closure_terms || terms_of(b) > max_closure_terms) return false;
      return std::all_of(b.begin(), b.end(),
                         [&](const ex& f) { return work.radical_member(f, a, chart); });
    };
    std::vector<bool> drop(here.size(), false);
    for (std::size_t i = 0; i < here.size(); ++i)
      for (std::size_t k = 0; k < here.size() && !drop[i]; ++k)
        if (k != i && !drop[k] && inside(here[i], here[k])) drop[i] = true;
    for (std::size_t i = 0; i < here.size(); ++i) {
      if (drop[i]) {
        ++out.dropped;
        continue;
      }
      kept.push_back({std::move(here[i]), fixed, charted, S.empty()});
    }
  }
  std::vector<symbol> cs = v.all;
  for (const Piece& p : kept) {
    SingularComponent c;
    // The minors' own zero set is the family only when nothing was saturated away.
    if (kept.size() == 1 && p.main && GiNaC::is_a<numeric>(common)) {
      for (const ex& m : minors)
        if (!m.is_zero()) c.equations.push_back(m);
    } else {
      // Without elimination where the piece is a hypersurface of fixed angles; else by
      // elimination of the chart variables the piece involves (the others stay free, with their
      // circle relations only, which keeps the elimination small), up to a size bound.
      std::vector<ex> closure = p.fixed;
      const auto involves = [&](const ChartJoint& joint) {
        return std::any_of(p.basis.begin(), p.basis.end(),
                           [&](const ex& b) { return b.has(joint.t); });
      };
      if (auto hyper = hypersurface_closure(p.basis, p.charted, ring)) {
        closure.insert(closure.end(), hyper->begin(), hyper->end());
        ++out.hypersurfaces;
      } else if (std::none_of(p.charted.begin(), p.charted.end(), involves)) {
        closure.insert(closure.end(), p.basis.begin(), p.basis.end());
      } else if (terms_of(p.basis) > max_closure_terms) {
        ++out.unmapped;
        out.unmapped_terms = std::max(out.unmapped_terms, terms_of(p.basis));
        continue;
      } else {
        // t (1 + c) = s for each chart joint involved, saturated by prod (1 + c) (w).
        std::vector<symbol> eliminated;
        ex open = 1;
        for (const ChartJoint& joint : p.charted) {
          if (!involves(joint)) continue;
          closure.push_back((1 + joint.c) * joint.t - joint.s);
          open *= 1 + joint.c;
          eliminated.push_back(joint.t);
        }
        eliminated.push_back(w);
        closure.push_back(1 - w * open.expand());
        closure.insert(closure.end(), p.basis.begin(), p.basis.end());
        closure = work.eliminate_all(closure, eliminated, cs);
      }
      // A piece whose points all lie off the torus (1 + t^2 = 0 only in its radical) has a
      // closure of lower dimension, or none: embedded in the others, dropped.
      if (work.summary(closure, cs).dimension != n - 2) {
        ++out.dropped;
        continue;
      }
      for (const ex& e : closure) {
        const ex f = ring.normal_form(e);
        if (!f.is_zero()) c.equations.push_back(f);
      }
    }
    c.dimension = n - 2;
    c.codimension = 2;
    std::set<int> joints;
    for (const ex& e : c.equations)
      for (int j : ring.joints_in(e)) joints.insert(j);
    c.joints.assign(joints.begin(), joints.end());
    out.families.push_back(std::move(c));
  }
  return out;
}

ExMatrix minors_jacobian(const Kinematics& kin, const std::vector<TaskRow>& rows) {
  const int n = static_cast<int>(kin.chain().size());
  const int frame = frame_invariant(rows) ? n / 2 : 0;
  return select_rows(geometric_jacobian(kin, frame), rows);
}

SingularSet singular_set(const ExMatrix& J, const TrigRing& ring,
                         const SingularSetOptions& options) {
  SingularSet out;
  out.rows = static_cast<int>(J.size());
  out.cols = out.rows ? static_cast<int>(J.front().size()) : 0;
  if (out.rows == 0 || out.cols == 0 || out.cols != ring.joints()) {
    throw std::invalid_argument(
        "singular set: J must have rows and one column per joint of the ring");
  }
  out.rank = std::min(out.rows, out.cols);
  const int n = out.cols;
  const Variables v = variables_of(ring);
  ExMatrix M = J;
  for (auto& row : M) {
    for (auto& e : row) {
      e = ring.normal_form(e.subs(options.values));
      for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<symbol>(*it) && std::find(v.all.begin(), v.all.end(), *it) == v.all.end()) {
          for (const TrigVariable& t : ring.trig_variables())
            if (t.joint < 0 && GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(t.angle)) &&
                (it->is_equal(t.cos) || it->is_equal(t.sin)))
              throw std::invalid_argument(
                  "singular set: J holds the constant angle " + to_text(t.angle) +
                  ", whose cosine and sine are not both rational; the decomposition works over the "
                  "rationals "
                  "only (det J and the genericity of square arms are exact over number fields)");
          for (const auto& r : ring.radical_constants())
            if (it->is_equal(r.symbol))
              throw std::invalid_argument("singular set: J holds the root " + to_text(r.value) +
                                          "; the decomposition works over the rationals only");
          throw std::invalid_argument("singular set: J holds " + to_text(*it) +
                                      ", which is not a joint variable (give parameter values)");
        }
        if (GiNaC::is_a<numeric>(*it) && !GiNaC::ex_to<numeric>(*it).is_rational()) {
          throw std::invalid_argument("singular set: J holds the irrational number " +
                                      to_text(*it) +
                                      "; the decomposition works over the rationals");
        }
      }
    }
  }
  std::vector<std::string> names;
  for (int j = 0; j < n; ++j) {
    const TrigVariable* p = ring.joint_pair(j);
    names.push_back(p ? to_text(p->angle) : to_text(*ring.joint_plain(j)));
  }
  // In an optional so that it ends before the transversality proof, which has limits of its own.
  std::optional<GroebnerWorkLimit> coefficient_limit;
  coefficient_limit.emplace(options.max_coefficient_bytes);
  Work work(options.max_groebner_bases, options.deadline, &*coefficient_limit);
  PrimeSplit prime_split{ring, v, work, options, n};
  std::mt19937_64 rng(options.seed);
  WitnessSearch search{M, ring, v, work, rng, names, options};

  const auto minors_start = std::chrono::steady_clock::now();
  const std::vector<ex> minors = options.minors         ? *options.minors
                                 : out.rows == out.cols ? std::vector<ex>{determinant(M, ring)}
                                                        : maximal_minors(M, ring);
  out.minors_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - minors_start).count();
  if (std::all_of(minors.begin(), minors.end(), [](const ex& m) { return m.is_zero(); })) {
    out.degenerate = true;
    SingularComponent whole;
    whole.dimension = n;
    for (int j = 0; j < n; ++j) whole.joints.push_back(j);
    try {
      search.settle(whole, out.rank + 1);
    } catch (const BudgetSpent&) {
      out.complete = false;
    }
    whole.expected_codimension =
        (out.rows - whole.rank_on_component) * (out.cols - whole.rank_on_component);
    whole.joints.clear();
    prime_split.settle(whole);
    out.components.push_back(std::move(whole));
    out.method = "every maximal minor of J is identically zero: J has rank below full everywhere";
    out.groebner_bases = work.used();
    return out;
  }

  // Codimension one: the common factors of the minors.
  const TrigFactorization common =
      options.common_factors ? *options.common_factors : common_factors(minors, ring);
  ex product = 1;
  std::vector<std::string> stopped;
  std::vector<TrigFactor> common_sorted = common.factors;
  std::stable_sort(common_sorted.begin(), common_sorted.end(),
                   [](const TrigFactor& a, const TrigFactor& b) {
                     return to_text(a.expression) < to_text(b.expression);
                   });
  for (const TrigFactor& f : common_sorted) {
    SingularComponent c;
    c.codimension_one = true;
    c.equations = {f.expression};
    c.joints = ring.joints_in(f.expression);
    c.dimension = n - 1;
    c.codimension = 1;
    product *= f.expression;
    out.components.push_back(std::move(c));
  }

  // The rest, away from the common factors: a factorising Groebner decomposition of
  // <minors, circles, 1 - z g>, when the minors are small enough to try.
  std::size_t raw_pieces = 0, dropped = 0;
  std::optional<ChartFamilies> in_charts;
  const std::size_t common_families = out.components.size();
  const std::size_t minor_terms = terms_of(minors);
  // (For a square J the rest is empty: det J is the product of its factors.)
  const bool too_large = out.rows != out.cols && minor_terms > options.max_decomposition_terms;
  if (too_large) out.complete = false;
  try {
    const auto in_trig_ring = [&] {
      std::vector<symbol> vars = v.all;
      const symbol z("singular_set_z");
      std::vector<ex> generators = with_circles(minors, v);
      const bool saturate = !common.factors.empty();
      if (saturate) {
        vars.insert(vars.begin(), z);  // z first: the leaves' z-free parts come out cheaply
        generators.push_back(1 - z * ring.normal_form(product));
      }
      std::set<std::string> seen;
      std::vector<std::vector<ex>> leaves;
      split(generators, vars, v, work, seen, leaves, true);
      raw_pieces = leaves.size();
      std::vector<std::vector<ex>> pieces;
      for (const auto& leaf : leaves) {
        std::vector<ex> free_of_z = saturate ? work.eliminate_z(leaf, z, v.all) : leaf;
        if (free_of_z.size() == 1 && free_of_z.front().is_equal(1)) continue;
        if (std::none_of(pieces.begin(), pieces.end(),
                         [&](const auto& p) { return same_list(p, free_of_z); })) {
          pieces.push_back(std::move(free_of_z));
        }
      }
      // Eagon-Northcott: every component of the set where a p x q matrix drops rank has codimension
      // at most |p - q| + 1, so a piece of larger codimension lies in the union of the others.
      const int bound = std::abs(out.rows - out.cols) + 1;
      // Each piece split further, now also along single-joint factors (sin q = 0 is q = 0 or
      // q = pi): the finer pieces are what the containment tests compare, since a union can lie in
      // two other pieces without lying in either.
      struct Fine {
        std::vector<ex> basis;
        std::set<std::size_t> owners;
        int dimension = -1;
        bool drop = false, reported = false;
        SingularComponent settled;
      };
      std::vector<Fine> fine;
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        if (n - work.summary(with_circles(pieces[k], v), v.all).dimension > bound) {
          ++dropped;
          continue;
        }
        std::set<std::string> seen_here;
        std::vector<std::vector<ex>> kids;
        split(pieces[k], v.all, v, work, seen_here, kids, false);
        for (auto& kid : kids) {
          const auto same = std::find_if(fine.begin(), fine.end(),
                                         [&](const Fine& f) { return same_list(f.basis, kid); });
          if (same != fine.end()) {
            same->owners.insert(k);
          } else {
            Fine f;
            f.basis = std::move(kid);
            f.owners = {k};
            fine.push_back(std::move(f));
          }
        }
      }
      for (Fine& f : fine) {
        f.dimension = work.summary(with_circles(f.basis, v), v.all).dimension;
        f.drop = n - f.dimension > bound;
        if (f.drop) continue;
        f.settled.equations.clear();
        for (const auto& b : f.basis) {
          const ex e = ring.normal_form(b);
          if (!e.is_zero()) f.settled.equations.push_back(e);
        }
        std::set<int> joints;
        for (const auto& e : f.settled.equations) {
          for (int j : ring.joints_in(e)) joints.insert(j);
        }
        f.settled.joints.assign(joints.begin(), joints.end());
        search.settle(f.settled, out.rank);
      }
      // V(a) ⊆ V(b)? Cheap refusal first: b must vanish at a's witness (exactly at an exact one).
      const auto inside = [&](const Fine& a, const Fine& b) {
        if (a.dimension > b.dimension) return false;
        if (a.settled.witness) {
          for (const auto& e : b.basis) {
            const ex value = e.subs(a.settled.witness->point).expand();
            if (a.settled.witness->exact
                    ? !value.is_zero()
                    : std::abs(to_double(value)) > 1e-8 * coefficient_scale(e, v))
              return false;
          }
        }
        return contained(a.basis, b.basis, v, work);
      };
      for (std::size_t i = 0; i < fine.size(); ++i) {
        for (std::size_t k = 0; k < fine.size() && !fine[i].drop; ++k) {
          if (k == i || fine[k].drop) continue;
          if (inside(fine[i], fine[k])) fine[i].drop = true;  // (equal ideals were merged)
        }
      }
      auto add_family = [&](const std::vector<ex>& basis, const Fine& like) {
        SingularComponent c = like.settled;
        c.equations = short_equations(basis, ring, v, work);
        c.dimension = like.dimension;
        c.codimension = n - c.dimension;
        std::set<int> joints;
        for (const auto& e : c.equations) {
          for (int j : ring.joints_in(e)) joints.insert(j);
        }
        c.joints.assign(joints.begin(), joints.end());
        out.components.push_back(std::move(c));
      };
      // A piece all of whose finer pieces remain, with one dimension and one rank, is reported
      // whole (the published form, e.g. sin q2 = cos q3 = 0); the others' finer pieces alone.
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        std::vector<std::size_t> kids;
        for (std::size_t i = 0; i < fine.size(); ++i) {
          if (fine[i].owners.count(k)) kids.push_back(i);
        }
        const bool whole =
            !kids.empty() && std::all_of(kids.begin(), kids.end(), [&](std::size_t i) {
              const Fine& f = fine[i];
              const Fine& first = fine[kids.front()];
              return !f.drop && !f.reported && f.dimension == first.dimension &&
                     f.settled.rank_on_component == first.settled.rank_on_component &&
                     f.settled.real == first.settled.real;
            });
        if (!whole) continue;
        // The witness of an exact finer piece, if any.
        std::size_t best = kids.front();
        for (std::size_t i : kids) {
          if (fine[i].settled.witness_exact && !fine[best].settled.witness_exact) best = i;
        }
        add_family(pieces[k], fine[best]);
        for (std::size_t i : kids) fine[i].reported = true;
      }
      for (Fine& f : fine) {
        if (f.drop) ++dropped;
        if (f.drop || f.reported) continue;
        add_family(f.basis, f);
      }
    };
    // Every component of codimension at most 2 (6 x 7, 6 x 5): when the trig ring's decomposition
    // passes a tenth of the stage's coefficient limit, the half-angle charts take over with the
    // rest (the trig ring needs 1-28 MB for the iiwa, youBot, Gen3, xArm7 and Panda; 1000 MB did
    // not suffice for Baxter, Sawyer or YuMi, whose charts need a fraction of that).
    if (too_large) {
      // not attempted: said in `method`
    } else if (std::abs(out.rows - out.cols) + 1 != 2) {
      in_trig_ring();
    } else {
      std::optional<GroebnerWorkLimit> trig_limit;
      trig_limit.emplace(options.max_coefficient_bytes / 10);
      try {
        in_trig_ring();
      } catch (const WorkLimitError&) {  // the nested limit's (the stage's is BudgetSpent)
        trig_limit.reset();
        out.components.resize(common_families);
        in_charts = families_in_charts(minors, product, ring, v, work, n);
        if (in_charts->unmapped > 0) out.complete = false;
        for (SingularComponent& c : in_charts->families) {
          search.settle_numerically(c, out.rank);
          out.components.push_back(std::move(c));
        }
      }
    }
  } catch (const BudgetSpent&) {
    out.complete = false;
    stopped.push_back("the decomposition away from the common factors or its witnesses");
  }

  // Witnesses and ranks.
  for (auto& c : out.components) {
    try {
      if (c.codimension_one) search.settle(c, out.rank);
    } catch (const BudgetSpent&) {
      out.complete = false;
      stopped.push_back("the witness search");
      break;
    }
    if (c.rank_on_component >= 0) {
      c.expected_codimension = (out.rows - c.rank_on_component) * (out.cols - c.rank_on_component);
    }
  }
  // Joint limits.
  if (!options.limits.empty()) {
    if (options.limits.size() != static_cast<std::size_t>(n))
      throw std::invalid_argument("singular set: one joint limit per joint expected");
    LimitsSearch limits{search, options.limits, {}};
    // The exact search inside the limits runs under the stage's coefficient limit too; reached
    // there, it leaves the family undecided (null) instead of ending the whole stage.
    for (auto& c : out.components) {
      try {
        limits.settle(c, out.rank);
      } catch (const WorkLimitError& e) {
        c.within_limits.reset();
        c.limits_point.reset();
        c.limits_point_rank = -1;
        c.limits_method = std::string("not decided: ") + e.what();
      }
    }
  }
  // Irreducibility: each family proved prime, or split into its prime components.
  int prime_families = 0, reducible_families = 0;
  for (auto& c : out.components) {
    prime_split.settle(c);
    prime_families += c.irreducible == Irreducibility::proved ? 1 : 0;
    reducible_families += c.irreducible == Irreducibility::reducible ? 1 : 0;
  }
  std::stable_sort(out.components.begin(), out.components.end(),
                   [](const auto& a, const auto& b) { return a.codimension < b.codimension; });

  out.method =
      "maximal minors of J (" + std::to_string(minors.size()) +
      "), their common factors by half-angle "
      "factorisation (" +
      count_text(common.factors.size(), "codimension-one family", "codimension-one families") +
      "), the rest " +
      (too_large
           ? "not decomposed: the minors have " + std::to_string(minor_terms) +
                 " terms in all, more than the " + std::to_string(options.max_decomposition_terms) +
                 " up to which the decomposition is attempted (a bound on the input, the same on "
                 "every machine), so more families may exist"
       : in_charts
           ? "by a factorising Groebner decomposition in half-angle charts (the trig ring's passed "
             "a tenth of the coefficient limit; " +
                 std::to_string(in_charts->charts) +
                 " charts: all joints in tan(q/2), or one or two at pi; " +
                 count_text(in_charts->pieces, "piece", "pieces") + ", " +
                 std::to_string(in_charts->dropped) +
                 " of codimension other than 2, off the torus or inside others "
                 "dropped; " +
                 std::to_string(in_charts->hypersurfaces) +
                 " mapped back to (cos, sin) as hypersurfaces at fixed angles, the rest by "
                 "elimination)"
           : "by a factorising Groebner decomposition in the trig ring saturated by those "
             "factors (" +
                 count_text(raw_pieces, "piece", "pieces") + ", " + std::to_string(dropped) +
                 " pieces of codimension above the Eagon-Northcott bound or inside others "
                 "dropped)") +
      "; witnesses "
      "at random angles with rational cosine and sine, ranks "
      "exact at "
      "exact witnesses; " +
      std::to_string(work.used()) +
      " Groebner bases; each family is the zero set of its equations; of the " +
      std::to_string(out.components.size()) + " families " + std::to_string(prime_families) +
      " proved irreducible over Q and " + std::to_string(reducible_families) +
      " proved reducible with their prime components listed (minAssGTZ in half-angle charts), " +
      std::to_string(out.components.size() - static_cast<std::size_t>(prime_families) -
                     static_cast<std::size_t>(reducible_families)) +
      " not proved either way";
  if (!options.limits.empty())
    out.method +=
        "; joint limits per family: the witness, else an exact search on slices inside "
        "the limits (which also proves a miss), else Gauss-Newton from inside them";
  if (in_charts && in_charts->unmapped > 0) {
    out.method += "; " + count_text(in_charts->unmapped, "chart piece", "chart pieces") +
                  " not mapped back to (cos, sin), so more families may exist: the largest has " +
                  std::to_string(in_charts->unmapped_terms) +
                  " terms in tan(q/2), above the bound of " + std::to_string(max_closure_terms) +
                  " for an elimination";
  }
  if (!out.complete && !stopped.empty()) {
    out.method +=
        (work.coefficients_spent()
             ? "; the work limit of " + std::to_string(options.max_coefficient_bytes / 1'000'000) +
                   " MB of Groebner-basis coefficients was reached"
             : "; the budget of " + std::to_string(options.max_groebner_bases) +
                   " Groebner bases ran out") +
        " during " + stopped.front() + ", so more families may exist";
  }
  out.groebner_bases = work.used();
  out.coefficient_bytes = coefficient_limit->used();
  coefficient_limit.reset();

  // Transversality at every point, when nothing already decides or blocks the whole arm.
  if (!options.prove_transversality) {
    out.transversality_skipped = "not asked for";
  } else if (!out.complete) {
    out.transversality_skipped = "the decomposition is incomplete";
  } else {
    std::vector<std::vector<ex>> families;
    std::vector<std::size_t> index;  // of each family given, in out.components
    for (const auto& c : out.components) {
      if (c.real == std::optional<bool>(false)) continue;  // no real point: nothing to meet
      if (c.real && c.codimension < c.expected_codimension) {
        out.transversality_skipped = "a family is thinner than its expected codimension";
        break;
      }
      if (c.transversality && !c.transversality->transversal()) {
        out.transversality_skipped = "J is not transversal at a family's exact witness";
        break;
      }
      families.push_back(c.equations);
      index.push_back(static_cast<std::size_t>(&c - out.components.data()));
    }
    if (out.transversality_skipped.empty()) {
      TransversalityProofOptions t = options.transversality;
      if (options.deadline && (!t.deadline || *options.deadline < *t.deadline))
        t.deadline = options.deadline;
      // The deadline ends the proof, not the decomposition already found.
      try {
        out.transversality = transversal_everywhere(M, ring, families, t);
      } catch (const LimitError& e) {
        out.transversality = TransversalityProof{};
        out.transversality->outcome = TransversalityProof::Outcome::limit_reached;
        out.transversality->reason = std::string("the deadline passed (") + e.what() + ")";
      }
      if (out.transversality->outcome == TransversalityProof::Outcome::not_proved) {
        out.transversality->family = index[out.transversality->family];
        try {
          search_non_transversal_point(out, M, ring, v, names, options);
        } catch (const LimitError&) {
          // no point: the entry stays undecided, naming the failed chart
        }
      }
    }
  }
  return out;
}

}  // namespace singscope::symbolic
