// The singular set of non-square Jacobians against independent oracles: published facts of
// S-R-S arms (LBR iiwa), hand facts of a planar 3R with a 2-D task, and singular values of an
// independently computed numeric Jacobian at points of each family found numerically.
#define BOOST_TEST_MODULE singular_set
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/symbolic/compound_angles.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/ideal.hpp"
#include "singscope/symbolic/shortest_form.hpp"
#include "singscope/symbolic/singular_set.hpp"
#include "singscope/vocabulary/errors.hpp"
#include "tests/support/singular_oracle.hpp"
#include "tests/support/test_support.hpp"
#include "tests/symbolic/analysed_arm.hpp"

using namespace singscope;
using namespace singscope::testing;

namespace {

struct Arm {
  std::unique_ptr<manipulators::Chain> chain;
  std::unique_ptr<symbolic::TrigRing> ring;
  std::unique_ptr<symbolic::Kinematics> kin;
  std::vector<TaskRow> rows;
  symbolic::SingularSet set;
  double seconds = 0;
};

/// The decomposition alone, with the chain's parameter values: the transversality proof has its
/// own tests (test_transversality).
symbolic::SingularSetOptions decomposition_options(const manipulators::Chain& chain) {
  symbolic::SingularSetOptions options;
  options.values = chain.parameter_values();
  options.prove_transversality = false;
  return options;
}

Arm run_chain(manipulators::Chain chain, std::optional<std::vector<TaskRow>> task = std::nullopt,
              bool with_limits = false) {
  Arm a;
  if (task) chain.task = *task;
  a.chain = std::make_unique<manipulators::Chain>(std::move(chain));
  a.ring = std::make_unique<symbolic::TrigRing>(*a.chain);
  a.kin = std::make_unique<symbolic::Kinematics>(*a.chain, *a.ring);
  a.rows = symbolic::resolve_task(*a.chain, symbolic::geometric_jacobian(*a.kin, 0));
  const auto t0 = std::chrono::steady_clock::now();
  symbolic::SingularSetOptions options = decomposition_options(*a.chain);
  if (with_limits)
    for (const manipulators::Joint& j : a.chain->joints)
      options.limits.emplace_back(manipulators::to_double(j.limits.lo, *a.chain),
                                  manipulators::to_double(j.limits.hi, *a.chain));
  a.set = symbolic::singular_set(symbolic::minors_jacobian(*a.kin, a.rows), *a.ring, options);
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

Arm run(const std::string& yaml) { return run_chain(manipulators::parse_dh(yaml, "test.yaml")); }

void print(const Arm& a) {
  std::cout << a.chain->name << ": rank " << a.set.rank << " complete " << a.set.complete << " "
            << a.seconds << " s, " << a.set.groebner_bases << " GB, "
            << a.set.coefficient_bytes / 1e6 << " MB of coefficients\n  " << a.set.method << "\n";
  for (const auto& c : a.set.components) {
    std::cout << "  {";
    for (const auto& e : c.equations) std::cout << symbolic::to_text(e) << "; ";
    std::cout << "} dim " << c.dimension << " codim " << c.codimension << " expected "
              << c.expected_codimension << " rank " << c.rank_on_component << " exact "
              << c.witness_exact << " witness";
    if (c.witness)
      for (const auto& w : c.witness->values) std::cout << " " << w.joint << "=" << w.text;
    std::cout << "\n    " << c.irreducible_reason;
    for (const auto& p : c.primes) {
      std::cout << "\n    prime {";
      for (const auto& e : p.equations) std::cout << symbolic::to_text(e) << "; ";
      std::cout << "} dim " << p.dimension;
    }
    std::cout << std::endl;
  }
}

const char* iiwa = R"(name: LBR iiwa 14 R820
convention: standard
parameters: {d1: 0.36, d3: 0.42, d5: 0.4, d7: 0.126}
joints:
  - {type: R, d: d1, alpha: -pi/2}
  - {type: R, alpha: pi/2}
  - {type: R, d: d3, alpha: pi/2}
  - {type: R, alpha: -pi/2}
  - {type: R, d: d5, alpha: -pi/2}
  - {type: R, alpha: pi/2}
  - {type: R, d: d7}
task: spatial
)";

const char* planar3r = R"(name: planar 3R point
convention: standard
parameters: {a1: 1, a2: 4/5, a3: 1/2}
joints:
  - {type: R, a: a1}
  - {type: R, a: a2}
  - {type: R, a: a3}
task: [vx, vy]
)";

const char* planar2r_yaml = R"(name: planar 2R
convention: standard
joints:
  - {type: R, a: 1}
  - {type: R, a: 1}
task: [vx, vy]
)";

/// Kinova Gen3 7-DoF (tests/cli/arms/kinova-gen3.yaml: the classic DH of its user guide).
std::string gen3() {
  return test::read_file(test::source_dir() / "tests/cli/arms/kinova-gen3.yaml");
}

// KUKA youBot arm (5R), standard DH of the published kinematic model.
const char* youbot = R"(name: youBot arm
convention: standard
parameters: {a1: 0.033, d1: 0.147, a2: 0.155, a3: 0.135, d5: 0.2175}
joints:
  - {type: R, a: a1, d: d1, alpha: pi/2}
  - {type: R, a: a2}
  - {type: R, a: a3}
  - {type: R, alpha: pi/2}
  - {type: R, d: d5}
task: spatial
)";

/// Independent numeric task Jacobian (DH product in doubles) at q.
Eigen::MatrixXd numeric_jacobian(const Arm& a, const std::vector<double>& q) {
  const auto rows = numbers_of(*a.chain);
  std::optional<DhNumbers> tool;
  if (a.chain->tool)
    tool = DhNumbers{false, manipulators::to_double(a.chain->tool->a, *a.chain),
                     manipulators::to_double(a.chain->tool->alpha, *a.chain),
                     manipulators::to_double(a.chain->tool->d, *a.chain),
                     manipulators::to_double(a.chain->tool->theta, *a.chain)};
  const Eigen::MatrixXd J =
      dh_jacobian(rows, a.chain->convention == Convention::modified, q, tool ? &*tool : nullptr);
  Eigen::MatrixXd out(static_cast<Eigen::Index>(a.rows.size()), J.cols());
  for (std::size_t r = 0; r < a.rows.size(); ++r)
    out.row(static_cast<Eigen::Index>(r)) = J.row(row_index(a.rows[r]));
  return out;
}

/// sigma_min / sigma_max of the numeric Jacobian (its smallest of min(rows, cols) values).
double relative_sigma_min(const Eigen::MatrixXd& J) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const auto& s = svd.singularValues();
  return s(s.size() - 1) / s(0);
}

/// Numeric rank with a relative threshold.
int numeric_rank(const Eigen::MatrixXd& J, double tolerance = 1e-9) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const auto& s = svd.singularValues();
  int r = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) r += s(i) > tolerance * s(0) ? 1 : 0;
  return r;
}

/// A polynomial in the joints' cos/sin evaluated in doubles (GiNaC's subs is slow in loops).
class FastPolynomial {
 public:
  FastPolynomial(const Arm& a, const GiNaC::ex& e) {
    std::map<GiNaC::ex, int, GiNaC::ex_is_less> index;
    for (const symbolic::TrigVariable& t : a.ring->trig_variables()) {
      if (t.joint < 0) continue;
      index[t.cos] = 2 * t.joint;
      index[t.sin] = 2 * t.joint + 1;
    }
    const GiNaC::ex x = e.expand();
    auto add_term = [&](const GiNaC::ex& term) {
      Term out;
      auto absorb = [&](const GiNaC::ex& f) {
        if (GiNaC::is_a<GiNaC::numeric>(f)) {
          out.coefficient *= GiNaC::ex_to<GiNaC::numeric>(f).to_double();
        } else if (GiNaC::is_a<GiNaC::power>(f)) {
          out.powers.emplace_back(index.at(f.op(0)),
                                  GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_int());
        } else {
          out.powers.emplace_back(index.at(f), 1);
        }
      };
      if (GiNaC::is_a<GiNaC::mul>(term))
        for (const auto& f : term) absorb(f);
      else
        absorb(term);
      terms_.push_back(std::move(out));
    };
    if (GiNaC::is_a<GiNaC::add>(x))
      for (const auto& t : x) add_term(t);
    else if (!x.is_zero())
      add_term(x);
  }
  double operator()(const std::vector<double>& q) const {
    std::vector<double> cs(2 * q.size());
    for (std::size_t j = 0; j < q.size(); ++j) {
      cs[2 * j] = std::cos(q[j]);
      cs[2 * j + 1] = std::sin(q[j]);
    }
    double sum = 0;
    for (const auto& t : terms_) {
      double p = t.coefficient;
      for (const auto& [i, k] : t.powers) p *= std::pow(cs[static_cast<std::size_t>(i)], k);
      sum += p;
    }
    return sum;
  }

 private:
  struct Term {
    double coefficient = 1;
    std::vector<std::pair<int, int>> powers;
  };
  std::vector<Term> terms_;
};

/// A random point of V(equations) found by Gauss-Newton with finite differences from a random
/// start (the test's own projection, independent of the witness search); nullopt if none.
double coefficient_scale(const Arm& a, const GiNaC::ex& e);

std::optional<std::vector<double>> random_point_on(const Arm& a,
                                                   const std::vector<GiNaC::ex>& given,
                                                   std::mt19937_64& rng) {
  std::vector<FastPolynomial> equations;  // scaled to largest coefficient 1
  for (const auto& e : given) equations.emplace_back(a, e / coefficient_scale(a, e));
  const std::size_t n = a.chain->size();
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  for (int attempt = 0; attempt < 20; ++attempt) {
    std::vector<double> q(n);
    for (auto& x : q) x = angle(rng);
    for (int it = 0; it < 100; ++it) {
      Eigen::VectorXd f(static_cast<Eigen::Index>(equations.size()));
      Eigen::MatrixXd d(static_cast<Eigen::Index>(equations.size()), static_cast<Eigen::Index>(n));
      for (std::size_t i = 0; i < equations.size(); ++i) {
        f(static_cast<Eigen::Index>(i)) = equations[i](q);
        for (std::size_t j = 0; j < n; ++j) {
          std::vector<double> h = q;
          h[j] += 1e-7;
          d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
              (equations[i](h) - f(static_cast<Eigen::Index>(i))) / 1e-7;
        }
      }
      if (f.norm() < 1e-11) return q;
      const Eigen::VectorXd step = d.completeOrthogonalDecomposition().solve(-f);
      for (std::size_t j = 0; j < n; ++j) q[j] += step(static_cast<Eigen::Index>(j));
    }
  }
  return std::nullopt;
}

/// Independent checks of every component: the witness and random points of it found
/// numerically are rank drops of the numeric Jacobian; random joint-space points are not.
void check_numerically(const Arm& a, int points_per_component = 2) {
  std::mt19937_64 rng(11);
  const int full = a.set.rank;
  for (const auto& c : a.set.components) {
    BOOST_TEST(c.codimension == static_cast<int>(a.chain->size()) - c.dimension);
    if (c.real != std::optional<bool>(true)) continue;
    BOOST_REQUIRE(c.witness.has_value());
    const Eigen::MatrixXd Jw = numeric_jacobian(a, c.witness->q);
    BOOST_TEST(numeric_rank(Jw, 1e-7) == c.rank_on_component,
               a.chain->name << ": rank at the witness");
    BOOST_TEST(c.rank_on_component < full);
    BOOST_TEST(c.expected_codimension ==
               (a.set.rows - c.rank_on_component) * (a.set.cols - c.rank_on_component));
    for (int k = 0; k < points_per_component; ++k) {
      const auto q = random_point_on(a, c.equations, rng);
      std::string family;
      for (const auto& e : c.equations) family += symbolic::to_text(e) + "; ";
      BOOST_REQUIRE_MESSAGE(q.has_value(),
                            a.chain->name << ": no numeric point on the real family " << family);
      BOOST_TEST(relative_sigma_min(numeric_jacobian(a, *q)) < 1e-8,
                 a.chain->name << ": J is singular on the family " << family << " sigma ratio "
                               << relative_sigma_min(numeric_jacobian(a, *q)));
    }
  }
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  for (int k = 0; k < 5; ++k) {
    std::vector<double> q(a.chain->size());
    for (auto& x : q) x = angle(rng);
    BOOST_TEST(relative_sigma_min(numeric_jacobian(a, q)) > 1e-6,
               a.chain->name << ": generic point is regular");
  }
}

/// All maximal minors of a numeric matrix (subsets of the longer side).
std::vector<double> numeric_minors(const Eigen::MatrixXd& J) {
  const bool wide = J.cols() >= J.rows();
  const Eigen::MatrixXd M = wide ? J : Eigen::MatrixXd(J.transpose());
  const Eigen::Index k = M.rows(), n = M.cols();
  std::vector<double> out;
  std::vector<Eigen::Index> pick(static_cast<std::size_t>(k));
  for (Eigen::Index i = 0; i < k; ++i) pick[static_cast<std::size_t>(i)] = i;
  for (;;) {
    Eigen::MatrixXd sub(k, k);
    for (Eigen::Index c = 0; c < k; ++c) sub.col(c) = M.col(pick[static_cast<std::size_t>(c)]);
    out.push_back(sub.determinant());
    Eigen::Index i = k;
    while (i > 0 && pick[static_cast<std::size_t>(i - 1)] == n - k + i - 1) --i;
    if (i == 0) break;
    ++pick[static_cast<std::size_t>(i - 1)];
    for (Eigen::Index j = i; j < k; ++j)
      pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j - 1)] + 1;
  }
  return out;
}

/// Largest absolute coefficient of a polynomial (to compare its values across equations).
double coefficient_scale(const Arm& a, const GiNaC::ex& e) {
  GiNaC::exmap ones;
  for (const symbolic::TrigVariable& t : a.ring->trig_variables()) {
    ones[t.cos] = 1;
    ones[t.sin] = 1;
  }
  double largest = 0;
  const GiNaC::ex x = e.expand();
  auto absorb = [&](const GiNaC::ex& term) {
    largest = std::max(
        largest, std::abs(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(term.subs(ones))).to_double()));
  };
  if (GiNaC::is_a<GiNaC::add>(x))
    for (const auto& t : x) absorb(t);
  else
    absorb(x);
  return largest;
}

/// Completeness, numerically: on two-joint slices (every pair of joints free, the others at
/// random angles) Gauss-Newton on the numeric maximal minors from a grid of starts finds the
/// slice's singular points; each must satisfy the equations of some listed real family.
/// Returns the number of singular points found.
int check_complete_on_slices(const Arm& a, int grid = 4) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  const std::size_t n = a.chain->size();
  std::vector<std::vector<FastPolynomial>> families;  // equations scaled to largest coefficient 1
  for (const auto& c : a.set.components) {
    families.emplace_back();
    for (const auto& e : c.equations) families.back().emplace_back(a, e / coefficient_scale(a, e));
  }
  int found = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = i + 1; k < n; ++k) {
      std::vector<double> base(n);
      for (auto& x : base) x = angle(rng);
      for (int gi = 0; gi < grid; ++gi) {
        for (int gk = 0; gk < grid; ++gk) {
          std::vector<double> q = base;
          q[i] = -3.0 + 6.0 * (gi + 0.5) / grid;
          q[k] = -3.0 + 6.0 * (gk + 0.5) / grid;
          bool converged = false;
          for (int it = 0; it < 40 && !converged; ++it) {
            const auto f0 = numeric_minors(numeric_jacobian(a, q));
            Eigen::VectorXd f =
                Eigen::Map<const Eigen::VectorXd>(f0.data(), static_cast<Eigen::Index>(f0.size()));
            if (f.norm() < 1e-13) {
              converged = true;
              break;
            }
            Eigen::MatrixXd d(f.size(), 2);
            for (int c = 0; c < 2; ++c) {
              std::vector<double> h = q;
              h[c == 0 ? i : k] += 1e-7;
              const auto f1 = numeric_minors(numeric_jacobian(a, h));
              for (Eigen::Index r = 0; r < f.size(); ++r)
                d(r, c) = (f1[static_cast<std::size_t>(r)] - f(r)) / 1e-7;
            }
            const Eigen::VectorXd step = d.completeOrthogonalDecomposition().solve(-f);
            q[i] += step(0);
            q[k] += step(1);
            if (it == 12 && f.norm() > 1e-4) break;  // not approaching a singular point
          }
          if (!converged) continue;
          ++found;
          const bool explained = std::any_of(families.begin(), families.end(), [&](const auto& f) {
            return std::all_of(f.begin(), f.end(),
                               [&](const FastPolynomial& e) { return std::abs(e(q)) <= 1e-4; });
          });
          std::ostringstream where;
          for (double x : q) where << " " << x;
          BOOST_TEST(explained, a.chain->name << ": a singular point on the slice of joints "
                                              << i + 1 << ", " << k + 1 << " lies on no family: q ="
                                              << where.str() << ", sigma_min/sigma_max "
                                              << relative_sigma_min(numeric_jacobian(a, q)));
        }
      }
    }
  }
  return found;
}

/// The component whose equations are, up to order and rational multiples, `texts`.
const symbolic::SingularComponent* find_component(Arm& a, const std::vector<std::string>& texts) {
  GiNaC::symtab table;
  for (const manipulators::Joint& j : a.chain->joints)
    table[j.variable] = manipulators::symbol_named(j.variable);
  GiNaC::parser reader(table, true);
  std::vector<GiNaC::ex> wanted;
  for (const auto& t : texts) wanted.push_back(a.ring->from_functions(reader(t)));
  for (const auto& c : a.set.components) {
    if (c.equations.size() != wanted.size()) continue;
    const bool all = std::all_of(wanted.begin(), wanted.end(), [&](const GiNaC::ex& w) {
      return std::any_of(c.equations.begin(), c.equations.end(), [&](const GiNaC::ex& e) {
        const GiNaC::ex ratio = GiNaC::normal(e / w);
        return GiNaC::is_a<GiNaC::numeric>(ratio);
      });
    });
    if (all) return &c;
  }
  return nullptr;
}

/// True when one of c's prime components has, up to order and rational multiples, `texts`
/// among its equations' ideal: every text lies in the prime and the prime's equations in the
/// ideal of the texts with the circle relations (same ideal).
bool find_prime(const symbolic::SingularComponent& c, const Arm& a,
                const std::vector<std::string>& texts);

/// The first four joints of the iiwa with the wrist centre as end point: a 3 x 4 positioning J.
const char* iiwa_arm = R"(name: iiwa positioning arm
convention: standard
parameters: {d1: 0.36, d3: 0.42, d5: 0.4}
joints:
  - {type: R, d: d1, alpha: -pi/2}
  - {type: R, alpha: pi/2}
  - {type: R, d: d3, alpha: pi/2}
  - {type: R, alpha: -pi/2}
tool: {d: d5}
task: [vx, vy, vz]
)";

/// Singular's text of a ring element: pairs cos(qj), sin(qj) as cj, sj.
std::string singular_text(const GiNaC::ex& e, const Arm& a) {
  GiNaC::exmap rename;
  for (const symbolic::TrigVariable& t : a.ring->trig_variables()) {
    rename[t.cos] = manipulators::symbol_named("c" + std::to_string(t.joint + 1));
    rename[t.sin] = manipulators::symbol_named("s" + std::to_string(t.joint + 1));
  }
  return symbolic::to_text(a.ring->normal_form(e.subs(a.chain->parameter_values())).subs(rename));
}

/// The oracle: the Singular program's minimal associated primes (minAssGTZ) of the maximal
/// minors with the circle relations. For each prime: its dimension and the first of our families
/// whose equations all lie in it (-1 if none). Empty when the program cannot be run.
std::vector<std::pair<int, int>> singular_primes(const Arm& a, const symbolic::ExMatrix& J) {
  const int n = static_cast<int>(a.chain->size());
  std::string vars, circles;
  for (int j = 1; j <= n; ++j) {
    vars += (j > 1 ? "," : "") + std::string("c") + std::to_string(j) + ",s" + std::to_string(j);
    circles += ", c" + std::to_string(j) + "^2+s" + std::to_string(j) + "^2-1";
  }
  std::string script = "LIB \"primdec.lib\";\nring r = 0, (" + vars + "), dp;\n";
  script += "matrix J[" + std::to_string(J.size()) + "][" + std::to_string(n) + "] = ";
  for (std::size_t r = 0; r < J.size(); ++r)
    for (int c = 0; c < n; ++c)
      script += (r || c ? ", " : "") + singular_text(J[r][static_cast<std::size_t>(c)], a);
  script += ";\nideal I = minor(J, " + std::to_string(a.set.rank) + ")" + circles + ";\n";
  script += "list P = minAssGTZ(I);\n";
  for (std::size_t k = 0; k < a.set.components.size(); ++k) {
    script += "ideal F" + std::to_string(k) + " = ";
    const auto& eqs = a.set.components[k].equations;
    for (std::size_t i = 0; i < eqs.size(); ++i)
      script += (i ? ", " : "") + singular_text(eqs[i], a);
    script += ";\n";
  }
  script +=
      "int i; int k; int found;\nfor (i = 1; i <= size(P); i++) {\n  ideal G = std(P[i]); found = "
      "-1;\n";
  for (std::size_t k = 0; k < a.set.components.size(); ++k)
    script += "  if (found == -1) { if (size(reduce(F" + std::to_string(k) +
              ", G)) == 0) { found = " + std::to_string(k) + "; } }\n";
  script += "  print(\"prime \" + string(dim(G)) + \" \" + string(found));\n}\nquit;\n";
  const std::string file =
      "/tmp/singscope_test_singular_set_" + std::to_string(::getpid()) + ".sing";
  { std::ofstream(file) << script; }
  std::vector<std::pair<int, int>> out;
  FILE* pipe = ::popen(("Singular -q --no-warn " + file + " 2>/dev/null").c_str(), "r");
  if (!pipe) return out;
  char line[256];
  while (std::fgets(line, sizeof line, pipe)) {
    int dim = 0, family = 0;
    if (std::sscanf(line, "prime %d %d", &dim, &family) == 2) out.emplace_back(dim, family);
  }
  ::pclose(pipe);
  if (out.empty())
    BOOST_TEST_MESSAGE("Singular script kept: " << file);
  else
    std::remove(file.c_str());
  return out;
}

/// Every prime of the oracle lies in one of our families, every family holds a prime of its
/// own dimension, and no prime is larger than the family it lies in.
void compare_with_singular(const Arm& a) {
  if (std::system("Singular --version > /dev/null 2>&1") != 0) {
    BOOST_TEST_MESSAGE("the Singular program is not installed: oracle skipped");
    return;
  }
  const auto primes = singular_primes(a, symbolic::minors_jacobian(*a.kin, a.rows));
  BOOST_REQUIRE(!primes.empty());
  BOOST_TEST_MESSAGE(a.chain->name << ": " << primes.size() << " primes from the Singular program, "
                                   << a.set.components.size() << " families");
  std::vector<int> top(a.set.components.size(), -1);
  for (const auto& [dim, family] : primes) {
    BOOST_TEST(family >= 0,
               a.chain->name << ": a prime of dimension " << dim << " outside every family");
    if (family < 0) continue;
    BOOST_TEST(dim <= a.set.components[static_cast<std::size_t>(family)].dimension);
    top[static_cast<std::size_t>(family)] = std::max(top[static_cast<std::size_t>(family)], dim);
  }
  for (std::size_t k = 0; k < top.size(); ++k)
    BOOST_TEST(top[k] == a.set.components[k].dimension,
               a.chain->name << ": family " << k << " has no prime of its dimension");
}
/// V(x) inside V(y) on the torus: every equation of y lies in the radical of x's equations with
/// the circle relations of all the ring's joints (an exact test, independent of the stage).
bool family_inside(const symbolic::SingularComponent& x, const symbolic::SingularComponent& y,
                   const symbolic::TrigRing& ring) {
  std::vector<GiNaC::symbol> vars;
  std::vector<GiNaC::ex> g;
  for (const symbolic::TrigVariable& t : ring.trig_variables()) {
    if (t.joint < 0) continue;
    vars.push_back(GiNaC::ex_to<GiNaC::symbol>(t.cos));
    vars.push_back(GiNaC::ex_to<GiNaC::symbol>(t.sin));
    g.push_back(t.cos * t.cos + t.sin * t.sin - 1);
  }
  g.insert(g.end(), x.equations.begin(), x.equations.end());
  return std::all_of(y.equations.begin(), y.equations.end(),
                     [&](const GiNaC::ex& f) { return symbolic::in_radical(f, g, vars); });
}

/// The reduced degrevlex basis, in Singular's syntax, of the ideal of `equations` with the circle
/// relations of the joints they involve, and those variables.
std::pair<std::vector<GiNaC::ex>, std::vector<GiNaC::symbol>> trig_ideal(
    const std::vector<GiNaC::ex>& equations, const Arm& a) {
  std::vector<GiNaC::ex> gens;
  std::vector<GiNaC::symbol> vars;
  for (const symbolic::TrigVariable& t : a.ring->trig_variables()) {
    if (t.joint < 0) continue;
    if (std::none_of(equations.begin(), equations.end(),
                     [&](const GiNaC::ex& e) { return e.has(t.cos) || e.has(t.sin); }))
      continue;
    vars.push_back(GiNaC::ex_to<GiNaC::symbol>(t.cos));
    vars.push_back(GiNaC::ex_to<GiNaC::symbol>(t.sin));
    gens.push_back(t.cos * t.cos + t.sin * t.sin - 1);
  }
  gens.insert(gens.end(), equations.begin(), equations.end());
  return {gens, vars};
}

/// Canonical text of a prime: its reduced basis over the given variables.
std::string prime_text(const std::vector<GiNaC::ex>& gens, const std::vector<GiNaC::symbol>& vars) {
  std::string out;
  for (const auto& b : symbolic::groebner_basis(gens, vars)) out += symbolic::to_text(b) + ";";
  return out;
}

/// The oracle for a family's split: the Singular program's minAssGTZ of the family's equations
/// with the circle relations (in (c, s), no charts), compared prime by prime with ours.
void compare_primes_with_singular(const symbolic::SingularComponent& c, const Arm& a) {
  if (std::system("Singular --version > /dev/null 2>&1") != 0) return;
  const auto [gens, vars] = trig_ideal(c.equations, a);
  std::string names, ideal_text;
  GiNaC::exmap rename, back;
  GiNaC::symtab table;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const std::string name = "v" + std::to_string(i);
    const GiNaC::symbol fresh(name);
    rename[vars[i]] = fresh;
    back[fresh] = vars[i];
    table[name] = fresh;
    names += (i ? "," : "") + name;
  }
  for (const auto& g : gens)
    ideal_text += (ideal_text.empty() ? "" : ",") + symbolic::to_text(g.subs(rename).expand());
  const std::string out =
      run_singular("LIB \"primdec.lib\";\nring r = 0, (" + names +
                   "), dp;\nshort = 0;\nideal I = " + ideal_text +
                   ";\nlist P = minAssGTZ(I);\nint i; int k;\nfor (i = 1; i <= size(P); i++) {\n"
                   "  for (k = 1; k <= ncols(P[i]); k++) { print(\"g \" + string(P[i][k])); }\n"
                   "  print(\"end\");\n}\nquit;\n");
  GiNaC::parser reader(table, true);
  std::set<std::string> theirs, ours;
  std::vector<GiNaC::ex> current;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("g ", 0) == 0) {
      current.push_back(reader(line.substr(2)).subs(back));
    } else if (line == "end") {
      theirs.insert(prime_text(current, vars));
      current.clear();
    }
  }
  if (c.irreducible == symbolic::Irreducibility::proved) {
    ours.insert(prime_text(gens, vars));
  } else {
    for (const auto& p : c.primes) ours.insert(prime_text(trig_ideal(p.equations, a).first, vars));
  }
  BOOST_TEST(theirs.size() == ours.size());
  BOOST_TEST((theirs == ours));
}

bool find_prime(const symbolic::SingularComponent& c, const Arm& a,
                const std::vector<std::string>& texts) {
  GiNaC::symtab table;
  for (const manipulators::Joint& j : a.chain->joints)
    table[j.variable] = manipulators::symbol_named(j.variable);
  GiNaC::parser reader(table, true);
  std::vector<GiNaC::ex> wanted;
  for (const auto& t : texts) wanted.push_back(a.ring->from_functions(reader(t)));
  for (const auto& p : c.primes) {
    auto [gens, vars] = trig_ideal(p.equations, a);
    auto [wanted_gens, wanted_vars] = trig_ideal(wanted, a);
    if (vars.size() != wanted_vars.size()) continue;
    if (prime_text(gens, vars) == prime_text(wanted_gens, vars)) return true;
  }
  return false;
}
}  // namespace

BOOST_AUTO_TEST_CASE(planar_3r_point_task) {
  // Hand facts: a planar 3R positioning a point (2 x 3 J) loses rank exactly when all links are
  // collinear (q2, q3 in {0, pi}); that set has dimension 1, codimension 2 = (2 - 1)(3 - 1).
  Arm a = run(planar3r);
  BOOST_TEST(a.set.rank == 2);
  BOOST_TEST(a.set.complete);
  BOOST_REQUIRE(a.set.components.size() == 1u);
  const auto* c = find_component(a, {"sin(q2)", "sin(q3)"});
  BOOST_REQUIRE(c != nullptr);
  BOOST_TEST(c->dimension == 1);
  BOOST_TEST(c->codimension == 2);
  BOOST_TEST(c->rank_on_component == 1);
  BOOST_TEST(c->expected_codimension == 2);
  BOOST_TEST(c->witness_exact);
  BOOST_TEST((c->joints == std::vector<int>{1, 2}));
  check_numerically(a);
  compare_with_singular(a);
}

BOOST_AUTO_TEST_CASE(spatial_4r_positioning) {
  // 3 x 4 (a redundant positioning arm): against the Singular program's decomposition.
  Arm a = run(iiwa_arm);
  BOOST_TEST(a.set.rank == 3);
  BOOST_TEST(a.set.complete);
  BOOST_TEST(find_component(a, {"sin(q4)"}) != nullptr);  // stretched elbow
  check_numerically(a);
  compare_with_singular(a);
}

BOOST_AUTO_TEST_CASE(half_angle_charts_take_over_from_the_trig_ring) {
  // With a coefficient limit the trig ring's decomposition cannot meet (a tenth of it is its
  // share), the half-angle charts decompose the rest. Their families can be finer (a value at pi
  // is a chart of its own: sin q2 = sin q3 = 0 comes back as its four sign cases) but cover the
  // same set: each lies in a family of the trig ring's decomposition, and each of those holds one
  // of its dimension (V(A) in V(B) by radical membership with the circle relations). For the
  // 3 x 4 positioning arm (common factor sin q4, codimension-2 families besides) also against the
  // Singular program's primes of the minors; the youBot-class arm is 6 x 5.
  for (const char* yaml : {iiwa_arm, youbot}) {
    Arm a = run(yaml);
    const symbolic::SingularSet whole = a.set;
    symbolic::SingularSetOptions options = decomposition_options(*a.chain);
    for (std::uint64_t bytes = 20'000; bytes < 40'000'000; bytes *= 2) {
      options.max_coefficient_bytes = bytes;
      a.set = symbolic::singular_set(symbolic::minors_jacobian(*a.kin, a.rows), *a.ring, options);
      if (a.set.complete) break;
    }
    const auto inside = [&](const symbolic::SingularComponent& x,
                            const symbolic::SingularComponent& y) {
      return family_inside(x, y, *a.ring);
    };
    BOOST_TEST_CONTEXT(a.chain->name << ": " << a.set.method) {
      BOOST_TEST(a.set.complete);
      BOOST_TEST(a.set.method.find("in half-angle charts") != std::string::npos);
      for (const auto& c : a.set.components) {
        BOOST_TEST((c.real == std::optional<bool>(true)));
        BOOST_TEST(c.rank_on_component < a.set.rank);
        BOOST_TEST(std::any_of(whole.components.begin(), whole.components.end(),
                               [&](const auto& w) { return inside(c, w); }));
      }
      for (const auto& w : whole.components)
        BOOST_TEST(
            std::any_of(a.set.components.begin(), a.set.components.end(),
                        [&](const auto& c) { return c.dimension == w.dimension && inside(c, w); }));
      check_numerically(a);
      if (yaml == iiwa_arm) compare_with_singular(a);
    }
  }
}

BOOST_AUTO_TEST_CASE(a_chart_family_excludes_the_common_factor) {
  // A 1 x 2 "Jacobian" sin(q1) [f, g] of a planar 2R ring: the common factor sin q1 = 0 is a
  // family of its own, and the rest, V(f, g), is points. Forced into the half-angle charts, the
  // main chart gives V(f, g) as one piece; that family must not be the minors' zero set, which
  // holds the whole line q1 = 0 too.
  manipulators::Chain chain = manipulators::parse_dh(planar2r_yaml, "p.yaml");
  symbolic::TrigRing ring(chain);
  const symbolic::TrigVariable* p1 = ring.joint_pair(0);
  const symbolic::TrigVariable* p2 = ring.joint_pair(1);
  const GiNaC::ex f = p1->cos + p2->cos - GiNaC::numeric(1, 3);
  const GiNaC::ex g = p1->sin - 2 * p2->sin + GiNaC::numeric(1, 5);
  symbolic::SingularSetOptions options;
  options.prove_transversality = false;
  symbolic::SingularSet set;
  for (std::uint64_t bytes = 2'000; bytes < 40'000'000; bytes *= 2) {
    options.max_coefficient_bytes = bytes;
    set = symbolic::singular_set({{p1->sin * f, p1->sin * g}}, ring, options);
    if (set.complete) break;
  }
  BOOST_TEST_CONTEXT(set.method) {
    BOOST_TEST(set.complete);
    BOOST_TEST(set.method.find("in half-angle charts") != std::string::npos);
    int points = 0;
    for (const auto& c : set.components) {
      if (c.codimension_one) continue;
      ++points;
      BOOST_TEST(c.dimension == 0);
      // Some equation is nonzero on the line q1 = 0 (at q2 = atan2(4/5, 3/5)).
      const GiNaC::exmap at{{p1->cos, 1},
                            {p1->sin, 0},
                            {p2->cos, GiNaC::numeric(3, 5)},
                            {p2->sin, GiNaC::numeric(4, 5)}};
      BOOST_TEST(std::any_of(c.equations.begin(), c.equations.end(),
                             [&](const GiNaC::ex& e) { return !e.subs(at).expand().is_zero(); }));
      // V(f, g) has no point with sin q1 = 0, so the family is V(f, g) itself (radical equality).
      const std::vector<GiNaC::symbol> vars{
          GiNaC::ex_to<GiNaC::symbol>(p1->cos), GiNaC::ex_to<GiNaC::symbol>(p1->sin),
          GiNaC::ex_to<GiNaC::symbol>(p2->cos), GiNaC::ex_to<GiNaC::symbol>(p2->sin)};
      const GiNaC::ex circle1 = p1->cos * p1->cos + p1->sin * p1->sin - 1,
                      circle2 = p2->cos * p2->cos + p2->sin * p2->sin - 1;
      std::vector<GiNaC::ex> family = c.equations;
      family.push_back(circle1);
      family.push_back(circle2);
      for (const GiNaC::ex& e : {f, g}) BOOST_TEST(symbolic::in_radical(e, family, vars));
      for (const GiNaC::ex& e : c.equations)
        BOOST_TEST(symbolic::in_radical(e, {f, g, circle1, circle2}, vars));
    }
    BOOST_TEST(points == 1);
  }
}

BOOST_AUTO_TEST_CASE(a_chart_piece_at_a_fixed_angle_maps_back_without_elimination) {
  // A 2 x 3 "Jacobian" [[1 - cos q1, 0, F], [0, 1, 0]] of a planar 3R ring (maximal minors
  // 1 - cos q1 and -F), F = 8 f cos^2(q2/2) cos^2(q3/2) for
  // f = tan(q2/2) + tan(q3/2) - 1/2: V = {q1 = 0} ∩ V(F), and V(F) is the curve f = 0 together
  // with the lines q2 = pi and q3 = pi (f has odd degree in both). In the main chart the piece
  // {t1 = 0, f = 0} maps back as a hypersurface at a fixed angle; its closure must not hold those
  // lines. Oracle: the trig ring's own decomposition (radical membership both ways) and points.
  manipulators::Chain chain = manipulators::parse_dh(planar3r, "p.yaml");
  symbolic::TrigRing ring(chain);
  const symbolic::TrigVariable* p1 = ring.joint_pair(0);
  const symbolic::TrigVariable* p2 = ring.joint_pair(1);
  const symbolic::TrigVariable* p3 = ring.joint_pair(2);
  const GiNaC::ex F =
      2 * p2->sin * (1 + p3->cos) + 2 * (1 + p2->cos) * p3->sin - (1 + p2->cos) * (1 + p3->cos);
  const symbolic::ExMatrix M{{1 - p1->cos, 0, F.expand()}, {0, 1, 0}};
  symbolic::SingularSetOptions options;
  options.prove_transversality = false;
  const symbolic::SingularSet whole = symbolic::singular_set(M, ring, options);
  symbolic::SingularSet set;
  for (std::uint64_t bytes = 2'000; bytes < 40'000'000; bytes *= 2) {
    options.max_coefficient_bytes = bytes;
    set = symbolic::singular_set(M, ring, options);
    if (set.complete) break;
  }
  const auto inside = [&](const symbolic::SingularComponent& x,
                          const symbolic::SingularComponent& y) {
    return family_inside(x, y, ring);
  };
  const auto vanish = [](const symbolic::SingularComponent& c, const GiNaC::exmap& at) {
    return std::all_of(c.equations.begin(), c.equations.end(),
                       [&](const GiNaC::ex& e) { return e.subs(at).expand().is_zero(); });
  };
  // On the curve: q1 = 0, tan(q2/2) = tan(q3/2) = 1/4. On the line q2 = pi only: q3 = atan2(4/5,
  // 3/5) (f has leading coefficient 1 in tan(q2/2), so the curve never reaches q2 = pi).
  const GiNaC::numeric c4(15, 17), s4(8, 17);
  const GiNaC::exmap on_curve{{p1->cos, 1},  {p1->sin, 0},  {p2->cos, c4},
                              {p2->sin, s4}, {p3->cos, c4}, {p3->sin, s4}};
  const GiNaC::exmap on_line{{p1->cos, 1},
                             {p1->sin, 0},
                             {p2->cos, -1},
                             {p2->sin, 0},
                             {p3->cos, GiNaC::numeric(3, 5)},
                             {p3->sin, GiNaC::numeric(4, 5)}};
  GiNaC::exmap on_other_line = on_line;  // q3 = pi, q2 = atan2(4/5, 3/5)
  on_other_line[p2->cos] = GiNaC::numeric(3, 5);
  on_other_line[p2->sin] = GiNaC::numeric(4, 5);
  on_other_line[p3->cos] = -1;
  on_other_line[p3->sin] = 0;
  BOOST_TEST_CONTEXT(set.method) {
    BOOST_TEST(whole.complete);
    BOOST_TEST(set.complete);
    BOOST_TEST(set.method.find("in half-angle charts") != std::string::npos);
    BOOST_TEST(set.method.find("; 1 mapped back to (cos, sin) as hypersurfaces") !=
               std::string::npos);
    BOOST_TEST(set.components.size() == 3);
    int curves = 0, lines = 0;
    for (const auto& c : set.components) {
      BOOST_TEST(c.dimension == 1);
      BOOST_TEST(std::any_of(whole.components.begin(), whole.components.end(),
                             [&](const auto& w) { return inside(c, w); }));
      if (vanish(c, on_curve)) {
        ++curves;
        BOOST_TEST(!vanish(c, on_line));
      }
      lines += vanish(c, on_line) ? 1 : 0;
    }
    BOOST_TEST(curves == 1);
    BOOST_TEST(lines == 1);
    BOOST_TEST(std::count_if(set.components.begin(), set.components.end(), [&](const auto& c) {
                 return vanish(c, on_other_line) && !vanish(c, on_curve);
               }) == 1);
    // The trig ring's families can be coarser (F is irreducible as a polynomial in cos, sin):
    // each holds a chart family of its dimension.
    for (const auto& w : whole.components)
      BOOST_TEST(std::any_of(set.components.begin(), set.components.end(), [&](const auto& c) {
        return c.dimension == w.dimension && inside(c, w);
      }));
  }
}

BOOST_AUTO_TEST_CASE(a_budget_spent_while_slicing_leaves_the_family_not_proved) {
  // The slicing of a family (one chart allowed, so every iiwa family is sliced) spends Groebner
  // bases of the stage's budget; at every budget the run ends normally, each family decided or
  // not_proved with a reason (the budget's exception once escaped singular_set()).
  Arm a = run(iiwa);
  symbolic::SingularSetOptions options = decomposition_options(*a.chain);
  options.max_prime_charts = 1;
  int stopped = 0;
  for (int budget = 50; budget <= 600; budget += 50) {
    options.max_groebner_bases = budget;
    symbolic::SingularSet set;
    BOOST_REQUIRE_NO_THROW(
        set = symbolic::singular_set(symbolic::minors_jacobian(*a.kin, a.rows), *a.ring, options));
    for (const auto& c : set.components) {
      if (c.irreducible != symbolic::Irreducibility::not_proved) continue;
      BOOST_TEST(!c.irreducible_reason.empty());
      if (c.irreducible_reason.find("budget") != std::string::npos) ++stopped;
    }
  }
  BOOST_TEST(stopped >= 1);  // some budget ran out inside the slicing
}

BOOST_AUTO_TEST_CASE(iiwa_srs_families) {
  // Published S-R-S facts: elbow sin q4 = 0 (codimension 1, expected 2: non-generic), shoulder
  // sin q2 = cos q3 = 0, wrist sin q6 = cos q5 = 0, double sin q2 = sin q6 = 0; q1, q7 free.
  Arm a = run(iiwa);
  if (a.set.components.size() != 4u) print(a);
  BOOST_TEST(a.set.rank == 6);
  BOOST_TEST(a.set.complete);
  BOOST_TEST(a.set.components.size() == 4u);
  const auto* elbow = find_component(a, {"sin(q4)"});
  const auto* shoulder = find_component(a, {"sin(q2)", "cos(q3)"});
  const auto* wrist = find_component(a, {"sin(q6)", "cos(q5)"});
  const auto* both = find_component(a, {"sin(q2)", "sin(q6)"});
  BOOST_REQUIRE(elbow != nullptr);
  BOOST_REQUIRE(shoulder != nullptr);
  BOOST_REQUIRE(wrist != nullptr);
  BOOST_REQUIRE(both != nullptr);
  BOOST_TEST(elbow->codimension == 1);
  BOOST_TEST(elbow->expected_codimension == 2);
  BOOST_TEST(elbow->codimension_one);
  for (const auto* c : {shoulder, wrist, both}) {
    BOOST_TEST(c->codimension == 2);
    BOOST_TEST(c->expected_codimension == 2);
  }
  for (const auto& c : a.set.components) {
    BOOST_TEST(c.rank_on_component == 5);
    BOOST_TEST(c.witness_exact);
    BOOST_TEST((c.real == std::optional<bool>(true)));
  }
  // Rank 4 at q2 = q4 = q6 = 0 (numeric, independent Jacobian).
  BOOST_TEST(numeric_rank(numeric_jacobian(a, {0.3, 0, -0.7, 0, 1.1, 0, 0.2})) == 4);
  check_numerically(a);
  BOOST_TEST(check_complete_on_slices(a) > 0);
  BOOST_TEST(a.seconds < 10.0);  // about 0.05 s on one core; loose for sanitizer runs
  // Irreducible means prime in the trig ring: sin q4 = 0 is q4 = 0 and q4 = pi, and each
  // two-joint family is four points of its pair of circles; each prime as the Singular program
  // finds it.
  BOOST_TEST((elbow->irreducible == symbolic::Irreducibility::reducible));
  BOOST_TEST(elbow->primes.size() == 2u);
  for (const auto* c : {shoulder, wrist, both}) {
    BOOST_TEST((c->irreducible == symbolic::Irreducibility::reducible));
    BOOST_TEST(c->primes.size() == 4u);
  }
  for (const auto& c : a.set.components) {
    for (const auto& p : c.primes) BOOST_TEST(p.dimension == c.dimension);
    compare_primes_with_singular(c, a);
  }
  BOOST_TEST(find_prime(*elbow, a, {"sin(q4)", "cos(q4) - 1"}));
  BOOST_TEST(find_prime(*elbow, a, {"sin(q4)", "cos(q4) + 1"}));
}

BOOST_AUTO_TEST_CASE(an_irreducible_polynomial_that_splits_on_the_torus) {
  // A 1 x 2 "Jacobian" [sin(q1 - q2), 0] of a planar 2R ring: the one family sin(q1 - q2) = 0 is
  // an irreducible polynomial in (c, s) but two components on the torus, q1 = q2 and
  // q1 = q2 + pi; a family with one prime is proved irreducible.
  manipulators::Chain chain = manipulators::parse_dh(planar2r_yaml, "p.yaml");
  Arm a;
  a.chain = std::make_unique<manipulators::Chain>(std::move(chain));
  a.ring = std::make_unique<symbolic::TrigRing>(*a.chain);
  const symbolic::TrigVariable* p1 = a.ring->joint_pair(0);
  const symbolic::TrigVariable* p2 = a.ring->joint_pair(1);
  BOOST_REQUIRE(p1 != nullptr);
  BOOST_REQUIRE(p2 != nullptr);
  const GiNaC::ex difference = p1->sin * p2->cos - p1->cos * p2->sin;
  a.set = symbolic::singular_set({{difference, 0}}, *a.ring);
  BOOST_REQUIRE(a.set.components.size() == 1u);
  const auto& family = a.set.components.front();
  BOOST_TEST((family.irreducible == symbolic::Irreducibility::reducible));
  BOOST_REQUIRE(family.primes.size() == 2u);
  for (const auto& p : family.primes) BOOST_TEST(p.dimension == 1);
  compare_primes_with_singular(family, a);
  // q1 = q2: cos q1 - cos q2 and sin q1 - sin q2 vanish on one prime, their sums on the other.
  BOOST_TEST(find_prime(family, a, {"cos(q1) - cos(q2)", "sin(q1) - sin(q2)"}));
  BOOST_TEST(find_prime(family, a, {"cos(q1) + cos(q2)", "sin(q1) + sin(q2)"}));
  // sin(q1) + sin(q2) - 1/2 = 0: irreducible on the torus.
  a.set = symbolic::singular_set({{p1->sin + p2->sin - GiNaC::numeric(1, 2), 0}}, *a.ring);
  BOOST_REQUIRE(a.set.components.size() == 1u);
  BOOST_TEST((a.set.components.front().irreducible == symbolic::Irreducibility::proved));
  BOOST_TEST(a.set.components.front().primes.empty());
  compare_primes_with_singular(a.set.components.front(), a);
}

BOOST_AUTO_TEST_CASE(a_stopped_prime_decomposition_is_not_proved) {
  // With one chart allowed, a family with no one-joint equation keeps its equations and says
  // primality was not proved (sin q1 + sin q2 = 1/2 needs the 4 charts of its two joints).
  manipulators::Chain chain = manipulators::parse_dh(planar2r_yaml, "p.yaml");
  symbolic::TrigRing ring(chain);
  symbolic::SingularSetOptions options;
  options.max_prime_charts = 1;
  const GiNaC::ex f = ring.joint_pair(0)->sin + ring.joint_pair(1)->sin - GiNaC::numeric(1, 2);
  const auto set = symbolic::singular_set({{f, 0}}, ring, options);
  BOOST_REQUIRE(set.components.size() == 1u);
  const auto& c = set.components.front();
  BOOST_TEST((c.irreducible == symbolic::Irreducibility::not_proved));
  BOOST_TEST(c.primes.empty());
  BOOST_TEST(c.irreducible_reason.find("4 half-angle charts, more than the limit of 1") !=
                 std::string::npos,
             c.irreducible_reason);
}

BOOST_AUTO_TEST_CASE(a_family_with_a_fixed_joint_is_split_into_its_slices) {
  // Each iiwa family has an equation in one joint with zeros at multiples of pi/2 only (sin q4,
  // or sin q2 = cos q3 = 0): with one chart allowed it is settled slice by slice (q4 = 0 and
  // q4 = pi, ...), which needs no chart, and its primes are the Singular program's (minAssGTZ in
  // (c, s), no charts).
  Arm a = run(iiwa);
  symbolic::SingularSetOptions options = decomposition_options(*a.chain);
  options.max_prime_charts = 1;
  a.set = symbolic::singular_set(symbolic::minors_jacobian(*a.kin, a.rows), *a.ring, options);
  BOOST_TEST(a.set.components.size() == 4u);
  for (const auto& c : a.set.components) {
    BOOST_TEST_CONTEXT(c.irreducible_reason) {
      BOOST_TEST((c.irreducible != symbolic::Irreducibility::not_proved));
      BOOST_TEST(c.irreducible_reason.find("holds only at") != std::string::npos);
      compare_primes_with_singular(c, a);
    }
  }
  const auto* elbow = find_component(a, {"sin(q4)"});
  BOOST_REQUIRE(elbow != nullptr);
  BOOST_TEST(elbow->primes.size() == 2u);
  BOOST_TEST(find_prime(*elbow, a, {"sin(q4)", "cos(q4) - 1"}));
  BOOST_TEST(find_prime(*elbow, a, {"sin(q4)", "cos(q4) + 1"}));
}

int check_printed_equations(const Arm& a);

BOOST_AUTO_TEST_CASE(youbot_more_rows_than_joints) {
  // 6 x 5: the rank-4 set. The elbow (sin q3 = 0: links 2 and 3 in line) has codimension 1,
  // below the expected (6 - 4)(5 - 4) = 2.
  Arm a = run(youbot);
  BOOST_TEST(a.set.rank == 5);
  BOOST_TEST(a.set.complete);
  const auto* elbow = find_component(a, {"sin(q3)"});
  BOOST_REQUIRE(elbow != nullptr);
  BOOST_TEST(elbow->codimension == 1);
  BOOST_TEST(elbow->rank_on_component == 4);
  BOOST_TEST(elbow->expected_codimension == 2);
  BOOST_TEST(a.set.components.size() >= 2u);
  check_numerically(a);
  check_printed_equations(a);
  BOOST_TEST(check_complete_on_slices(a) > 0);
}

/// The printed equations (shortest_form) define the same sets: each text, parsed back with the
/// ordinary expression parser and evaluated in doubles, is a constant multiple of the family's
/// equation at random joint-space points (the ratio is the same everywhere), and vanishes at
/// random points of the family found by the test's own projection. Returns how many texts came
/// out shorter than the plain compound-angle form.
int check_printed_equations(const Arm& a) {
  GiNaC::symtab table;
  GiNaC::exmap angles;
  for (const manipulators::Joint& j : a.chain->joints)
    table[j.variable] = manipulators::symbol_named(j.variable);
  GiNaC::parser reader(table, true);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> angle(-3.1, 3.1);
  int shorter = 0;
  for (const auto& c : a.set.components) {
    for (const auto& e : c.equations) {
      const GiNaC::ex printed = symbolic::shortest_form(e, *a.ring);
      const std::string text = symbolic::to_text(printed);
      const std::string plain = symbolic::to_text(symbolic::compact_angles(e, *a.ring));
      BOOST_TEST(text.size() <= plain.size(), text << " longer than " << plain);
      shorter += text.size() < plain.size() ? 1 : 0;
      const GiNaC::ex parsed = reader(text);
      const auto at = [&](const std::vector<double>& q) {
        GiNaC::exmap m;
        for (std::size_t j = 0; j < q.size(); ++j) m[table.at(a.chain->joints[j].variable)] = q[j];
        const GiNaC::ex v = GiNaC::evalf(parsed.subs(m));
        BOOST_REQUIRE_MESSAGE(GiNaC::is_a<GiNaC::numeric>(v), text << " evaluates to " << v);
        return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
      };
      const FastPolynomial original(a, e);
      std::optional<double> ratio;
      for (int k = 0; k < 4; ++k) {
        std::vector<double> q(a.chain->size());
        for (auto& x : q) x = angle(rng);
        const double o = original(q);
        if (std::abs(o) < 1e-6) continue;
        const double r = at(q) / o;
        if (!ratio) ratio = r;
        BOOST_TEST(std::abs(r - *ratio) <= 1e-9 * std::abs(*ratio),
                   text << " is not a multiple of " << symbolic::to_text(e));
      }
      BOOST_TEST(ratio.has_value());
      if (c.real != std::optional<bool>(true)) continue;
      const auto q = random_point_on(a, c.equations, rng);
      BOOST_REQUIRE(q.has_value());
      BOOST_TEST(
          std::abs(at(*q)) < 1e-8 * coefficient_scale(a, e) * (ratio ? std::abs(*ratio) : 1.0),
          text << " at a point of its family");
    }
  }
  return shorter;
}

/// Arms with offsets, without published families to compare with: every family is checked
/// numerically (witness rank, random points singular), and singular points found on two-joint
/// slices must lie on families.
void check_offset_arm(Arm a) {
  BOOST_TEST(a.set.rank == 6);
  BOOST_TEST(a.set.complete);
  BOOST_TEST(!a.set.components.empty());
  for (const auto& c : a.set.components) BOOST_TEST(c.codimension <= 2);  // Eagon-Northcott
  check_numerically(a, 1);
  BOOST_TEST(check_complete_on_slices(a, 2) > 0);
  check_printed_equations(a);
}

// Each its own ctest entry (singular_set_panda, singular_set_gen3), so that every entry stays
// short under sanitizers.
BOOST_AUTO_TEST_CASE(panda, *boost::unit_test::disabled()) {
  check_offset_arm(run_chain(manipulators::builtin("panda")));
}
BOOST_AUTO_TEST_CASE(kinova_gen3, *boost::unit_test::disabled()) {
  Arm a = run(gen3());
  // One Gen3 family prints 10 terms in normal form and 8 with sin(q4)^2 for 1 - cos(q4)^2.
  BOOST_TEST(check_printed_equations(a) >= 1);
  // The family sin q6 = 0, F(q2..q5) = 0 has five revolute joints (32 charts, above the limit):
  // split at q6 = 0 and q6 = pi, each slice is proved prime in its 16 charts.
  for (const auto& c : a.set.components)
    BOOST_TEST((c.irreducible != symbolic::Irreducibility::not_proved), c.irreducible_reason);
  int sliced = 0;
  for (const auto& c : a.set.components) {
    if (c.irreducible_reason.find("sin(q6) = 0 holds only at q6 = 0 and q6 = pi") ==
        std::string::npos)
      continue;
    ++sliced;
    BOOST_TEST(c.primes.size() == 2u);
    for (const auto& p : c.primes) BOOST_TEST(p.dimension == c.dimension);
  }
  BOOST_TEST(sliced == 1);
  check_offset_arm(std::move(a));
}

/// Joint value x inside the chain's limits of joint j (revolute: modulo 2 pi), with `slack`.
bool inside_limits(const Arm& a, std::size_t j, double x, double slack = 1e-9) {
  const manipulators::Joint& joint = a.chain->joints[j];
  const double lo = manipulators::to_double(joint.limits.lo, *a.chain),
               hi = manipulators::to_double(joint.limits.hi, *a.chain);
  for (int k = -3; k <= 3; ++k) {
    const double y = x + (joint.type == JointType::revolute ? 2 * M_PI * k : 0.0);
    if (y >= lo - slack && y <= hi + slack) return true;
  }
  return false;
}

/// Every family said to meet the limits has its limits point inside them (read as a number from
/// the report text, in the range itself, not modulo 2 pi), singular there by the test's own
/// numeric Jacobian, and on the family by its equations in doubles.
void check_limits_points(const Arm& a) {
  for (const auto& c : a.set.components) {
    std::string family;
    for (const auto& e : c.equations) family += symbolic::to_text(e) + "; ";
    BOOST_TEST_CONTEXT(a.chain->name << " family " << family << ": " << c.limits_method) {
      BOOST_TEST(!c.limits_method.empty());
      if (c.within_limits != std::optional<bool>(true)) continue;
      BOOST_REQUIRE(c.limits_point.has_value());
      const auto& q = c.limits_point->q;
      for (std::size_t j = 0; j < q.size(); ++j) {
        const manipulators::Joint& joint = a.chain->joints[j];
        BOOST_TEST(q[j] >= manipulators::to_double(joint.limits.lo, *a.chain) - 1e-9);
        BOOST_TEST(q[j] <= manipulators::to_double(joint.limits.hi, *a.chain) + 1e-9);
      }
      BOOST_TEST(relative_sigma_min(numeric_jacobian(a, q)) < 1e-8);
      for (const auto& e : c.equations)
        BOOST_TEST(std::abs(FastPolynomial(a, e / coefficient_scale(a, e))(q)) < 1e-9);
    }
  }
}

// The Panda's published limits: q4 in [-3.0718, -0.0698] stops short of 0 (and of -pi), so the
// families on which q4 = 0 (the stretched offset elbow) miss the limits, provably; the others
// meet them. Oracle for "miss": the test's own numeric projection finds points of those
// families, and their q4 is never inside the range.
BOOST_AUTO_TEST_CASE(panda_joint_limits, *boost::unit_test::disabled()) {
  Arm a = run_chain(manipulators::builtin("panda"), std::nullopt, true);
  BOOST_TEST(a.set.complete);
  int inside = 0, q4_zero = 0;
  std::mt19937_64 rng(5);
  for (const auto& c : a.set.components) {
    const bool elbow = std::any_of(c.equations.begin(), c.equations.end(), [&](const GiNaC::ex& e) {
      return symbolic::to_text(e) == "-cos(q4)+1" || symbolic::to_text(e) == "cos(q4)-1";
    });
    if (c.real == std::optional<bool>(false))
      BOOST_TEST((c.within_limits == std::optional<bool>(false)));
    if (elbow) {
      ++q4_zero;
      BOOST_TEST((c.within_limits == std::optional<bool>(false)), c.limits_method);
      for (int k = 0; k < 3; ++k) {
        const auto q = random_point_on(a, c.equations, rng);
        BOOST_REQUIRE(q.has_value());
        BOOST_TEST(!inside_limits(a, 3, (*q)[3]));
      }
    }
    if (c.within_limits == std::optional<bool>(true)) ++inside;
  }
  BOOST_TEST(q4_zero == 2);
  BOOST_TEST(inside >= 3);
  check_limits_points(a);
}

// The iiwa's published limits (+-170, +-120, +-170, +-120, +-170, +-120, +-175 deg) hold every
// S-R-S family, the stretched elbow q4 = 0 included; with q4 limited to [10, 120] deg the elbow
// (q4 = 0 or pi) is proved to miss them and the others still meet them.
BOOST_AUTO_TEST_CASE(iiwa_joint_limits) {
  const std::string head = R"(name: LBR iiwa 14 R820 with limits
convention: standard
parameters: {d1: 0.36, d3: 0.42, d5: 0.4, d7: 0.126}
joints:
  - {type: R, d: d1, alpha: -pi/2, limits: [-170deg, 170deg]}
  - {type: R, alpha: pi/2, limits: [-120deg, 120deg]}
  - {type: R, d: d3, alpha: pi/2, limits: [-170deg, 170deg]}
)";
  const std::string tail = R"(  - {type: R, d: d5, alpha: -pi/2, limits: [-170deg, 170deg]}
  - {type: R, alpha: pi/2, limits: [-120deg, 120deg]}
  - {type: R, d: d7, limits: [-175deg, 175deg]}
task: spatial
)";
  {
    Arm a = run_chain(
        manipulators::parse_dh(
            head + "  - {type: R, alpha: -pi/2, limits: [-120deg, 120deg]}\n" + tail, "iiwa.yaml"),
        std::nullopt, true);
    BOOST_TEST(a.set.components.size() == 4u);
    for (const auto& c : a.set.components)
      BOOST_TEST((c.within_limits == std::optional<bool>(true)));
    check_limits_points(a);
  }
  {
    Arm a = run_chain(
        manipulators::parse_dh(
            head + "  - {type: R, alpha: -pi/2, limits: [10deg, 120deg]}\n" + tail, "iiwa.yaml"),
        std::nullopt, true);
    const auto* elbow = find_component(a, {"sin(q4)"});
    BOOST_REQUIRE(elbow != nullptr);
    BOOST_TEST((elbow->within_limits == std::optional<bool>(false)), elbow->limits_method);
    for (const auto& c : a.set.components)
      if (&c != elbow) BOOST_TEST((c.within_limits == std::optional<bool>(true)), c.limits_method);
    check_limits_points(a);
  }
}

// Two more S-R-S arms from their published link lengths and joint ranges (tests/cli/arms): the
// KUKA LWR 4 and the Mitsubishi PA-10 7C. Published facts: the same four families as the iiwa
// (stretched elbow sin q4 = 0, codimension 1 where 2 is expected; shoulder sin q2 = cos q3 = 0;
// wrist sin q6 = cos q5 = 0; both alignments sin q2 = sin q6 = 0), rank 5 on each, and every
// family meets the joint ranges (the elbow at q4 = 0, inside +-120 deg and +-137 deg). Checked
// with the test's own numeric Jacobian at the witnesses, at random points of each family and at
// the limits points, and by exact slices.
static void check_srs_arm(const char* file) {
  Arm a = run_chain(
      manipulators::parse_dh(test::read_file(test::source_dir() / "tests/cli/arms" / file), file),
      std::nullopt, true);
  BOOST_TEST_CONTEXT(file) {
    if (a.set.components.size() != 4u) print(a);
    BOOST_TEST(a.set.rank == 6);
    BOOST_TEST(a.set.complete);
    BOOST_TEST(a.set.components.size() == 4u);
    const auto* elbow = find_component(a, {"sin(q4)"});
    BOOST_REQUIRE(elbow != nullptr);
    BOOST_TEST(elbow->codimension == 1);
    BOOST_TEST(elbow->expected_codimension == 2);
    for (const auto& pair : std::vector<std::vector<std::string>>{
             {"sin(q2)", "cos(q3)"}, {"sin(q6)", "cos(q5)"}, {"sin(q2)", "sin(q6)"}}) {
      const auto* c = find_component(a, pair);
      BOOST_REQUIRE_MESSAGE(c != nullptr, pair[0] << " = " << pair[1] << " = 0");
      BOOST_TEST(c->codimension == 2);
      BOOST_TEST(c->expected_codimension == 2);
    }
    for (const auto& c : a.set.components) {
      BOOST_TEST(c.rank_on_component == 5);
      BOOST_TEST(c.witness_exact);
      BOOST_TEST((c.within_limits == std::optional<bool>(true)), c.limits_method);
    }
    // The stretched elbow inside the limits: rank 5 at q4 = 0 with the other joints generic,
    // rank 4 at q2 = q4 = q6 = 0 (the test's own Jacobian).
    BOOST_TEST(numeric_rank(numeric_jacobian(a, {0.3, 0.5, -0.7, 0, 1.1, -0.4, 0.2})) == 5);
    BOOST_TEST(numeric_rank(numeric_jacobian(a, {0.3, 0, -0.7, 0, 1.1, 0, 0.2})) == 4);
    check_numerically(a);
    check_limits_points(a);
    BOOST_TEST(check_complete_on_slices(a) > 0);
    BOOST_TEST(a.seconds < 10.0);  // about 0.1 s on one core; loose for sanitizer runs
  }
}

// Each its own ctest entry (singular_set_lwr4, singular_set_pa10).
BOOST_AUTO_TEST_CASE(kuka_lwr4, *boost::unit_test::disabled()) { check_srs_arm("kuka-lwr4.yaml"); }
BOOST_AUTO_TEST_CASE(pa10_7c, *boost::unit_test::disabled()) { check_srs_arm("pa10-7c.yaml"); }

// The exact search for a point inside the joint limits runs under the stage's coefficient limit
// too. Reached there, it used to end singular_set() with WorkLimitError, so the pipeline dropped
// the whole singular set and exited 3 (Baxter's arm with --task position: five families found,
// the limit reached in the limits search of the second). Now the family's within_limits stays
// null, saying why, and the families and their witnesses are kept. Oracle: a scan of limits
// below the whole stage's needs, on the iiwa with q4 limited to [10, 120] deg (its elbow's
// witness q4 = pi lies outside, so the exact search runs): no limit may throw, and just above the
// decomposition's needs the limits search must stop with the decomposition complete.
BOOST_AUTO_TEST_CASE(a_work_limit_in_the_joint_limits_search_leaves_the_family_undecided,
                     *boost::unit_test::disabled()) {
  const manipulators::Chain chain = manipulators::parse_dh(R"(name: iiwa, q4 in [10, 120] deg
convention: standard
parameters: {d1: 0.36, d3: 0.4213579, d5: 0.3987651, d7: 0.126}
joints:
  - {type: R, d: d1, alpha: -pi/2, limits: [-170deg, 170deg]}
  - {type: R, alpha: pi/2, limits: [-120deg, 120deg]}
  - {type: R, d: d3, alpha: pi/2, limits: [-170deg, 170deg]}
  - {type: R, alpha: -pi/2, limits: [10deg, 120deg]}
  - {type: R, d: d5, alpha: -pi/2, limits: [-170deg, 170deg]}
  - {type: R, alpha: pi/2, limits: [-120deg, 120deg]}
  - {type: R, d: d7, limits: [-175deg, 175deg]}
task: spatial
)",
                                                           "iiwa.yaml");
  symbolic::TrigRing ring(chain);
  symbolic::Kinematics kin(chain, ring);
  const auto rows = symbolic::resolve_task(chain, symbolic::geometric_jacobian(kin, 0));
  const auto J = symbolic::minors_jacobian(kin, rows);
  symbolic::SingularSetOptions options = decomposition_options(chain);
  for (const manipulators::Joint& j : chain.joints)
    options.limits.emplace_back(manipulators::to_double(j.limits.lo, chain),
                                manipulators::to_double(j.limits.hi, chain));
  const auto whole = symbolic::singular_set(J, ring, options);
  BOOST_TEST_REQUIRE(whole.complete);
  const auto* elbow = &whole.components.front();
  BOOST_TEST((elbow->within_limits == std::optional<bool>(false)), elbow->limits_method);
  // Bisection for the least limit with a complete decomposition: just above it, the limits
  // search (which comes next) has almost nothing left. About 107 kB of the stage's 310 kB here.
  int stopped_in_limits = 0;
  double incomplete = 0, complete = static_cast<double>(whole.coefficient_bytes);
  for (int k = 0; k < 14 && stopped_in_limits == 0; ++k) {
    const double mid = 0.5 * (incomplete + complete);
    symbolic::SingularSetOptions o = options;
    o.max_coefficient_bytes = static_cast<std::uint64_t>(mid);
    symbolic::SingularSet set;
    BOOST_CHECK_NO_THROW(set = symbolic::singular_set(J, ring, o));
    (set.complete ? complete : incomplete) = mid;
    for (const auto& c : set.components) {
      if (c.limits_method.rfind("not decided: ", 0) != 0) continue;
      BOOST_TEST(!c.within_limits.has_value());
      BOOST_TEST(!c.limits_point.has_value());
      BOOST_TEST(c.limits_method.find("work limit") != std::string::npos, c.limits_method);
      if (!set.complete) continue;
      ++stopped_in_limits;
      BOOST_TEST(c.witness.has_value());  // the family itself is kept, checked
      BOOST_TEST(c.rank_on_component == 5);
    }
  }
  BOOST_TEST(stopped_in_limits > 0);
}

BOOST_AUTO_TEST_CASE(scara_spatial_task) {
  // 6 x 4 with all axes vertical: wx, wy rows vanish; rank 4 generically, 3 at sin q2 = 0.
  Arm a = run_chain(manipulators::builtin("scara-rrpr"),
                    std::vector<TaskRow>(all_task_rows.begin(), all_task_rows.end()));
  BOOST_TEST(a.set.rank == 4);
  BOOST_REQUIRE(a.set.components.size() == 1u);
  const auto* c = find_component(a, {"sin(q2)"});
  BOOST_REQUIRE(c != nullptr);
  BOOST_TEST(c->rank_on_component == 3);
  BOOST_TEST(c->expected_codimension == 3);
  BOOST_TEST(c->witness_exact);
}

BOOST_AUTO_TEST_CASE(degenerate_task) {
  // A planar arm asked for vz and wx: J is zero, every minor vanishes, the whole joint space is
  // singular with rank 0 (checked at an exact witness).
  manipulators::Chain chain = manipulators::parse_dh(planar3r, "p.yaml");
  chain.task = std::vector<TaskRow>{TaskRow::vz, TaskRow::wx};
  Arm a = run_chain(std::move(chain));
  BOOST_TEST(a.set.degenerate);
  BOOST_REQUIRE(a.set.components.size() == 1u);
  BOOST_TEST(a.set.components.front().dimension == 3);
  BOOST_TEST(a.set.components.front().rank_on_component == 0);
  BOOST_TEST(a.set.components.front().witness_exact);
}

BOOST_AUTO_TEST_CASE(budget_gives_incomplete) {
  // A budget of a few Groebner bases stops the decomposition: complete = false, said in method.
  manipulators::Chain chain = manipulators::parse_dh(iiwa, "iiwa.yaml");
  symbolic::TrigRing ring(chain);
  symbolic::Kinematics kin(chain, ring);
  const auto rows = symbolic::resolve_task(chain, symbolic::geometric_jacobian(kin, 0));
  symbolic::SingularSetOptions options;
  options.values = chain.parameter_values();
  options.max_groebner_bases = 5;
  const auto set = symbolic::singular_set(symbolic::minors_jacobian(kin, rows), ring, options);
  BOOST_TEST(!set.complete);
  BOOST_TEST(set.method.find("budget") != std::string::npos);
  BOOST_TEST(set.groebner_bases <= 5);
}

BOOST_AUTO_TEST_CASE(minors_above_the_term_bound_are_not_decomposed) {
  // The iiwa's seven minors have 16 terms in all: with a bound of 15 the decomposition is not
  // attempted (incomplete, said with the count; only the common factors' families, which need no
  // decomposition); with 16 it is, and complete.
  const manipulators::Chain chain = manipulators::parse_dh(iiwa, "iiwa.yaml");
  symbolic::TrigRing ring(chain);
  symbolic::Kinematics kin(chain, ring);
  const auto rows = symbolic::resolve_task(chain, symbolic::geometric_jacobian(kin, 0));
  symbolic::SingularSetOptions options = decomposition_options(chain);
  options.max_decomposition_terms = 15;
  const auto skipped = symbolic::singular_set(symbolic::minors_jacobian(kin, rows), ring, options);
  BOOST_TEST(!skipped.complete);
  BOOST_TEST(skipped.method.find("not decomposed: the minors have 16 terms in all, more than the "
                                 "15 up to which") != std::string::npos,
             skipped.method);
  for (const auto& c : skipped.components) BOOST_TEST(c.codimension_one);
  options.max_decomposition_terms = 16;
  const auto whole = symbolic::singular_set(symbolic::minors_jacobian(kin, rows), ring, options);
  BOOST_TEST(whole.complete);
  BOOST_TEST(!whole.components.empty());
  BOOST_TEST(whole.method.find("not decomposed") == std::string::npos);
  BOOST_TEST(skipped.groebner_bases < whole.groebner_bases);
  const auto codimension_one = std::count_if(whole.components.begin(), whole.components.end(),
                                             [](const auto& c) { return c.codimension_one; });
  BOOST_TEST(skipped.components.size() == static_cast<std::size_t>(codimension_one));
  BOOST_TEST(whole.components.size() > skipped.components.size());
}

BOOST_AUTO_TEST_CASE(deadline_is_a_limit_error) {
  manipulators::Chain chain = manipulators::parse_dh(iiwa, "iiwa.yaml");
  symbolic::TrigRing ring(chain);
  symbolic::Kinematics kin(chain, ring);
  const auto rows = symbolic::resolve_task(chain, symbolic::geometric_jacobian(kin, 0));
  symbolic::SingularSetOptions options;
  options.values = chain.parameter_values();
  options.deadline = std::chrono::steady_clock::now();
  BOOST_CHECK_THROW(symbolic::singular_set(symbolic::minors_jacobian(kin, rows), ring, options),
                    LimitError);
}

BOOST_AUTO_TEST_CASE(free_parameter_is_refused) {
  manipulators::Chain chain = manipulators::parse_dh(planar3r, "p.yaml");
  symbolic::TrigRing ring(chain);
  symbolic::Kinematics kin(chain, ring);
  const auto rows = symbolic::resolve_task(chain, symbolic::geometric_jacobian(kin, 0));
  BOOST_CHECK_THROW(symbolic::singular_set(symbolic::minors_jacobian(kin, rows), ring),
                    std::invalid_argument);
}

// Seven-joint arms with offsets (seconds each): run with --run_test=explore to print them.
BOOST_AUTO_TEST_CASE(explore, *boost::unit_test::disabled()) {
  print(run(planar3r));
  print(run(iiwa));
  print(run(youbot));
  print(run_chain(manipulators::builtin("scara-rrpr"),
                  std::vector<TaskRow>(all_task_rows.begin(), all_task_rows.end())));
  print(run(gen3()));
  print(run_chain(manipulators::builtin("panda")));
}

BOOST_AUTO_TEST_CASE(a_coefficient_work_limit_ends_the_decomposition_honestly_and_reproducibly) {
  // The iiwa needs about 0.1 MB of coefficients; with 20 kB allowed the decomposition must stop,
  // say so, keep only checked families, and stop at the same point in a second run (the limit
  // counts bytes, never time).
  const manipulators::Chain chain = manipulators::parse_dh(iiwa, "iiwa.yaml");
  symbolic::TrigRing ring(chain);
  symbolic::Kinematics kin(chain, ring);
  const auto rows = symbolic::resolve_task(chain, symbolic::geometric_jacobian(kin, 0));
  symbolic::SingularSetOptions options;
  options.values = chain.parameter_values();
  options.max_coefficient_bytes = 20'000;
  const auto first = symbolic::singular_set(symbolic::minors_jacobian(kin, rows), ring, options);
  const auto second = symbolic::singular_set(symbolic::minors_jacobian(kin, rows), ring, options);
  BOOST_TEST(!first.complete);
  BOOST_TEST(first.method.find("work limit of 0 MB of Groebner-basis coefficients was reached") !=
                 std::string::npos,
             first.method);
  BOOST_TEST(first.method == second.method);
  BOOST_TEST(first.components.size() == second.components.size());
  // The counts themselves differ by a few hundred bytes within one process (the first run also
  // fills libSingular's and GiNaC's caches); a fresh process counts the same as the last.
  BOOST_TEST(std::abs(static_cast<double>(first.coefficient_bytes) -
                      static_cast<double>(second.coefficient_bytes)) <
             0.05 * static_cast<double>(first.coefficient_bytes));
  BOOST_TEST(first.coefficient_bytes > options.max_coefficient_bytes);
  for (const auto& c : first.components)
    if (c.witness) BOOST_TEST(c.rank_on_component < 6);  // what is listed is real and checked
  // With the default limit the same arm is complete.
  options.max_coefficient_bytes = symbolic::SingularSetOptions{}.max_coefficient_bytes;
  BOOST_TEST(symbolic::singular_set(symbolic::minors_jacobian(kin, rows), ring, options).complete);
}
