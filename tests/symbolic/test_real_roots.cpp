// Tests of symbolic/real_roots.hpp: counts against polynomials with known roots, isolation
// intervals checked by exact sign changes, FLINT's Sturm count against our own bisection on
// seeded random polynomials, decimal output.
#define BOOST_TEST_MODULE real_roots
#include <boost/test/unit_test.hpp>
#include <random>

#include "singscope/symbolic/real_roots.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using namespace singscope::symbolic;

const GiNaC::symbol x("x");

int sign_at(const ex& p, const numeric& a) {
  const ex v = p.subs(x == a);
  return GiNaC::ex_to<numeric>(v).csgn();
}

/// Every interval isolates a root: exact roots vanish, others change sign, and they are ordered.
void check_isolation(const ex& p, const std::vector<RealRoot>& roots) {
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const auto& r = roots[i];
    if (r.exact()) {
      BOOST_TEST(sign_at(p, r.lower) == 0);
    } else {
      BOOST_TEST(r.lower < r.upper);
    }
    if (i > 0) {
      // Neighbouring intervals may share an endpoint, which is then not a root.
      BOOST_TEST(roots[i - 1].upper <= r.lower);
      if (roots[i - 1].upper == r.lower) BOOST_TEST(!r.exact());
      if (roots[i - 1].upper == r.lower && !roots[i - 1].exact())
        BOOST_TEST(sign_at(p, r.lower) != 0);
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(no_real_roots_is_certified) {
  BOOST_TEST(count_real_roots(x * x + 1, x) == 0);
  BOOST_TEST(count_real_roots(9 * x * x + 7, x) == 0);  // orthogonal 3R remainder (published.md)
  BOOST_TEST(isolate_real_roots(9 * x * x + 7, x).empty());
  BOOST_TEST(count_real_roots(ex(5), x) == 0);
}

BOOST_AUTO_TEST_CASE(rational_and_irrational_roots) {
  const ex p = (x - 1) * (x - 2) * (x + 3) * (x * x - 2);
  BOOST_TEST(count_real_roots(p, x) == 5);
  const auto rational = rational_roots(p, x);
  BOOST_REQUIRE(rational.size() == 3);
  BOOST_TEST(rational[0] == -3);
  BOOST_TEST(rational[1] == 1);
  BOOST_TEST(rational[2] == 2);
  const auto roots = isolate_real_roots(p, x);
  BOOST_REQUIRE(roots.size() == 5);
  check_isolation(p, roots);
  // sqrt(2) is the fourth root; refine it to 1e-40 and compare.
  const auto r = refine_real_root(p, x, roots[3], numeric(1, 10).power(40));
  BOOST_TEST(r.upper - r.lower <= numeric(1, 10).power(40));
  BOOST_TEST(to_decimal(r.lower, 30) == "1.41421356237309504880168872421");
  BOOST_TEST(rational_roots(GiNaC::numeric(1, 2) * x - GiNaC::numeric(1, 3), x).front() ==
             numeric(2, 3));
}

BOOST_AUTO_TEST_CASE(refinement_of_negative_roots_and_roots_on_a_midpoint) {
  // -sqrt(3) with its big negative bisection ends, to 1e-45: the bracket holds the root (its ends'
  // squares straddle 3) and is as narrow as asked.
  const ex p = x * x - 3;
  const auto roots = isolate_real_roots(p, x);
  BOOST_REQUIRE(roots.size() == 2u);
  const numeric width = numeric(1, 10).power(45);
  const auto r = refine_real_root(p, x, roots[0], width);
  BOOST_TEST(r.upper - r.lower <= width);
  BOOST_TEST(r.lower < r.upper);
  BOOST_TEST(r.lower * r.lower > 3);
  BOOST_TEST(r.upper * r.upper < 3);
  BOOST_TEST(to_decimal(r.upper, 30) == "-1.73205080756887729352744634151");
  // A root that a bisection step lands on exactly: 3/8 in (0, 1), reached at the third midpoint;
  // the result is that exact root, not a bracket around it.
  const ex q = (8 * x - 3) * (x - 5);
  const auto exact = refine_real_root(q, x, RealRoot{0, 1}, width);
  BOOST_TEST(exact.exact());
  BOOST_TEST(exact.lower == numeric(3, 8));
}

BOOST_AUTO_TEST_CASE(refinement_gives_the_bisection_brackets) {
  // The refinement must return the very bracket plain bisection in Q reaches (reports print
  // witnesses from it): computed here with GiNaC's rationals, for dyadic ends (the integer path)
  // and for ends 1/3 and 7/3 (the rational one).
  const ex p = x * x * x - 2 * x - 5;  // one real root, 2.0945514815...
  const numeric width = numeric(1, 10).power(25);
  for (const RealRoot& start : {RealRoot{2, 3}, RealRoot{numeric(1, 3), numeric(7, 3)}}) {
    numeric lower = start.lower, upper = start.upper;
    const bool lower_negative = GiNaC::ex_to<numeric>(p.subs(x == lower)).is_negative();
    while (upper - lower > width) {
      const numeric m = (lower + upper) / 2;
      (GiNaC::ex_to<numeric>(p.subs(x == m)).is_negative() == lower_negative ? lower : upper) = m;
    }
    const RealRoot r = refine_real_root(p, x, start, width);
    BOOST_TEST(r.lower == lower);
    BOOST_TEST(r.upper == upper);
    BOOST_TEST(to_decimal(r.lower, 20) == "2.0945514815423265915");
  }
}

BOOST_AUTO_TEST_CASE(repeated_roots_count_once) {
  const ex p = GiNaC::pow(x - 1, 3) * (x * x - 2) * GiNaC::pow(x + numeric(1, 2), 2);
  BOOST_TEST(count_real_roots(p, x) == 4);
  const auto roots = isolate_real_roots(p, x);
  BOOST_TEST(roots.size() == 4u);
  check_isolation(p, roots);
}

BOOST_AUTO_TEST_CASE(clustered_integer_roots) {
  ex p = 1;
  for (int k = 1; k <= 12; ++k) p *= x - k;
  p = p.expand() + numeric(1, 1000000);  // perturbed Wilkinson-type polynomial
  const long count = count_real_roots(p, x);
  const auto roots = isolate_real_roots(p, x);
  BOOST_TEST(static_cast<long>(roots.size()) == count);
  check_isolation(p, roots);
  BOOST_TEST(count == 12);
}

BOOST_AUTO_TEST_CASE(flint_sturm_count_agrees_with_bisection_on_random_polynomials) {
  std::mt19937 random(20240501);
  std::uniform_int_distribution<int> coefficient(-20, 20), degree(1, 9);
  for (int trial = 0; trial < 200; ++trial) {
    ex p = 0;
    const int n = degree(random);
    for (int k = 0; k <= n; ++k) p += coefficient(random) * GiNaC::pow(x, k);
    if (p.expand().is_zero() || p.expand().degree(x) == 0) continue;
    const auto roots = isolate_real_roots(p, x);
    BOOST_TEST_INFO("seed 20240501 trial " << trial << ": p = " << p);
    BOOST_TEST(static_cast<long>(roots.size()) == count_real_roots(p, x));
    check_isolation(p, roots);
    for (const auto& r : roots) {
      if (!r.exact()) BOOST_TEST(sign_at(p, r.lower) * sign_at(p, r.upper) <= 0);
    }
  }
}

BOOST_AUTO_TEST_CASE(decimals) {
  BOOST_TEST(to_decimal(numeric(1, 3), 15) == "0.333333333333333");
  BOOST_TEST(to_decimal(numeric(-2, 3), 15) == "-0.666666666666667");
  BOOST_TEST(to_decimal(numeric(12345, 1000), 15) == "12.345");
  BOOST_TEST(to_decimal(numeric(1, 80000), 3) == "0.0000125");
  BOOST_TEST(to_decimal(numeric(7), 15) == "7");
  BOOST_TEST(to_decimal(numeric(99999, 100000), 3) == "1");
}

BOOST_AUTO_TEST_CASE(rejects_non_univariate_input) {
  const GiNaC::symbol y("y");
  BOOST_CHECK_THROW(count_real_roots(x * y, x), std::invalid_argument);
  BOOST_CHECK_THROW(count_real_roots(ex(0), x), std::invalid_argument);
  BOOST_CHECK_THROW(count_real_roots(GiNaC::sqrt(ex(2)) * x, x), std::invalid_argument);
}
