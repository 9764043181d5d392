// Tests of symbolic/ideal.hpp: every reduced basis is compared with the one the `Singular` program
// computes from the same generators (an independent oracle: separate process, interpreter
// front end), plus dimension, elimination, exact coefficients, the deadline and concurrent calls.
#define BOOST_TEST_MODULE ideal
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "singscope/manipulators/symbols.hpp"
#include "singscope/symbolic/ideal.hpp"
#include "singscope/vocabulary/errors.hpp"
#include "tests/support/singular_oracle.hpp"

namespace {

using GiNaC::ex;
using GiNaC::symbol;
using singscope::manipulators::symbol_named;
using namespace singscope::symbolic;

std::string numbered(char prefix, std::size_t i) {
  std::string name = std::to_string(i);
  name.insert(name.begin(), prefix);
  return name;
}

using singscope::testing::run_singular;

/// The reduced basis the Singular program computes; `order` is Singular's ordering text.
std::vector<ex> oracle_basis(const std::vector<ex>& generators,
                             const std::vector<symbol>& variables, const std::string& order) {
  GiNaC::symtab table;
  std::ostringstream script;
  script << "ring r = 0, (";
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const std::string name = numbered('v', i + 1);
    table[name] = variables[i];
    script << (i ? "," : "") << name;
  }
  script << "), " << order << ";\noption(redSB); option(redTail); short = 0;\nideal I = ";
  GiNaC::exmap rename;
  for (std::size_t i = 0; i < variables.size(); ++i)
    rename[variables[i]] = symbol(numbered('v', i + 1));
  for (std::size_t i = 0; i < generators.size(); ++i) {
    script << (i ? ", " : "") << generators[i].expand().subs(rename);
  }
  script
      << ";\nideal G = std(I);\nint i;\nfor (i = 1; i <= size(G); i++) { print(string(G[i])); }\n"
         "print(\"end\");\nquit;\n";
  const std::string output = run_singular(script.str());
  GiNaC::parser reader(table);
  std::vector<ex> basis;
  std::istringstream lines(output);
  std::string line;
  bool ended = false;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    if (line == "end") {
      ended = true;
      break;
    }
    basis.push_back(reader(line));
  }
  BOOST_REQUIRE_MESSAGE(ended, "Singular oracle failed:\n" << script.str() << "\n" << output);
  return basis;
}

/// Same polynomials up to nonzero rational factors, in any order.
bool same_up_to_scalars(const std::vector<ex>& a, const std::vector<ex>& b) {
  if (a.size() != b.size()) return false;
  std::vector<bool> used(b.size(), false);
  for (const auto& p : a) {
    bool found = false;
    for (std::size_t j = 0; j < b.size() && !found; ++j) {
      if (used[j]) continue;
      const ex ratio = GiNaC::normal(p / b[j]);
      if (GiNaC::is_a<GiNaC::numeric>(ratio) && !ratio.is_zero()) used[j] = found = true;
    }
    if (!found) return false;
  }
  return true;
}

void check_against_oracle(const std::vector<ex>& generators, const std::vector<symbol>& variables) {
  const auto mine = groebner_basis(generators, variables);
  const auto theirs = oracle_basis(generators, variables, "dp");
  BOOST_TEST_INFO("basis: " << GiNaC::lst(mine.begin(), mine.end()));
  BOOST_TEST_INFO("oracle: " << GiNaC::lst(theirs.begin(), theirs.end()));
  BOOST_TEST(same_up_to_scalars(mine, theirs));
}

const symbol& c(int i) { return symbol_named("cos(q" + std::to_string(i) + ")"); }
const symbol& s(int i) { return symbol_named("sin(q" + std::to_string(i) + ")"); }
ex circle(int i) { return c(i) * c(i) + s(i) * s(i) - 1; }

}  // namespace

BOOST_AUTO_TEST_CASE(circle_and_line_matches_oracle) {
  const symbol x("x"), y("y");
  check_against_oracle({x * x + y * y - 1, x - y}, {x, y});
}

BOOST_AUTO_TEST_CASE(cyclic3_matches_oracle_and_is_zero_dimensional) {
  const symbol x("x"), y("y"), z("z");
  const std::vector<ex> cyclic{x + y + z, x * y + y * z + z * x, x * y * z - 1};
  check_against_oracle(cyclic, {x, y, z});
  BOOST_TEST(dimension(cyclic, {x, y, z}) == 0);
}

BOOST_AUTO_TEST_CASE(elbow_pai_system_matches_oracle) {
  // Elbow RRR with a2 = 2, a3 = 1: D = -2 s3 (2 c2 + c2 c3 - s2 s3), and its q2, q3 derivatives.
  const ex d = -2 * s(3) * (2 * c(2) + c(2) * c(3) - s(2) * s(3));
  const ex d2 = -2 * s(3) * (-2 * s(2) - s(2) * c(3) - c(2) * s(3));
  const ex d3 =
      -2 * c(3) * (2 * c(2) + c(2) * c(3) - s(2) * s(3)) - 2 * s(3) * (-c(2) * s(3) - s(2) * c(3));
  const std::vector<ex> system{d, d2, d3, circle(2), circle(3)};
  const std::vector<symbol> vars{c(2), s(2), c(3), s(3)};
  check_against_oracle(system, vars);
  const auto summary = summarize_ideal(system, vars);
  BOOST_TEST(summary.dimension == 0);
  // The basis contains c2 (Notes: real points q2 = ±pi/2, q3 ∈ {0, pi}).
  bool has_c2 = false;
  for (const auto& b : summary.basis) has_c2 = has_c2 || b.is_equal(c(2));
  BOOST_TEST(has_c2);
}

BOOST_AUTO_TEST_CASE(rational_coefficients_are_exact) {
  const symbol x("x"), y("y");
  const auto basis = groebner_basis(
      {GiNaC::numeric(1, 2) * x - GiNaC::numeric(1, 3), y * y - GiNaC::numeric(4, 9)}, {x, y});
  BOOST_REQUIRE(basis.size() == 2);
  BOOST_TEST(same_up_to_scalars(basis, {3 * x - 2, 9 * y * y - 4}));
  // Large coefficients survive the GMP round trip.
  const GiNaC::numeric big("123456789012345678901234567890/7");
  const auto b2 = groebner_basis({x - big}, {x});
  BOOST_REQUIRE(b2.size() == 1);
  BOOST_TEST(same_up_to_scalars(b2, {x - big}));
  BOOST_TEST(b2.front().coeff(x, 1).info(GiNaC::info_flags::posint));
  BOOST_TEST(b2.front().coeff(x, 0).info(GiNaC::info_flags::integer));
}

BOOST_AUTO_TEST_CASE(unit_and_zero_ideals) {
  const symbol x("x"), y("y");
  BOOST_TEST(is_unit_ideal({x, x - 1}, {x, y}));
  BOOST_TEST(!is_unit_ideal({x * y}, {x, y}));
  BOOST_TEST(dimension({x, x - 1}, {x, y}) == -1);
  BOOST_TEST(dimension({}, {x, y}) == 2);
  BOOST_TEST(dimension({x * x + y * y - 1}, {x, y}) == 1);
  BOOST_TEST(groebner_basis({0}, {x}).empty());
}

BOOST_AUTO_TEST_CASE(elimination_matches_oracle_block_order) {
  // Pai & Leu's SCARA-type RRP, a1 cos(alpha2) assumed nonzero: D/(a1 ca2) = a2 s2 - sa2 d3 c2.
  const symbol& a2 = symbol_named("a2");
  const symbol& ca = symbol_named("cos(alpha2)");
  const symbol& sa = symbol_named("sin(alpha2)");
  const symbol& d3 = symbol_named("q3");
  const ex d = a2 * s(2) - sa * d3 * c(2);
  const std::vector<ex> system{d, a2 * c(2) + sa * d3 * s(2), -sa * c(2), circle(2),
                               ca * ca + sa * sa - 1};
  const std::vector<symbol> joints{c(2), s(2), d3};
  const std::vector<symbol> params{a2, ca, sa};
  const auto elimination = eliminate(system, joints, params);
  BOOST_TEST(same_up_to_scalars(elimination, {a2, ca * ca + sa * sa - 1}));

  std::vector<symbol> all = joints;
  all.insert(all.end(), params.begin(), params.end());
  const auto mine = groebner_basis(system, all, MonomialOrder::elimination, joints.size());
  const auto theirs = oracle_basis(system, all, "(dp(3),dp(3),C)");
  BOOST_TEST(same_up_to_scalars(mine, theirs));
}

BOOST_AUTO_TEST_CASE(lex_matches_oracle) {
  const symbol x("x"), y("y"), z("z");
  const std::vector<ex> system{x * x + y * y + z * z - 1, x - y * z, y * y - 2 * z + 1};
  const auto mine = groebner_basis(system, {x, y, z}, MonomialOrder::lex);
  BOOST_TEST(same_up_to_scalars(mine, oracle_basis(system, {x, y, z}, "lp")));
}

BOOST_AUTO_TEST_CASE(rejects_foreign_symbols_and_non_polynomials) {
  const symbol x("x"), y("y");
  BOOST_CHECK_THROW(groebner_basis({x + y}, {x}), std::invalid_argument);
  BOOST_CHECK_THROW(groebner_basis({GiNaC::sqrt(ex(2)) * x}, {x}), std::invalid_argument);
  BOOST_CHECK_THROW(groebner_basis({GiNaC::pow(x, -1)}, {x}), std::invalid_argument);
  BOOST_CHECK_THROW(groebner_basis({x}, {x, y}, MonomialOrder::elimination, 0),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(deadline_interrupts_a_long_computation) {
  // Cyclic-7 takes seconds over Q; a 100 ms deadline must stop it soon after.
  std::vector<symbol> x;
  for (int i = 0; i < 7; ++i) x.emplace_back(numbered('x', static_cast<std::size_t>(i)));
  std::vector<ex> cyclic;
  for (int k = 1; k < 7; ++k) {
    ex sum = 0;
    for (int i = 0; i < 7; ++i) {
      ex term = 1;
      for (int j = 0; j < k; ++j) term *= x[static_cast<std::size_t>((i + j) % 7)];
      sum += term;
    }
    cyclic.push_back(sum);
  }
  ex product = 1;
  for (const auto& v : x) product *= v;
  cyclic.push_back(product - 1);
  const auto start = std::chrono::steady_clock::now();
  BOOST_CHECK_THROW(groebner_basis(cyclic, x, MonomialOrder::degrevlex, 0,
                                   start + std::chrono::milliseconds(100)),
                    singscope::LimitError);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  BOOST_TEST(std::chrono::duration_cast<std::chrono::milliseconds>(elapsed).count() < 2000);
  // The engine is usable afterwards.
  const symbol a("a");
  BOOST_TEST(is_unit_ideal({a, a + 1}, {a}));
}

BOOST_AUTO_TEST_CASE(factorising_bases_cover_the_zero_set_and_nothing_more) {
  // Singular's factorising algorithm on ideals whose components are known by hand:
  // <x y, x z> = V(x) ∪ V(y, z); <(x - 1)(y - 2), (x - 1)(z + y), y^2 - 4> =
  // V(x - 1, y - 2) ∪ V(x - 1, y + 2) ∪ V(y - 2, z + 2). Every piece holds the ideal (each
  // generator reduces to 0), and the pieces' radicals are exactly those primes, each with its own
  // reduced basis compared with the Singular program's. The unit ideal has no piece.
  const symbol x("x"), y("y"), z("z");
  const std::vector<symbol> v{x, y, z};
  struct Case {
    std::vector<ex> generators;
    std::vector<std::vector<ex>> primes;
  };
  const std::vector<Case> cases{
      {{x * y, x * z}, {{x}, {y, z}}},
      {{(x - 1) * (y - 2), (x - 1) * (z + y), y * y - 4},
       {{x - 1, y - 2}, {x - 1, y + 2}, {y - 2, z + 2}}},
  };
  for (const Case& k : cases) {
    const auto pieces = factorising_bases(k.generators, v);
    BOOST_TEST_INFO("generators: " << GiNaC::lst(k.generators.begin(), k.generators.end()));
    BOOST_TEST(pieces.size() >= k.primes.size());
    std::vector<bool> met(k.primes.size(), false);
    for (const auto& piece : pieces) {
      for (const ex& g : k.generators) {
        std::vector<ex> with = piece;
        with.push_back(g);
        BOOST_TEST(same_up_to_scalars(groebner_basis(with, v), groebner_basis(piece, v)));
      }
      bool is_a_prime = false;
      for (std::size_t i = 0; i < k.primes.size(); ++i) {
        bool same = true;
        for (const ex& p : k.primes[i]) same = same && in_radical(p, piece, v);
        for (const ex& q : piece) same = same && in_radical(q, k.primes[i], v);
        if (same) {
          met[i] = true;
          is_a_prime = true;
          BOOST_TEST(same_up_to_scalars(groebner_basis(k.primes[i], v),
                                        oracle_basis(k.primes[i], v, "dp")));
        }
      }
      BOOST_TEST(is_a_prime);
    }
    for (bool m : met) BOOST_TEST(m);
  }
  BOOST_TEST(factorising_bases({x * y - 1, x}, v).empty());
}
