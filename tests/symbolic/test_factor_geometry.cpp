// Factor classes decided by geometry (factor_geometry.hpp) against published facts about the
// catalogue's arms (PUMA 560, UR5, Stanford, SCARA, cylindrical, planar 2R, an RRP arm whose
// slide lines up with the first link), checked independently: the points the class rests on make
// the numerically computed Jacobian singular, and points off the zero set satisfy no class. Also
// the certified rank bound (certified_rank.hpp) on matrices with a known rank.
#define BOOST_TEST_MODULE factor_geometry
#include <Eigen/Dense>
#include <boost/test/unit_test.hpp>
#include <random>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/symbolic/certified_rank.hpp"
#include "singscope/symbolic/factor_geometry.hpp"
#include "tests/symbolic/analysed_arm.hpp"

using namespace singscope;
using namespace singscope::testing;

namespace {

/// The class of the factor proportional to `text`; fails the test when there is none.
const symbolic::SingularityFunction* factor(AnalysedArm& a, const std::string& text) {
  const GiNaC::ex f = ring_element(a, text);
  for (const auto& s : a.det.factors)
    if (proportional(s.expression, f, *a.ring)) return &s;
  BOOST_ERROR(a.chain->name << ": no factor " << text);
  return nullptr;
}

void expect(AnalysedArm& a, const std::string& text, FactorClass klass,
            const std::string& evidence_word) {
  const auto* f = factor(a, text);
  if (!f) return;
  BOOST_TEST_CONTEXT(a.chain->name << " " << text << ": " << f->evidence) {
    BOOST_TEST(f->klass == klass);
    BOOST_TEST(f->evidence.find(evidence_word) != std::string::npos);
    BOOST_TEST(f->evidence.find("checked at") != std::string::npos);
  }
}

/// Independent oracle: at each point the class was decided at, the numeric Jacobian (built from
/// DH numbers, not from the ring) is singular, and the factor vanishes.
void points_are_singular(AnalysedArm& a, const GiNaC::ex& f) {
  const symbolic::ArmGeometry g(*a.kin, a.rows, a.det.wrist_frame);
  const auto points = g.zero_set_points(f);
  BOOST_TEST(points.size() >= 2u, a.chain->name << " " << f);
  for (const auto& p : points) {
    std::vector<double> q;
    for (int j = 0; j < a.ring->joints(); ++j) {
      if (const auto* t = a.ring->joint_pair(j))
        q.push_back(std::atan2(evaluate(t->sin, p.values), evaluate(t->cos, p.values)));
      else
        q.push_back(evaluate(*a.ring->joint_plain(j), p.values));
    }
    const Eigen::MatrixXd J = numeric_task_jacobian(a, q);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
    const auto& s = svd.singularValues();
    BOOST_TEST(s(s.size() - 1) <= 1e-8 * s(0),
               a.chain->name << " " << f << ": sigma " << s.transpose());
  }
}

AnalysedArm builtin_arm(const std::string& name) { return analyse(manipulators::builtin(name)); }

}  // namespace

BOOST_AUTO_TEST_CASE(puma560_wrist_elbow_and_shoulder) {
  auto a = builtin_arm("puma560");
  expect(a, "sin(q5)", FactorClass::wrist, "axes of q4 and q6 are collinear");
  expect(a, "a3*sin(q3) + d4*cos(q3)", FactorClass::elbow, "stationary in q3");
  expect(a, "a2*cos(q2) + a3*cos(q2+q3) - d4*sin(q2+q3)", FactorClass::shoulder,
         "wrist centre lies in the plane through the axis of q1 parallel to the axis of q2");
  BOOST_TEST_MESSAGE("PUMA 560: classification of " << a.det.factors.size() << " factors took "
                                                    << a.det.classify_seconds << " s");
  for (const auto& f : a.det.factors) points_are_singular(a, f.expression);
  // sin(q5) = 0 has rational points: the wrist evidence there is exact.
  BOOST_TEST(factor(a, "sin(q5)")->evidence.find("(3 exact") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(ur5_wrist_elbow_and_shoulder) {
  // Published (Hawkins; Universal Robots): wrist when q5 = 0 makes axes 2, 3, 4 and 6 parallel,
  // elbow when sin q3 = 0, shoulder when the point where axes 5 and 6 meet is in the plane of
  // axes 1 and 2.
  auto a = builtin_arm("ur5");
  expect(a, "sin(q5)", FactorClass::wrist, "axes of q2, q3, q4 and q6 are parallel");
  expect(a, "sin(q3)", FactorClass::elbow, "stationary in q3");
  expect(a, "a2*cos(q2) + a3*cos(q2+q3) + d5*sin(q2+q3+q4)", FactorClass::shoulder,
         "the point where the axes of q5 and q6 meet lies in the plane through the axis of q1");
  BOOST_TEST_MESSAGE("UR5: classification of " << a.det.factors.size() << " factors took "
                                               << a.det.classify_seconds << " s");
  for (const auto& f : a.det.factors) points_are_singular(a, f.expression);
}

BOOST_AUTO_TEST_CASE(stanford_scara_cylindrical_planar) {
  auto s = builtin_arm("stanford");
  expect(s, "sin(q5)", FactorClass::wrist, "collinear");
  // sin q2 = 0 points the boom along axis 1; q3 = 0 puts the wrist centre on axes 1 and 2.
  expect(s, "sin(q2)", FactorClass::shoulder, "wrist centre");
  expect(s, "q3", FactorClass::shoulder, "wrist centre");
  auto scara = builtin_arm("scara");
  expect(scara, "sin(q2)", FactorClass::elbow, "stationary in q2");
  auto cyl = builtin_arm("cylindrical");
  expect(cyl, "q3", FactorClass::shoulder, "tool point lies on the axis of q1");
  auto planar = builtin_arm("planar2r");
  expect(planar, "sin(q2)", FactorClass::elbow,
         "the distance from the tool point to the axis of q1");
  for (auto* a : {&s, &scara, &cyl, &planar})
    for (const auto& f : a->det.factors) points_are_singular(*a, f.expression);
}

BOOST_AUTO_TEST_CASE(a_slide_that_lines_up_with_the_rotation_is_prismatic) {
  // Planar R-R-P: the slide (axis of q3, horizontal) turns with q2; at sin q2 = 0 it is along
  // the velocity the two revolute joints give together, so it adds no direction.
  auto a = analyse(manipulators::parse_dh(
      "name: RRP slide\nconvention: standard\nparameters: {a1: 1}\n"
      "joints:\n  - {type: R, a: a1}\n  - {type: R, alpha: pi/2}\n  - {type: P}\n"
      "task: [vx, vy, wz]\n",
      "rrp.yaml"));
  bool seen = false;
  for (const auto& f : a.det.factors)
    if (f.joints == std::vector<int>{1}) {
      seen = true;
      BOOST_TEST(f.klass == FactorClass::prismatic, f.expression << ": " << f.evidence);
      BOOST_TEST(f.evidence.find("sliding direction of q3") != std::string::npos, f.evidence);
      points_are_singular(a, f.expression);
    }
  BOOST_TEST(seen);
}

BOOST_AUTO_TEST_CASE(a_wrong_class_is_caught_by_its_evidence) {
  auto a = builtin_arm("puma560");
  const symbolic::ArmGeometry g(*a.kin, a.rows, a.det.wrist_frame);
  // Points of the shoulder factor's zero set are not wrist or elbow points: the class follows the
  // points, not the joints named.
  const auto shoulder =
      g.zero_set_points(factor(a, "a2*cos(q2) + a3*cos(q2+q3) - d4*sin(q2+q3)")->expression);
  BOOST_TEST(g.classify_at(shoulder, "points").klass == FactorClass::shoulder);
  // Configurations off every zero set satisfy no class: the tests do not pass vacuously.
  std::mt19937_64 rng(5);
  std::vector<symbolic::ZeroSetPoint> generic;
  for (int k = 0; k < 3; ++k) {
    symbolic::ZeroSetPoint p;
    p.values = numeric_point(a, random_configuration(*a.chain, rng));
    generic.push_back(p);
  }
  const auto off = g.classify_at(generic, "generic points");
  BOOST_TEST(off.klass == FactorClass::coupled, off.evidence);
  BOOST_TEST(off.evidence.find("none of the wrist, shoulder, elbow and prismatic conditions") !=
             std::string::npos);
  // Mixing points of two zero sets: no single class holds at all of them.
  auto mixed = shoulder;
  const auto wrist = g.zero_set_points(factor(a, "sin(q5)")->expression);
  mixed.insert(mixed.end(), wrist.begin(), wrist.end());
  BOOST_TEST(g.classify_at(mixed, "points").klass == FactorClass::coupled);
}

BOOST_AUTO_TEST_CASE(a_joint_nothing_depends_on_may_lack_a_value) {
  // The PUMA's axes, wrist centre and tool point do not depend on q6: points without its value
  // are classified as with it (through the ring expressions, since the links need every joint),
  // exact points and floating-point ones alike.
  auto a = builtin_arm("puma560");
  const symbolic::ArmGeometry g(*a.kin, a.rows, a.det.wrist_frame);
  const auto* q6 = a.ring->joint_pair(5);
  BOOST_REQUIRE(q6 != nullptr);
  for (const char* text : {"sin(q5)", "a2*cos(q2) + a3*cos(q2+q3) - d4*sin(q2+q3)"}) {
    const auto points = g.zero_set_points(factor(a, text)->expression);
    auto without = points;
    for (auto& p : without) {
      p.values.erase(q6->cos);
      p.values.erase(q6->sin);
    }
    const auto with = g.classify_at(points, "points"), lacking = g.classify_at(without, "points");
    BOOST_TEST(lacking.checked);
    BOOST_TEST(lacking.points == with.points);
    BOOST_TEST(lacking.exact_points == with.exact_points);
    BOOST_TEST(lacking.klass == with.klass);
    BOOST_TEST(lacking.evidence == with.evidence);
  }
}

BOOST_AUTO_TEST_CASE(a_factor_without_real_zeros_gets_no_class) {
  // RRR with twists pi/2, pi/2, 0 and a3 < a2: a2 + a3 cos(q3) never vanishes.
  auto a = analyse(manipulators::parse_dh(
      "name: RRR\nconvention: standard\nparameters: {a2: 1, a3: 1/2}\n"
      "joints:\n  - {type: R, alpha: pi/2}\n  - {type: R, a: a2, alpha: pi/2}\n"
      "  - {type: R, a: a3}\ntask: position\n",
      "rrr.yaml"));
  const auto* f = factor(a, "a2 + a3*cos(q3)");
  BOOST_REQUIRE(f != nullptr);
  const symbolic::ArmGeometry g(*a.kin, a.rows, a.det.wrist_frame);
  BOOST_TEST(g.zero_set_points(f->expression).empty());
  BOOST_TEST(f->evidence.find("no real point") != std::string::npos, f->evidence);
  // The 3R arm has a tool point, not a wrist centre.
  for (const auto& s : a.det.factors)
    BOOST_TEST(s.meaning.find("wrist centre") == std::string::npos, s.meaning);
}

BOOST_AUTO_TEST_CASE(certified_rank_bounds) {
  using GiNaC::numeric;
  const GiNaC::symbol x("x"), y("y");
  GiNaC::matrix J(2, 2);
  J(0, 0) = x;
  J(0, 1) = 1;
  J(1, 0) = 1;
  J(1, 1) = y;
  // The true point (1, 1) has rank 1; its approximation within 1e-40 has rank 2 exactly, yet only
  // rank >= 1 is certified.
  const numeric d = numeric(1, 10).power(40);
  const auto near = symbolic::certified_rank_lower_bound(J, {{x, 1 + d / 2}, {y, 1 - d / 3}}, d);
  BOOST_REQUIRE(near.has_value());
  BOOST_TEST(near->approximate == 2);
  BOOST_TEST(near->lower == 1);
  // A well-conditioned point: rank 2 certified.
  const auto far = symbolic::certified_rank_lower_bound(J, {{x, 3}, {y, 1 + d}}, d);
  BOOST_REQUIRE(far.has_value());
  BOOST_TEST(far->lower == 2);
  BOOST_TEST(far->method.find("Weyl") != std::string::npos);
  // The perturbation bound is exact for a monomial: |x^2 - 1| <= (1 + d)^2 - 1 near x = 1.
  const auto e = symbolic::polynomial_perturbation(x * x, {{x, 1}}, d);
  BOOST_REQUIRE(e.has_value());
  BOOST_TEST(*e == (1 + d) * (1 + d) - 1);
  // A symbol without a value: no bound.
  BOOST_TEST(!symbolic::polynomial_perturbation(x * y, {{x, 1}}, d).has_value());
}
