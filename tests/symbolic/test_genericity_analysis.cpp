// The typed genericity stage: which sub-manipulators Pai & Leu's test is applied to
// (decoupling), the rank-strata counts, the whole-arm analysis with its exact witness values,
// and the vocabulary's spellings. Independent checks: det A det D against det J recomputed by
// the Laplace code, witness doubles against the exact witness evaluated by GiNaC, and the strata
// against the formula (j - r)(k - r) written out by hand.
#define BOOST_TEST_MODULE genericity_analysis
#include <Eigen/Dense>
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/symbolic/decoupling.hpp"
#include "singscope/symbolic/genericity_analysis.hpp"
#include "singscope/symbolic/jacobian.hpp"
#include "singscope/symbolic/rank_strata.hpp"
#include "singscope/symbolic/singularity_functions.hpp"
#include "singscope/vocabulary/outcomes.hpp"
#include "tests/support/analyzed_arm.hpp"
#include "tests/support/random_arms.hpp"
#include "tests/symbolic/analysed_arm.hpp"

namespace {

using namespace singscope;

/// A catalogue arm by name.
struct Arm : test::AnalyzedArm {
  explicit Arm(const std::string& name) : test::AnalyzedArm(manipulators::load_robot(name)) {}
};

}  // namespace

BOOST_AUTO_TEST_CASE(rank_strata_follow_pai_and_leu) {
  const auto s = symbolic::rank_strata(3, 3);
  BOOST_REQUIRE_EQUAL(s.size(), 3u);
  BOOST_TEST(s[0].rank == 2);
  BOOST_TEST(s[0].codimension == 1);
  BOOST_TEST(s[1].codimension == 4);
  BOOST_TEST(s[1].must_be_empty);
  BOOST_TEST(s[2].codimension == 9);
  // A redundant 7-joint arm in a 6-D task: rank 5 has codimension 2, rank 4 has 6.
  const auto r = symbolic::rank_strata(7, 6);
  BOOST_REQUIRE_EQUAL(r.size(), 6u);
  BOOST_TEST(r[0].rank == 5);
  BOOST_TEST(r[0].codimension == 2);
  BOOST_TEST(r[0].dimension == 5);
  BOOST_TEST(r[1].codimension == 6);
  BOOST_TEST(!r[1].must_be_empty);
  BOOST_TEST(symbolic::expected_codimension(6, 7, 5) == 2);
}

BOOST_AUTO_TEST_CASE(spherical_wrist_arm_splits_into_halves_whose_product_is_det_j) {
  Arm puma("puma560");
  const auto parts = symbolic::genericity_parts(puma.kin, puma.det, puma.ring);
  BOOST_REQUIRE_EQUAL(parts.size(), 2u);
  BOOST_TEST(parts[0].part == GenericityPart::positioning);
  BOOST_TEST(parts[1].part == GenericityPart::orienting);
  BOOST_TEST((parts[1].joints == std::vector<int>{3, 4, 5}));
  // Independent of the split's own check: recompute both 3x3 determinants here.
  const GiNaC::ex product = symbolic::determinant(parts[0].block, puma.ring) *
                            symbolic::determinant(parts[1].block, puma.ring);
  BOOST_TEST(puma.ring.normal_form(product - puma.det.determinant).is_zero());
}

BOOST_AUTO_TEST_CASE(three_joint_arm_is_one_part_and_other_square_arms_get_the_corank1_test) {
  Arm elbow("elbow");
  const auto whole = symbolic::genericity_parts(elbow.kin, elbow.det, elbow.ring);
  BOOST_REQUIRE_EQUAL(whole.size(), 1u);
  BOOST_TEST(whole[0].part == GenericityPart::whole_arm);
  Arm scara("scara-rrpr");
  const auto corank1 = symbolic::genericity_parts(scara.kin, scara.det, scara.ring);
  BOOST_REQUIRE_EQUAL(corank1.size(), 1u);
  BOOST_TEST(corank1[0].part == GenericityPart::whole_arm_corank1);
  BOOST_TEST(corank1[0].joints.size() == scara.chain.size());
}

BOOST_AUTO_TEST_CASE(corank1_part_uses_the_determinants_frame_with_the_same_det_as_the_base) {
  // The UR5 (no spherical wrist): the corank-1 test gets J in the determinant's middle frame; its
  // determinant must be the analysis's det J and the base frame's, recomputed here by Laplace.
  Arm ur5("ur5");
  const auto parts = symbolic::genericity_parts(ur5.kin, ur5.det, ur5.ring);
  BOOST_REQUIRE_EQUAL(parts.size(), 1u);
  BOOST_REQUIRE(parts[0].part == GenericityPart::whole_arm_corank1);
  BOOST_TEST(ur5.det.frame == 3);
  const GiNaC::ex own = symbolic::determinant(parts[0].block, ur5.ring);
  const GiNaC::ex base = symbolic::determinant(
      symbolic::select_rows(symbolic::geometric_jacobian(ur5.kin, 0), ur5.det.rows), ur5.ring);
  BOOST_TEST(ur5.ring.normal_form(own - ur5.det.determinant).is_zero());
  BOOST_TEST(ur5.ring.normal_form(own - base).is_zero());
}

BOOST_AUTO_TEST_CASE(puma_positioning_witness_values_match_the_exact_witness) {
  Arm puma("puma560");
  const auto ga = symbolic::analyze_genericity(puma.chain, puma.ring, puma.kin, puma.det, {});
  BOOST_REQUIRE_EQUAL(ga.parts.size(), 2u);
  BOOST_TEST(ga.halves_meet);
  BOOST_TEST(!ga.corank1);
  const auto& pos = ga.parts[0];
  BOOST_REQUIRE(pos.design.kind == VerdictKind::non_generic);
  // The witness is approximate (q3 = -1.5238...): certified bounds on the rank, not the rank of
  // its rational approximation; the distance bound behind them is proved by the root isolation.
  BOOST_TEST(!pos.witness_exact);
  BOOST_TEST(pos.design.witness_distance > 0);
  BOOST_TEST(pos.design.witness_distance < GiNaC::numeric(1, 10).power(40));
  BOOST_REQUIRE(pos.witness_rank_bounds.has_value());
  BOOST_TEST(pos.witness_rank_bounds->first == 1);
  BOOST_TEST(pos.witness_rank_bounds->second == 2);
  BOOST_TEST(!pos.witness_rank.has_value());
  BOOST_TEST(ga.parts[1].design.kind == VerdictKind::generic);
  // Each double is the exact witness's (cos, sin) pair turned into an angle by GiNaC.
  for (const auto& w : pos.design.witness) {
    const int j = std::stoi(w.joint.substr(1)) - 1;
    const auto* pair = puma.ring.joint_pair(j);
    BOOST_REQUIRE(pair);
    const double c =
        GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(pos.design.witness_point.at(pair->cos)))
            .to_double();
    const double s =
        GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(pos.design.witness_point.at(pair->sin)))
            .to_double();
    BOOST_TEST(std::abs(w.value - std::atan2(s, c)) < 1e-12, w.joint << " = " << w.text);
  }
}

BOOST_AUTO_TEST_CASE(outcome_spellings_read_back) {
  for (VerdictKind k : {VerdictKind::generic, VerdictKind::non_generic, VerdictKind::conditional,
                        VerdictKind::undecided})
    BOOST_TEST((verdict_from_string(to_string(k)) == k));
  for (FactorClass c : {FactorClass::wrist, FactorClass::elbow, FactorClass::shoulder,
                        FactorClass::coupled, FactorClass::prismatic, FactorClass::none,
                        FactorClass::inverse, FactorClass::direct, FactorClass::combined})
    BOOST_TEST((factor_class_from_string(to_string(c)) == c));
  for (GenericityPart p :
       {GenericityPart::whole_arm, GenericityPart::positioning, GenericityPart::orienting,
        GenericityPart::whole_arm_corank1, GenericityPart::whole_arm_codimension})
    BOOST_TEST((genericity_part_from_string(to_string(p)) == p));
  BOOST_TEST(to_string(VerdictKind::non_generic) == "non-generic");
  BOOST_TEST(!verdict_from_string("maybe").has_value());
}

// An unstructured 6R (about 190 terms in det J) is beyond the Groebner stage, whose limit counts
// the input (the reason stays in the method), but not beyond the certified rank-4 search: its
// det J involves four joints, and it has real configurations of rank 4, where det J and its
// gradient vanish. Oracles: the singular values of J from the independent numeric DH product at
// the witness, and det J's gradient there by central differences of that numeric J.
BOOST_AUTO_TEST_CASE(unstructured_6r_is_non_generic_at_a_certified_rank_4_configuration) {
  testing::AnalysedArm a =
      testing::analyse(manipulators::parse_dh(testing::random_6r_yaml(1), "random6r.yaml"));
  const auto ga = symbolic::analyze_genericity(*a.chain, *a.ring, *a.kin, a.det, {});
  BOOST_REQUIRE(ga.corank1);
  BOOST_REQUIRE_EQUAL(ga.parts.size(), 1u);
  const auto& g = ga.parts[0];
  BOOST_TEST(g.design.kind == VerdictKind::non_generic, g.design.method);
  BOOST_TEST(g.design.method.find("Krawczyk") != std::string::npos, g.design.method);
  BOOST_TEST(g.design.method.find("terms, more than the 48") != std::string::npos, g.design.method);
  BOOST_TEST(!g.witness_exact);
  BOOST_TEST(g.design.witness_distance > 0);
  BOOST_TEST(g.design.witness_distance < GiNaC::numeric(1, 1000000000));
  BOOST_REQUIRE(g.witness_rank.has_value());
  BOOST_TEST(*g.witness_rank == 4);
  std::vector<double> q;
  for (const auto& w : g.design.witness) q.push_back(w.value);
  BOOST_REQUIRE_EQUAL(q.size(), 6u);
  const Eigen::MatrixXd J = testing::numeric_task_jacobian(a, q);
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  BOOST_TEST(sigma(4) / sigma(0) < 1e-8, "sigma_5 / sigma_1 = " << sigma(4) / sigma(0));
  BOOST_TEST(sigma(5) / sigma(0) < 1e-8);
  BOOST_TEST(sigma(3) / sigma(0) > 1e-3);  // rank exactly 4, as certified
  const double h = 1e-5, scale = testing::hadamard(J);
  BOOST_TEST(std::abs(J.determinant()) / scale < 1e-12);
  for (std::size_t i = 0; i < q.size(); ++i) {
    std::vector<double> up = q, down = q;
    up[i] += h;
    down[i] -= h;
    const double derivative = (testing::numeric_task_jacobian(a, up).determinant() -
                               testing::numeric_task_jacobian(a, down).determinant()) /
                              (2 * h);
    BOOST_TEST(std::abs(derivative) / scale < 1e-7, "dD/dq" << i + 1 << " = " << derivative);
  }
  // A structured corank-1 arm of the catalogue is still decided by the exact test.
  Arm ur5("ur5");
  const auto decided = symbolic::analyze_genericity(ur5.chain, ur5.ring, ur5.kin, ur5.det, {});
  BOOST_REQUIRE(decided.corank1);
  BOOST_TEST(decided.parts[0].design.kind == VerdictKind::non_generic);
  BOOST_TEST(decided.parts[0].design.method.find("Krawczyk") == std::string::npos);
}
