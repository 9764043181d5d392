// The numeric agreement check (numeric/agreement) against the singularity functions the symbolic
// stage computes, on arms other than PUMA: UR5, Stanford (a prismatic boom), SCARA (a prismatic
// stroke), a planar RPR arm whose factor is the prismatic coordinate itself, and Panda (6 x 7).
// Each correct factor list must agree both ways, a dropped factor must leave near-singular samples
// unexplained, a fake one must be spurious, and the same arm written in millimetres must give the
// same counts as in metres (the distances are in normalised coordinates).
#define BOOST_TEST_MODULE agreement_catalogue
#include <unistd.h>

#include <Eigen/SVD>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/numeric/agreement.hpp"
#include "singscope/numeric/chain_evaluator.hpp"
#include "singscope/numeric/svd_sampling.hpp"
#include "singscope/numeric/trig_polynomial_eval.hpp"
#include "singscope/symbolic/numeric_form.hpp"
#include "tests/symbolic/analysed_arm.hpp"

using namespace singscope;
namespace sn = singscope::numeric;

namespace {

/// An arm analysed symbolically, its compiled chain, samples and numeric factors.
struct Checked {
  testing::AnalysedArm arm;
  sn::CompiledChain chain;
  sn::SamplingResult samples;
  std::vector<NumericTrigPolynomial> factors, minors;
  sn::AgreementOptions options;
};

Checked check(manipulators::Chain chain, std::uint64_t samples = 20000) {
  Checked c;
  c.arm = testing::analyse(std::move(chain));
  c.chain = sn::compile(manipulators::to_numeric(*c.arm.chain, c.arm.det.rows));
  sn::SamplingOptions so;
  so.samples = samples;
  so.seed = 3;
  so.threads = 2;
  c.samples = sn::sample_singular_values(c.chain, so);
  for (const auto& f : c.arm.det.factors) {
    c.factors.push_back(symbolic::to_numeric_polynomial(f.expression, *c.arm.ring, *c.arm.chain));
    c.options.multiplicities.push_back(f.multiplicity);
  }
  for (const auto& m : c.arm.det.minors)
    if (!m.is_zero())
      c.minors.push_back(symbolic::to_numeric_polynomial(m, *c.arm.ring, *c.arm.chain));
  return c;
}

manipulators::Chain from_yaml(const std::string& name, const std::string& text) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << text;
  manipulators::Chain c = manipulators::load_robot(p.string());
  std::filesystem::remove(p);
  return c;
}

/// A constant-free single-joint polynomial: coefficient * cos(q_j) or sin(q_j).
NumericTrigPolynomial trig(int joints, int j, char kind, double coefficient = 1) {
  NumericTrigTerm t;
  t.coefficient = coefficient;
  t.cos_power.assign(joints, 0);
  t.sin_power.assign(joints, 0);
  t.plain_power.assign(joints, 0);
  (kind == 'c' ? t.cos_power : t.sin_power)[static_cast<std::size_t>(j)] = 1;
  return {joints, {t}};
}

/// Each minor plus a tenth of its coefficient scale: wrong minors whose common zeros, if any, are
/// no rank drops (every true minor is -scale / 10 there).
std::vector<NumericTrigPolynomial> shifted(std::vector<NumericTrigPolynomial> minors) {
  for (NumericTrigPolynomial& m : minors) {
    NumericTrigTerm t;
    t.coefficient = sn::coefficient_scale(m) / 10;
    t.cos_power.assign(static_cast<std::size_t>(m.joints), 0);
    t.sin_power = t.plain_power = t.cos_power;
    m.terms.push_back(t);
  }
  return minors;
}

sn::AgreementResult agree(const Checked& c, std::vector<NumericTrigPolynomial> factors,
                          std::vector<int> mult) {
  sn::AgreementOptions o = c.options;
  o.multiplicities = std::move(mult);
  return sn::check_agreement(c.chain, factors, c.samples, o);
}

/// The correct list agrees; dropping factor i (whose zero set meets the limits) leaves samples
/// unexplained; adding `fake` makes exactly it spurious.
void dropped_and_fake(const Checked& c, const NumericTrigPolynomial& fake) {
  BOOST_TEST_REQUIRE(c.samples.near_singular > 10u);
  const sn::AgreementResult good = sn::check_agreement(c.chain, c.factors, c.samples, c.options);
  BOOST_TEST(good.near_singular_checked == c.samples.near_singular);
  BOOST_TEST(good.unexplained_near_singular == 0u);
  BOOST_TEST(good.spurious_factors == 0);
  for (std::size_t drop = 0; drop < c.factors.size(); ++drop) {
    std::vector<NumericTrigPolynomial> f = c.factors;
    std::vector<int> m = c.options.multiplicities;
    f.erase(f.begin() + static_cast<std::ptrdiff_t>(drop));
    m.erase(m.begin() + static_cast<std::ptrdiff_t>(drop));
    // Samples near the dropped factor's zero set: counted independently, by the factor's value.
    std::size_t near = 0;
    const std::size_t n = static_cast<std::size_t>(c.chain.joint_count());
    for (std::size_t p = 0; p * n < c.samples.near_singular_points.size(); ++p) {
      const std::span<const double> q(c.samples.near_singular_points.data() + p * n, n);
      std::vector<double> g(n);
      const double v = std::fabs(sn::evaluate(c.factors[drop], q, g));
      double others = INFINITY;
      for (const auto& o : f) {
        std::vector<double> go(n);
        others = std::min(
            others, std::fabs(sn::evaluate(o, q, go)) / std::max(1e-300, sn::coefficient_scale(o)));
      }
      near += v / sn::coefficient_scale(c.factors[drop]) < 1e-2 && others > 0.2;
    }
    if (near == 0) continue;  // no sample tells this factor from the others
    const sn::AgreementResult r = agree(c, f, m);
    BOOST_TEST_INFO("dropped factor " << drop << " (" << near << " samples near it alone)");
    BOOST_TEST(r.unexplained_near_singular > 0u);
    BOOST_TEST(r.unexplained_near_singular <= c.samples.near_singular);
  }
  std::vector<NumericTrigPolynomial> f = c.factors;
  std::vector<int> m = c.options.multiplicities;
  f.push_back(fake);
  m.push_back(1);
  const sn::AgreementResult r = agree(c, f, m);
  BOOST_TEST(r.spurious_factors == 1);
  BOOST_TEST(r.factors.back().spurious);
  BOOST_TEST(r.unexplained_near_singular == 0u);
}

const std::string rpr_metres = R"(name: planar RPR
convention: standard
parameters: {a3: 0.3}
joints:
  - {type: R, alpha: -pi/2}
  - {type: P, alpha: pi/2, limits: [-0.4, 0.6]}
  - {type: R, a: a3}
task: [vx, vy, wz]
)";
const std::string rpr_mm = R"(name: planar RPR (mm)
convention: standard
parameters: {a3: 300}
joints:
  - {type: R, alpha: -pi/2}
  - {type: P, alpha: pi/2, limits: [-400, 600]}
  - {type: R, a: a3}
task: [vx, vy, wz]
)";
const std::string stanford_mm = R"(name: Stanford arm (mm)
convention: standard
parameters: {d2: 154, d6: 263}
joints:
  - {type: R, alpha: -pi/2}
  - {type: R, d: d2, alpha: pi/2}
  - {type: P, limits: [300, 1300]}
  - {type: R, alpha: -pi/2}
  - {type: R, alpha: pi/2}
  - {type: R, d: d6}
task: spatial
)";
const std::string scara_mm = R"(name: SCARA RRP (mm)
convention: standard
parameters: {d1: 400, a1: 425, a2: 375}
joints:
  - {type: R, d: d1, a: a1, limits: [-105deg, 105deg]}
  - {type: R, a: a2, alpha: pi, limits: [-157.5deg, 157.5deg]}
  - {type: P, limits: [0, 210]}
task: position
)";
const std::string ur5_mm = R"(name: UR5 (mm)
convention: standard
parameters: {d1: 89.159, a2: -425, a3: -392.25, d4: 109.15, d5: 94.65, d6: 82.3}
joints:
  - {type: R, d: d1, alpha: pi/2, limits: [-360deg, 360deg]}
  - {type: R, a: a2, limits: [-360deg, 360deg]}
  - {type: R, a: a3, limits: [-360deg, 360deg]}
  - {type: R, d: d4, alpha: pi/2, limits: [-360deg, 360deg]}
  - {type: R, d: d5, alpha: -pi/2, limits: [-360deg, 360deg]}
  - {type: R, d: d6, limits: [-360deg, 360deg]}
task: spatial
)";

}  // namespace

BOOST_AUTO_TEST_CASE(ur5_dropped_and_fake_factors_are_caught) {
  const Checked c = check(manipulators::builtin("ur5"));
  BOOST_TEST_REQUIRE(c.factors.size() == 3u);
  dropped_and_fake(c, trig(6, 0, 's'));  // sin(q1): the base angle never matters
}

BOOST_AUTO_TEST_CASE(stanford_dropped_and_fake_factors_are_caught) {
  const Checked c = check(manipulators::builtin("stanford"));
  BOOST_TEST_REQUIRE(c.factors.size() == 3u);
  dropped_and_fake(c, trig(6, 5, 'c'));  // cos(q6): the tool roll never matters
}

BOOST_AUTO_TEST_CASE(scara_dropped_and_fake_factors_are_caught) {
  const Checked c = check(manipulators::builtin("scara"));
  BOOST_TEST_REQUIRE(c.factors.size() == 1u);
  dropped_and_fake(c, trig(3, 0, 'c'));
}

BOOST_AUTO_TEST_CASE(prismatic_factor_is_checked_in_arm_units) {
  // The planar RPR arm is singular where its prismatic extension q2 is 0 (joint 3 on joint 1's
  // axis).
  const Checked c = check(from_yaml("rpr", rpr_metres));
  BOOST_TEST_REQUIRE(c.factors.size() == 1u);
  dropped_and_fake(c, trig(3, 2, 's'));
}

BOOST_AUTO_TEST_CASE(panda_minors_and_a_fake_factor_are_checked) {
  const Checked c = check(manipulators::builtin("panda"), 4000);
  BOOST_TEST_REQUIRE(!c.arm.det.square);
  BOOST_TEST_REQUIRE(c.samples.near_singular > 10u);
  const sn::NonSquareExplanation good =
      sn::explain_non_square(c.chain, c.factors, c.minors, c.samples, c.options);
  BOOST_TEST_MESSAGE("Panda: " << good.checked << " near-singular, " << good.by_projection
                               << " by projection, farthest " << good.max_distance
                               << ", relaxation " << good.max_relaxation);
  BOOST_TEST(good.checked == c.samples.near_singular);
  BOOST_TEST(good.unexplained == 0u);
  BOOST_TEST(good.max_distance <= sn::thresholds::slab_path_length);
  BOOST_TEST(good.max_relaxation <= sn::thresholds::explained_distance);
  // Without the minors (a dropped singular set), every sample is unexplained.
  BOOST_TEST(sn::explain_non_square(c.chain, c.factors, {}, c.samples, c.options).unexplained ==
             good.checked);
  // Shifted minors: their common zeros are no longer the singular set. (Each minor plus its scale
  // times cos(q1) is no such test: q1 turns the whole arm, so those minors' zeros include every
  // singular point turned to q1 = +-pi/2, and the projection reaches them.)
  const sn::NonSquareExplanation bad =
      sn::explain_non_square(c.chain, c.factors, shifted(c.minors), c.samples, c.options);
  BOOST_TEST(bad.unexplained == good.checked);
  // A fake factor cos(q7) (the flange roll) shows no rank drop on its zero set.
  const sn::AgreementResult fake =
      sn::check_agreement(c.chain, std::vector{trig(7, 6, 'c')}, c.samples, {});
  BOOST_TEST(fake.spurious_factors == 1);
}

// One Baxter arm (tests/cli/arms/baxter-arm.yaml: offsets at shoulder, elbow and wrist). Of its
// 102 near-singular samples (10000, seed 3), Gauss-Newton on the two largest singular directions
// of the seven minors stalled from five; the two below it reached only after a walk down
// sigma_min / sigma_max (explanation (d)). The Levenberg-Marquardt projection on all directions
// reaches a rank drop from the samples themselves. With shifted minors neither is explained.
BOOST_AUTO_TEST_CASE(baxter_samples_where_truncated_newton_stalled_are_explained) {
  Checked c =
      check(manipulators::load_robot(SINGSCOPE_SOURCE_DIR "/tests/cli/arms/baxter-arm.yaml"), 200);
  BOOST_TEST_REQUIRE(!c.arm.det.square);
  c.samples.near_singular_points = {0.20480578890700696,  -0.56706042674764112, 2.4634120611235053,
                                    0.16906198208561693,  -1.4203968312616833,  1.067766782883909,
                                    0.36098110104861592,  -1.5335508514203167,  0.85360991873907066,
                                    -2.525569090040213,   0.10429474195275909,  0.92652742265709165,
                                    0.066547514282477183, -2.8328062401758745};
  c.samples.near_singular = 2;
  const sn::NonSquareExplanation good =
      sn::explain_non_square(c.chain, c.factors, c.minors, c.samples, c.options);
  BOOST_TEST(good.checked == 2u);
  BOOST_TEST(good.unexplained == 0u);
  BOOST_TEST(good.by_projection == 2u);
  BOOST_TEST(good.max_distance <= sn::thresholds::slab_path_length);
  const sn::NonSquareExplanation bad =
      sn::explain_non_square(c.chain, c.factors, shifted(c.minors), c.samples, c.options);
  BOOST_TEST(bad.by_descent == 0u);
  BOOST_TEST(bad.unexplained == 2u);
}

// A Baxter sample in the stretched-elbow slab (q4 near atan(L3 / L2) = 0.187) that the truncated
// Gauss-Newton left unexplained (check --seed 1): there the minors' Jacobian has no gap after its
// second singular value. The projection must reach the minors' zero set (|minor| <= 1e-14 of its
// scale) at a rank drop of the independent DH Jacobian, 0.3 to 1.6 rad away, and the sample must
// then be explained by a path through the near-singular region.
BOOST_AUTO_TEST_CASE(baxter_stretched_elbow_sample_reaches_the_singular_set) {
  Checked c =
      check(manipulators::load_robot(SINGSCOPE_SOURCE_DIR "/tests/cli/arms/baxter-arm.yaml"), 200);
  BOOST_TEST_REQUIRE(!c.arm.det.square);
  const std::vector<double> q0{1.30237, 0.891256, 2.29727, 0.182555, 2.20298, 0.253137, -1.98640};
  const auto sigma_ratio = [&](const std::vector<double>& q) {
    Eigen::MatrixXd j = testing::numeric_task_jacobian(c.arm, q);
    j.topRows(3) /= c.chain.reach;  // translational rows in reaches, as the thresholds are
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(j).singularValues();
    return sv(sv.size() - 1) / sv(0);
  };
  BOOST_TEST_REQUIRE(sigma_ratio(q0) < sn::thresholds::near_singular);
  std::vector<double> q = q0;
  const double residual =
      sn::project_onto_equations(c.minors, sn::coordinate_scales(c.chain), q,
                                 c.options.projection_iterations, sn::thresholds::slab_path_length);
  BOOST_TEST(residual <= sn::thresholds::projection_residual);
  BOOST_TEST(sigma_ratio(q) < sn::thresholds::rank_drop);
  double distance = 0;
  for (std::size_t j = 0; j < q.size(); ++j) distance = std::max(distance, std::fabs(q[j] - q0[j]));
  BOOST_TEST_MESSAGE("Baxter slab sample: rank drop " << sigma_ratio(q) << " at " << distance);
  BOOST_TEST(distance > sn::thresholds::explained_distance);
  BOOST_TEST(distance <= sn::thresholds::slab_path_length);
  c.samples.near_singular_points = q0;
  c.samples.near_singular = 1;
  const sn::NonSquareExplanation r =
      sn::explain_non_square(c.chain, c.factors, c.minors, c.samples, c.options);
  BOOST_TEST(r.unexplained == 0u);
  BOOST_TEST(r.by_projection == 1u);
  BOOST_TEST(sn::explain_non_square(c.chain, c.factors, shifted(c.minors), c.samples, c.options)
                 .unexplained == 1u);
}

// A Baxter sample (check --samples 100000 --seed 4) whose projection reaches a rank drop 1.13 rad
// away, but the segment to it has points ~0.03 rad outside the slab from which steepest descent of
// sigma_min / sigma_max zigzags: 20 or 60 steps stop at 1.001e-3, 80 reach the slab. With shifted
// minors the sample stays unexplained.
BOOST_AUTO_TEST_CASE(baxter_sample_whose_path_needs_a_longer_relaxation) {
  Checked c =
      check(manipulators::load_robot(SINGSCOPE_SOURCE_DIR "/tests/cli/arms/baxter-arm.yaml"), 200);
  BOOST_TEST_REQUIRE(!c.arm.det.square);
  c.samples.near_singular_points = {1.5028611401515435,  -1.0785882949093708, 2.4650539449062103,
                                    0.17960706845178603, -2.5481830649856438, -1.1179051664990642,
                                    -1.5224049256053582};
  c.samples.near_singular = 1;
  const sn::NonSquareExplanation r =
      sn::explain_non_square(c.chain, c.factors, c.minors, c.samples, c.options);
  BOOST_TEST(r.unexplained == 0u);
  BOOST_TEST(r.by_projection == 1u);
  BOOST_TEST(r.max_distance > 1.0);
  BOOST_TEST(r.max_relaxation > 0.0);
  BOOST_TEST(r.max_relaxation <= sn::thresholds::explained_distance);
  BOOST_TEST(sn::explain_non_square(c.chain, c.factors, shifted(c.minors), c.samples, c.options)
                 .unexplained == 1u);
}

BOOST_AUTO_TEST_CASE(millimetres_give_the_counts_of_metres) {
  const std::vector<std::pair<manipulators::Chain, manipulators::Chain>> pairs = [] {
    std::vector<std::pair<manipulators::Chain, manipulators::Chain>> p;
    p.emplace_back(from_yaml("rpr", rpr_metres), from_yaml("rpr-mm", rpr_mm));
    p.emplace_back(manipulators::builtin("stanford"), from_yaml("stanford-mm", stanford_mm));
    p.emplace_back(manipulators::builtin("scara"), from_yaml("scara-mm", scara_mm));
    p.emplace_back(manipulators::builtin("ur5"), from_yaml("ur5-mm", ur5_mm));
    return p;
  }();
  for (const auto& [metres, millimetres] : pairs) {
    const Checked m = check(metres, 10000), mm = check(millimetres, 10000);
    BOOST_TEST_INFO(metres.name);
    BOOST_TEST_REQUIRE(m.factors.size() == mm.factors.size());
    BOOST_TEST(std::fabs(mm.chain.reach / m.chain.reach - 1000) < 1e-9);
    BOOST_TEST(m.samples.near_singular == mm.samples.near_singular);
    BOOST_TEST(m.samples.near_singular > 0u);
    // Every factor list with one factor dropped: the same unexplained count in both units (a
    // prismatic coordinate in mm would otherwise make its distances 1000 times larger).
    for (std::size_t drop = 0; drop <= m.factors.size(); ++drop) {
      std::vector<NumericTrigPolynomial> fm = m.factors, fmm = mm.factors;
      std::vector<int> km = m.options.multiplicities, kmm = mm.options.multiplicities;
      if (drop < m.factors.size()) {
        fm.erase(fm.begin() + static_cast<std::ptrdiff_t>(drop));
        fmm.erase(fmm.begin() + static_cast<std::ptrdiff_t>(drop));
        km.erase(km.begin() + static_cast<std::ptrdiff_t>(drop));
        kmm.erase(kmm.begin() + static_cast<std::ptrdiff_t>(drop));
      }
      const sn::AgreementResult rm = agree(m, fm, km), rmm = agree(mm, fmm, kmm);
      BOOST_TEST_INFO("dropped " << drop << " of " << m.factors.size());
      BOOST_TEST(rm.unexplained_near_singular == rmm.unexplained_near_singular);
      BOOST_TEST(rm.spurious_factors == rmm.spurious_factors);
      BOOST_TEST(std::fabs(rm.max_explained_distance - rmm.max_explained_distance) < 1e-6);
      for (std::size_t i = 0; i < rm.factors.size(); ++i)
        BOOST_TEST(rm.factors[i].projected == rmm.factors[i].projected);
    }
  }
}
