// Agreement both ways for PUMA 560 with its published factors (hand-written here as
// NumericTrigPolynomial), and deliberately wrong factor lists that must be caught.
#define BOOST_TEST_MODULE numeric_agreement
#include <Eigen/SVD>
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "singscope/numeric/agreement.hpp"
#include "singscope/numeric/trig_polynomial_eval.hpp"
#include "tests/numeric/arms.hpp"

namespace sn = singscope::numeric;
using singscope::NumericTrigPolynomial;
using singscope::NumericTrigTerm;

namespace {

/// One term: coefficient times cos/sin powers, given as {joint (0-based), 'c' or 's', power}.
struct Power {
  int joint;
  char kind;
  int power;
};
NumericTrigTerm term(int joints, double coefficient, std::initializer_list<Power> powers) {
  NumericTrigTerm t;
  t.coefficient = coefficient;
  t.cos_power.assign(joints, 0);
  t.sin_power.assign(joints, 0);
  t.plain_power.assign(joints, 0);
  for (const Power& p : powers) {
    auto& v = p.kind == 'c' ? t.cos_power : p.kind == 's' ? t.sin_power : t.plain_power;
    v[p.joint] = static_cast<std::uint8_t>(p.power);
  }
  return t;
}

constexpr double a2 = 0.4318, a3 = 0.0203, d4 = 0.4318;

/// sin(q5)
NumericTrigPolynomial wrist() { return {6, {term(6, 1, {{4, 's', 1}})}}; }
/// a3 sin(q3) + d4 cos(q3)
NumericTrigPolynomial elbow() {
  return {6, {term(6, a3, {{2, 's', 1}}), term(6, d4, {{2, 'c', 1}})}};
}
/// a2 c2 + a3 c23 - d4 s23, with c23 = c2 c3 - s2 s3, s23 = s2 c3 + c2 s3
NumericTrigPolynomial shoulder() {
  return {6,
          {term(6, a2, {{1, 'c', 1}}), term(6, a3, {{1, 'c', 1}, {2, 'c', 1}}),
           term(6, -a3, {{1, 's', 1}, {2, 's', 1}}), term(6, -d4, {{1, 's', 1}, {2, 'c', 1}}),
           term(6, -d4, {{1, 'c', 1}, {2, 's', 1}})}};
}

sn::SamplingResult puma_samples() {
  sn::SamplingOptions o;
  o.samples = 40000;
  o.seed = 1;
  o.threads = 2;
  return sn::sample_singular_values(sn::compile(singscope::test_arms::puma560()), o);
}

}  // namespace

BOOST_AUTO_TEST_CASE(gradient_matches_finite_differences) {
  const NumericTrigPolynomial s = shoulder();
  std::vector<double> q{0.3, -0.8, 1.2, 0.1, 0.5, -2.0}, g(6);
  const double v = sn::evaluate(s, q, g);
  BOOST_TEST(std::fabs(v - sn::evaluate(s, q)) < 1e-15);
  BOOST_TEST(std::fabs(v - (a2 * std::cos(q[1]) + a3 * std::cos(q[1] + q[2]) -
                            d4 * std::sin(q[1] + q[2]))) < 1e-15);
  for (int j = 0; j < 6; ++j) {
    std::vector<double> qp = q, qm = q;
    qp[j] += 1e-6;
    qm[j] -= 1e-6;
    BOOST_TEST(std::fabs(g[j] - (sn::evaluate(s, qp) - sn::evaluate(s, qm)) / 2e-6) < 1e-8);
  }
  // Powers and prismatic variables: s = 3 q1^2 cos(q2)^2 sin(q2).
  const NumericTrigPolynomial p{2, {term(2, 3, {{0, 'q', 2}, {1, 'c', 2}, {1, 's', 1}})}};
  std::vector<double> x{0.7, 0.4}, gx(2);
  sn::evaluate(p, x, gx);
  BOOST_TEST(std::fabs(gx[0] - 6 * 0.7 * std::pow(std::cos(0.4), 2) * std::sin(0.4)) < 1e-14);
  BOOST_TEST(std::fabs(gx[1] - 3 * 0.49 *
                                   (std::pow(std::cos(0.4), 3) -
                                    2 * std::cos(0.4) * std::pow(std::sin(0.4), 2))) < 1e-14);
}

BOOST_AUTO_TEST_CASE(puma_factors_agree_both_ways) {
  const sn::CompiledChain c = sn::compile(singscope::test_arms::puma560());
  const sn::SamplingResult samples = puma_samples();
  const std::vector<NumericTrigPolynomial> factors{wrist(), elbow(), shoulder()};
  const sn::AgreementResult r = sn::check_agreement(c, factors, samples, {});
  BOOST_TEST_MESSAGE("near-singular " << r.near_singular_checked << ", worst explained distance "
                                      << r.max_explained_distance << ", min |grad det| scaled "
                                      << r.min_gradient_scaled << ", witnesses "
                                      << r.witnesses.size());
  BOOST_TEST(r.near_singular_checked > 0u);
  BOOST_TEST(r.unexplained_near_singular == 0u);
  BOOST_TEST(r.spurious_factors == 0);
  BOOST_TEST_REQUIRE(r.factors.size() == 3u);
  for (const sn::FactorCheck& f : r.factors) {
    BOOST_TEST(f.projected > 0);
    BOOST_TEST(f.rank_drops == f.projected);
    BOOST_TEST(f.max_normalised_sigma < 1e-8);
    BOOST_TEST(f.degenerate_direction.size() == 6);
    BOOST_TEST(f.self_motion.size() == 6);
  }
  // Wrist factor: the self-motion turns joints 4 and 6 against each other.
  const Eigen::VectorXd& v = r.factors[0].self_motion;
  BOOST_TEST(std::fabs(std::fabs(v(3)) - std::sqrt(0.5)) < 1e-6);
  BOOST_TEST(std::fabs(std::fabs(v(5)) - std::sqrt(0.5)) < 1e-6);
  // PUMA is non-generic: factors meet (e.g. sin(q5) = 0 with the elbow factor), so det = 0 and
  // grad det = 0 have real solutions, which the witness search must find.
  BOOST_TEST(!r.witnesses.empty());
  for (const sn::Witness& w : r.witnesses) {
    BOOST_TEST(w.residual <= sn::thresholds::witness_residual);
    int zero = 0;
    zero += std::fabs(sn::evaluate(wrist(), w.q)) < 1e-6;
    zero += std::fabs(sn::evaluate(elbow(), w.q)) < 1e-6;
    zero += std::fabs(sn::evaluate(shoulder(), w.q)) < 1e-6;
    BOOST_TEST(zero >= 2);
  }
}

BOOST_AUTO_TEST_CASE(dropped_factor_leaves_unexplained_samples) {
  const sn::CompiledChain c = sn::compile(singscope::test_arms::puma560());
  const sn::SamplingResult samples = puma_samples();
  for (int drop = 0; drop < 3; ++drop) {
    std::vector<NumericTrigPolynomial> factors{wrist(), elbow(), shoulder()};
    factors.erase(factors.begin() + drop);
    const sn::AgreementResult r = sn::check_agreement(c, factors, samples, {});
    BOOST_TEST_INFO("dropped factor " << drop);
    BOOST_TEST(r.unexplained_near_singular > 0u);
    BOOST_TEST(r.first_unexplained.size() == 6u);
    BOOST_TEST(r.spurious_factors == 0);
  }
}

BOOST_AUTO_TEST_CASE(fake_factor_is_spurious) {
  const sn::CompiledChain c = sn::compile(singscope::test_arms::puma560());
  const sn::SamplingResult samples = puma_samples();
  // sin(q1) and cos(q4) - 0.3 sin(q6) vanish on sets where PUMA is not singular.
  const NumericTrigPolynomial fake1{6, {term(6, 1, {{0, 's', 1}})}};
  const NumericTrigPolynomial fake2{6, {term(6, 1, {{3, 'c', 1}}), term(6, -0.3, {{5, 's', 1}})}};
  const std::vector<NumericTrigPolynomial> factors{wrist(), elbow(), shoulder(), fake1, fake2};
  const sn::AgreementResult r = sn::check_agreement(c, factors, samples, {});
  BOOST_TEST(r.unexplained_near_singular == 0u);
  BOOST_TEST(r.spurious_factors == 2);
  BOOST_TEST(r.factors[3].spurious);
  BOOST_TEST(r.factors[4].spurious);
  BOOST_TEST(!r.factors[0].spurious);
}

BOOST_AUTO_TEST_CASE(factor_without_real_zeros_is_reported_not_spurious) {
  const sn::CompiledChain c = sn::compile(singscope::test_arms::puma560());
  const sn::SamplingResult samples = puma_samples();
  const NumericTrigPolynomial positive{6, {term(6, 2, {}), term(6, 1, {{1, 's', 1}})}};
  const std::vector<NumericTrigPolynomial> factors{wrist(), elbow(), shoulder(), positive};
  const sn::AgreementResult r = sn::check_agreement(c, factors, samples, {});
  BOOST_TEST(r.factors[3].no_real_zeros);
  BOOST_TEST(!r.factors[3].spurious);
  BOOST_TEST(r.spurious_factors == 0);
}

BOOST_AUTO_TEST_CASE(factors_proved_never_zero_explain_no_sample) {
  const sn::CompiledChain c = sn::compile(singscope::test_arms::puma560());
  const sn::SamplingResult samples = puma_samples();
  // 1 + 1e-8 -/+ cos(q5) have no real zero but lie within first-order distance 0.3 of every
  // sample near sin(q5) = 0: in place of the wrist factor they would explain its samples.
  const NumericTrigPolynomial near0{6, {term(6, 1 + 1e-8, {}), term(6, -1, {{4, 'c', 1}})}};
  const NumericTrigPolynomial near_pi{6, {term(6, 1 + 1e-8, {}), term(6, 1, {{4, 'c', 1}})}};
  const std::vector<NumericTrigPolynomial> factors{elbow(), shoulder(), near0, near_pi};
  const sn::AgreementResult unmarked = sn::check_agreement(c, factors, samples, {});
  BOOST_TEST(unmarked.unexplained_near_singular == 0u);  // the hole the mask closes
  sn::AgreementOptions o;
  o.never_zero = {false, false, true, true};
  const sn::AgreementResult marked = sn::check_agreement(c, factors, samples, o);
  BOOST_TEST(marked.unexplained_near_singular > 0u);
  BOOST_TEST(marked.factors[2].no_real_zeros);
  BOOST_TEST(marked.factors[3].no_real_zeros);
  BOOST_TEST(marked.spurious_factors == 0);
  o.never_zero = {true};
  BOOST_CHECK_THROW(sn::check_agreement(c, factors, samples, o), std::invalid_argument);
}

// Planar 3R with a short last link and the 2-row task (vx, vy): J is 2x3, singular where all three
// 2x2 minors vanish (s3 = 0 and s2 = 0, or folded), a set of codimension 2 about which the
// short link leaves a thin ill-conditioned slab (s2 ~ 0, any q3), like Panda's stretched elbow.
constexpr double l1 = 0.5, l2 = 0.5, l3 = 0.0005;

NumericTrigPolynomial s23(double k) {  // k sin(q2 + q3)
  return {3, {term(3, k, {{1, 's', 1}, {2, 'c', 1}}), term(3, k, {{1, 'c', 1}, {2, 's', 1}})}};
}
std::vector<NumericTrigPolynomial> planar_minors(double third) {
  NumericTrigPolynomial m12 = s23(l1 * l3), m13 = s23(l1 * l3);
  m12.terms.push_back(term(3, l1 * l2, {{1, 's', 1}}));
  m13.terms.push_back(term(3, l2 * l3, {{2, 's', 1}}));
  return {m12, m13, {3, {term(3, third, {{2, 's', 1}})}}};
}
sn::CompiledChain planar_arm() {
  using singscope::test_arms::R;
  constexpr double pi = singscope::test_arms::pi;
  return sn::compile(singscope::test_arms::make(
      "planar 3R", singscope::Convention::standard,
      {{R, l1, 0, 0, 0, -pi, pi}, {R, l2, 0, 0, 0, -pi, pi}, {R, l3, 0, 0, 0, -pi, pi}},
      {singscope::TaskRow::vx, singscope::TaskRow::vy}));
}

BOOST_AUTO_TEST_CASE(non_square_samples_are_explained_by_the_minors) {
  const sn::CompiledChain c = planar_arm();
  sn::SamplingOptions o;
  o.samples = 40000;
  o.threads = 2;
  const sn::SamplingResult samples = sn::sample_singular_values(c, o);
  BOOST_TEST_REQUIRE(samples.near_singular > 20u);
  const sn::NonSquareExplanation r =
      sn::explain_non_square(c, {}, planar_minors(l2 * l3), samples, {});
  BOOST_TEST(r.unexplained == 0u);
  BOOST_TEST(r.by_projection == r.checked);
  // Samples in the slab lie farther than explained_distance from the rank-deficient set.
  BOOST_TEST(r.max_distance > sn::thresholds::explained_distance);
}

BOOST_AUTO_TEST_CASE(wrong_minors_leave_non_square_samples_unexplained) {
  const sn::CompiledChain c = planar_arm();
  sn::SamplingOptions o;
  o.samples = 40000;
  o.threads = 2;
  const sn::SamplingResult samples = sn::sample_singular_values(c, o);
  // m23 = l2 l3 sin(q3) replaced by cos(q3): the minors' common zeros are then no rank drops.
  std::vector<NumericTrigPolynomial> wrong = planar_minors(l2 * l3);
  wrong[2] = {3, {term(3, l2 * l3, {{2, 'c', 1}})}};
  const sn::NonSquareExplanation r = sn::explain_non_square(c, {}, wrong, samples, {});
  BOOST_TEST(r.unexplained > r.checked / 2);
  BOOST_TEST(r.first_unexplained.size() == 3u);
  // Without minors nothing explains them.
  BOOST_TEST(sn::explain_non_square(c, {}, {}, samples, {}).unexplained == r.checked);
  BOOST_CHECK_THROW(sn::explain_non_square(sn::compile(singscope::test_arms::puma560()), {}, {},
                                           puma_samples(), {}),
                    std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(wrong_inputs_are_rejected) {
  const sn::CompiledChain c = sn::compile(singscope::test_arms::puma560());
  const sn::SamplingResult samples = puma_samples();
  const std::vector<NumericTrigPolynomial> bad{{3, {}}};
  BOOST_CHECK_THROW(sn::check_agreement(c, bad, samples, {}), std::invalid_argument);
  sn::AgreementOptions o;
  o.multiplicities = {1, 1};
  const std::vector<NumericTrigPolynomial> factors{wrist(), elbow(), shoulder()};
  BOOST_CHECK_THROW(sn::check_agreement(c, factors, samples, o), std::invalid_argument);
}

// A codimension-2 set, the q3 axis {x = y = 0} of R^3, as the common zeros of three equations:
// f1 = 2y + 3y^2 z + x - 3xz, f2 = 2x, f3 = 2yz (f2 = 0 gives x = 0, so f1 = y (2 + 3yz); f3 = 0
// gives y = 0 or z = 0, and z = 0 leaves f1 = 2y). From q0 below the singular values of the scaled
// equations' Jacobian are 1, 0.72, 0.12: no gap after the second, and Gauss-Newton steps on the
// two largest (the projection this replaced) stall at |F|_inf ~ 0.08 near (-0.01, 0.375, -0.03).
// Levenberg-Marquardt on all three reaches the axis.
BOOST_AUTO_TEST_CASE(projection_reaches_a_set_where_the_jacobian_has_no_gap) {
  const std::vector<NumericTrigPolynomial> equations{
      {3,
       {term(3, 2, {{1, 'x', 1}}), term(3, 3, {{1, 'x', 2}, {2, 'x', 1}}),
        term(3, 1, {{0, 'x', 1}}), term(3, -3, {{0, 'x', 1}, {2, 'x', 1}})}},
      {3, {term(3, 2, {{0, 'x', 1}})}},
      {3, {term(3, 2, {{1, 'x', 1}, {2, 'x', 1}})}}};
  const std::vector<double> q0{-0.655, 0.532, 0.237}, w{1, 1, 1};
  // The premise, from the hand-written Jacobian of (f1 / 9, f2 / 2, f3 / 2).
  const double x = q0[0], y = q0[1], z = q0[2];
  Eigen::Matrix3d jf;
  jf << (1 - 3 * z) / 9, (2 + 6 * y * z) / 9, (3 * y * y - 3 * x) / 9, 1, 0, 0, 0, z, y;
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(jf).singularValues();
  BOOST_TEST_MESSAGE("singular values at q0: " << sv.transpose());
  BOOST_TEST(sv(2) > 0.1 * sv(1));
  std::vector<double> q = q0;
  const double residual = sn::project_onto_equations(equations, w, q, 200, 1.6);
  BOOST_TEST(residual <= sn::thresholds::projection_residual);
  BOOST_TEST(std::fabs(q[0]) < 1e-12);  // on the axis: the known solution set
  BOOST_TEST(std::fabs(q[1]) < 1e-12);
  BOOST_TEST(std::fabs(q[2] - q0[2]) <= 1.6);
  for (const NumericTrigPolynomial& e : equations)
    BOOST_TEST(std::fabs(sn::evaluate(e, q)) <= 1e-13 * sn::coefficient_scale(e));
  // The same run again gives the same point (no clock, no state): determinism.
  std::vector<double> again = q0;
  sn::project_onto_equations(equations, w, again, 200, 1.6);
  BOOST_TEST(again == q);
  // A cap on the distance stops the walk: from q0 the axis is 0.655 away in the max-norm.
  std::vector<double> capped = q0;
  BOOST_TEST(sn::project_onto_equations(equations, w, capped, 200, 0.05) > 1e-6);
  const std::vector<double> two_scales{1, 1};
  BOOST_CHECK_THROW(sn::project_onto_equations(equations, two_scales, capped, 10, 1),
                    std::invalid_argument);
}
