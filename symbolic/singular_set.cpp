// The singular set of a non-square (or square) Jacobian as families with witnesses; the method is
// described in singular_set.hpp.
#include "symbolic/singular_set.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "manipulators/errors.hpp"
#include "symbolic/expression_text.hpp"
#include "symbolic/real_roots.hpp"
#include "symbolic/trig_factorization.hpp"

namespace singscope::symbolic {
namespace {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::numeric;
using GiNaC::symbol;

/// Thrown inside when the Groebner-basis budget is spent.
struct BudgetSpent {};

/// Every Groebner basis of this stage goes through here: counted against the budget.
class Work {
 public:
  Work(int budget, Deadline deadline) : budget_(budget), deadline_(deadline) {}
  std::vector<ex> basis(const std::vector<ex>& g, const std::vector<symbol>& v,
                        MonomialOrder order = MonomialOrder::degrevlex) {
    spend();
    return groebner_basis(g, v, order, 0, deadline_);
  }
  IdealSummary summary(const std::vector<ex>& g, const std::vector<symbol>& v) {
    spend();
    return summarize_ideal(g, v, deadline_);
  }
  std::vector<ex> eliminate_z(const std::vector<ex>& g, const symbol& z,
                              const std::vector<symbol>& keep) {
    spend();
    return eliminate(g, {z}, keep, deadline_);
  }
  bool radical_member(const ex& f, const std::vector<ex>& g, const std::vector<symbol>& v) {
    spend();
    return in_radical(f, g, v, deadline_);
  }
  int used() const { return used_; }

 private:
  void spend() {
    if (used_ >= budget_) throw BudgetSpent{};
    ++used_;
  }
  int budget_;
  int used_ = 0;
  Deadline deadline_;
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
std::vector<ex> irreducible_factors(const ex& e) {
  const ex f = GiNaC::factor(e.expand());
  std::vector<ex> ops;
  if (GiNaC::is_a<GiNaC::mul>(f)) {
    for (const auto& op : f) ops.push_back(op);
  } else {
    ops.push_back(f);
  }
  std::vector<ex> out;
  for (ex op : ops) {
    if (GiNaC::is_a<GiNaC::power>(op)) op = op.op(0);
    if (GiNaC::is_a<numeric>(op)) continue;
    out.push_back(op.expand());
  }
  return out;
}

/// Factorising Groebner decomposition: leaves are reduced bases none of whose elements (other
/// than ones in a single joint's variables, kept whole like the circle relations) factors.
void split(const std::vector<ex>& generators, const std::vector<symbol>& vars, const Variables& v,
           Work& work, std::set<std::string>& seen, std::vector<std::vector<ex>>& leaves) {
  const std::vector<ex> basis = work.basis(generators, vars);
  if (basis.size() == 1 && basis.front().is_equal(1)) return;
  // Reduced bases are canonical: an ideal met before (by another branch) is skipped.
  std::string key;
  for (const auto& b : basis) key += to_text(b) + ";";
  if (!seen.insert(key).second) return;
  for (const auto& b : basis) {
    if (single_joint(b, v)) continue;
    const auto factors = irreducible_factors(b);
    if (factors.size() == 1 && GiNaC::is_a<numeric>(GiNaC::normal(b / factors.front()))) continue;
    for (const auto& g : factors) {
      std::vector<ex> next = basis;
      next.push_back(g);
      split(next, vars, v, work, seen, leaves);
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

/// A short irredundant set of equations with the same zero set as `basis` (on the torus).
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
    if (kept.empty() || !work.radical_member(b, with_circles(kept, v), v.all)) kept.push_back(b);
  }
  // A later equation may make an earlier one redundant.
  for (std::size_t i = kept.size(); i-- > 0 && kept.size() > 1;) {
    std::vector<ex> others = kept;
    others.erase(others.begin() + static_cast<long>(i));
    if (work.radical_member(kept[i], with_circles(others, v), v.all)) kept = others;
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
numeric random_rational(std::mt19937_64& rng, int range = 2) {
  std::uniform_int_distribution<int> den(2, 9);
  const int d = den(rng);
  std::uniform_int_distribution<int> num(-range * d, range * d);
  return numeric(num(rng), d);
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

/// Gauss-Newton in the joint angles on `eqs` with `fixed` joints held: a numeric real point.
std::optional<std::vector<double>> solve_numeric(const std::vector<ex>& eqs,
                                                 const std::vector<int>& open, const Variables& v,
                                                 const std::vector<double>& start,
                                                 const TrigRing& ring, std::mt19937_64& rng) {
  std::vector<std::vector<ex>> derivative(eqs.size());
  for (std::size_t i = 0; i < eqs.size(); ++i) {
    for (int j : open) derivative[i].push_back(ring.d_dq(eqs[i], j));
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
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int attempt = 0; attempt < 8; ++attempt) {
    std::vector<double> q = start;
    for (int j : open) q[static_cast<std::size_t>(j)] = angle(rng);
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
      if (f.norm() < 1e-14) return q;
      const Eigen::VectorXd step = d.completeOrthogonalDecomposition().solve(-f);
      for (std::size_t k = 0; k < open.size(); ++k)
        q[static_cast<std::size_t>(open[k])] += step(static_cast<Eigen::Index>(k));
    }
  }
  return std::nullopt;
}

int numeric_rank(const ExMatrix& M, const exmap& point) {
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

struct WitnessSearch {
  const ExMatrix& M;
  const TrigRing& ring;
  const Variables& v;
  Work& work;
  std::mt19937_64& rng;
  const std::vector<std::string>& names;

  /// A real point of V(eqs): free joints at random rational angles, then joints of the
  /// equations fixed the same way until the rest is zero-dimensional, solved exactly.
  std::optional<SingularWitness> find(const std::vector<ex>& eqs,
                                      const std::vector<int>& involved) {
    const int n = ring.joints();
    for (int attempt = 0; attempt < 6; ++attempt) {
      exmap fix;
      auto fix_joint = [&](int j, exmap& into) {
        if (v.pair[static_cast<std::size_t>(j)]) {
          const auto [c, s] = rational_angle(random_rational(rng));
          into[v.pair[static_cast<std::size_t>(j)]->first] = c;
          into[v.pair[static_cast<std::size_t>(j)]->second] = s;
        } else {
          into[*v.plain[static_cast<std::size_t>(j)]] = random_rational(rng);
        }
      };
      for (int j = 0; j < n; ++j) {
        if (std::find(involved.begin(), involved.end(), j) == involved.end()) fix_joint(j, fix);
      }
      std::vector<int> open = involved;
      auto dimension_now = [&](const exmap& at, const std::vector<int>& still_open) {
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
          for (const auto& e : g) {
            if (!e.is_zero()) return -1;
          }
          return 0;
        }
        return work.summary(g, vars).dimension;
      };
      int dim = dimension_now(fix, open);
      if (dim < 0) continue;
      // Fix open joints one at a time while the slice stays non-empty and its dimension drops.
      for (std::size_t k = 0; dim > 0 && k < open.size();) {
        bool fixed = false;
        for (int tries = 0; tries < 3 && !fixed; ++tries) {
          exmap trial = fix;
          fix_joint(open[k], trial);
          std::vector<int> rest = open;
          rest.erase(rest.begin() + static_cast<long>(k));
          const int d = dimension_now(trial, rest);
          if (d == dim - 1) {
            fix = trial;
            open = rest;
            dim = d;
            fixed = true;
          }
        }
        if (!fixed) ++k;
      }
      if (dim != 0) continue;
      exmap solved = fix;
      if (!open.empty() && !solve_rational(eqs, open, v, solved, work, rng)) {
        // Numeric fallback: Gauss-Newton from random starts with the fixed joints held.
        std::vector<double> start(static_cast<std::size_t>(n), 0.0);
        for (int j = 0; j < n; ++j) {
          if (std::find(open.begin(), open.end(), j) != open.end()) continue;
          if (v.pair[static_cast<std::size_t>(j)]) {
            start[static_cast<std::size_t>(j)] =
                std::atan2(to_double(fix.at(v.pair[static_cast<std::size_t>(j)]->second)),
                           to_double(fix.at(v.pair[static_cast<std::size_t>(j)]->first)));
          } else {
            start[static_cast<std::size_t>(j)] =
                to_double(fix.at(*v.plain[static_cast<std::size_t>(j)]));
          }
        }
        const auto q = solve_numeric(eqs, open, v, start, ring, rng);
        if (!q) continue;
        SingularWitness w;
        w.exact = false;
        w.q = *q;
        for (int j = 0; j < n; ++j) {
          const double x = (*q)[static_cast<std::size_t>(j)];
          const bool was_fixed = std::find(open.begin(), open.end(), j) == open.end();
          if (v.pair[static_cast<std::size_t>(j)]) {
            const auto& [c, s] = *v.pair[static_cast<std::size_t>(j)];
            if (was_fixed) {
              w.point[c] = fix.at(c);
              w.point[s] = fix.at(s);
              const numeric cn = GiNaC::ex_to<numeric>(fix.at(c)),
                            sn = GiNaC::ex_to<numeric>(fix.at(s));
              w.values.push_back({names[static_cast<std::size_t>(j)], angle_text(cn, sn), true});
            } else {
              w.point[c] = numeric(std::cos(x));
              w.point[s] = numeric(std::sin(x));
              w.values.push_back(
                  {names[static_cast<std::size_t>(j)], to_decimal(numeric(x), 17), false});
            }
          } else {
            w.point[*v.plain[static_cast<std::size_t>(j)]] =
                was_fixed ? fix.at(*v.plain[static_cast<std::size_t>(j)]) : ex(numeric(x));
            w.values.push_back({names[static_cast<std::size_t>(j)],
                                was_fixed ? to_text(fix.at(*v.plain[static_cast<std::size_t>(j)]))
                                          : to_decimal(numeric(x), 17),
                                was_fixed});
          }
        }
        return w;
      }
      SingularWitness w;
      w.exact = true;
      w.point = solved;
      for (int j = 0; j < n; ++j) {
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
    return std::nullopt;
  }

  /// Fills dimension-independent fields: witness, real, rank (checked below full).
  void settle(SingularComponent& c, int full) {
    c.witness = find(c.equations, c.joints);
    if (!c.witness) {
      c.rank_on_component = -1;
      return;
    }
    c.real = true;
    c.witness_exact = c.witness->exact;
    if (c.witness_exact) {
      GiNaC::matrix m(static_cast<unsigned>(M.size()), static_cast<unsigned>(M.front().size()));
      for (std::size_t r = 0; r < M.size(); ++r) {
        for (std::size_t k = 0; k < M[r].size(); ++k)
          m(static_cast<unsigned>(r), static_cast<unsigned>(k)) = M[r][k];
      }
      const auto rank = exact_rank_at(m, c.witness->point);
      if (!rank) throw std::logic_error("singular set: J is not rational at an exact witness");
      c.rank_on_component = *rank;
    } else {
      c.rank_on_component = numeric_rank(M, c.witness->point);
    }
    if (c.rank_on_component >= full) {
      throw std::logic_error(
          "singular set: J has full rank at the witness of a family (a failed check)");
    }
  }
};

std::string count_text(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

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
  const GiNaC::lst ring_symbols = ring.ring_symbols();
  for (auto& row : M) {
    for (auto& e : row) {
      e = ring.normal_form(e.subs(options.values));
      for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (GiNaC::is_a<symbol>(*it) && std::find(v.all.begin(), v.all.end(), *it) == v.all.end()) {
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
  Work work(options.max_groebner_bases, options.deadline);
  std::mt19937_64 rng(options.seed);
  WitnessSearch search{M, ring, v, work, rng, names};

  const std::vector<ex> minors =
      out.rows == out.cols ? std::vector<ex>{determinant(M, ring)} : maximal_minors(M, ring);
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
    out.components.push_back(std::move(whole));
    out.method = "every maximal minor of J is identically zero: J has rank below full everywhere";
    out.groebner_bases = work.used();
    return out;
  }

  // Codimension one: the common factors of the minors.
  const TrigFactorization common = common_factors(minors, ring);
  ex product = 1;
  std::vector<std::string> stopped;
  for (const TrigFactor& f : common.factors) {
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
  // <minors, circles, 1 - z g>.
  std::size_t raw_pieces = 0, dropped = 0;
  try {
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
    split(generators, vars, v, work, seen, leaves);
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
    std::vector<bool> drop(pieces.size(), false);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      for (std::size_t k = 0; k < pieces.size() && !drop[i]; ++k) {
        if (k == i || drop[k]) continue;
        if (contained(pieces[i], pieces[k], v, work)) drop[i] = true;  // (equal ideals were merged)
      }
    }
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (drop[i]) {
        ++dropped;
        continue;
      }
      SingularComponent c;
      c.equations = short_equations(pieces[i], ring, v, work);
      c.dimension = work.summary(with_circles(c.equations, v), v.all).dimension;
      c.codimension = n - c.dimension;
      std::set<int> joints;
      for (const auto& e : c.equations) {
        for (int j : ring.joints_in(e)) joints.insert(j);
      }
      c.joints.assign(joints.begin(), joints.end());
      out.components.push_back(std::move(c));
    }
  } catch (const BudgetSpent&) {
    out.complete = false;
    stopped.push_back("the decomposition away from the common factors");
  }

  // Witnesses and ranks.
  std::size_t settled = 0;
  for (auto& c : out.components) {
    try {
      search.settle(c, out.rank);
      ++settled;
    } catch (const BudgetSpent&) {
      out.complete = false;
      stopped.push_back("the witness search");
      break;
    }
    if (c.rank_on_component >= 0) {
      c.expected_codimension = (out.rows - c.rank_on_component) * (out.cols - c.rank_on_component);
    }
  }
  std::stable_sort(out.components.begin(), out.components.end(),
                   [](const auto& a, const auto& b) { return a.codimension < b.codimension; });

  out.method =
      "maximal minors of J (" + std::to_string(minors.size()) +
      "), their common factors by half-angle "
      "factorisation (" +
      count_text(common.factors.size(), "codimension-one family", "codimension-one families") +
      "), the rest by a factorising Groebner decomposition in the trig ring saturated by those "
      "factors (" +
      count_text(raw_pieces, "piece", "pieces") + ", " + std::to_string(dropped) +
      " inside others dropped); witnesses at random angles with rational cosine and sine, ranks "
      "exact at "
      "exact witnesses; " +
      std::to_string(work.used()) + " Groebner bases";
  if (!out.complete) {
    out.method += "; the budget of " + std::to_string(options.max_groebner_bases) +
                  " Groebner bases ran out during " + stopped.front() +
                  ", so more families may exist";
  }
  out.groebner_bases = work.used();
  (void)settled;
  (void)ring_symbols;
  return out;
}

}  // namespace singscope::symbolic
