// det J and its singularity functions against published formulas (Paul, Craig; Pai & Leu),
// the exact product check, and an independent numeric Jacobian at random configurations.
#define BOOST_TEST_MODULE singularity_functions
#include <boost/test/unit_test.hpp>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/symbolic/compound_angles.hpp"
#include "singscope/symbolic/trig_factorization.hpp"
#include "singscope/vocabulary/errors.hpp"
#include "tests/symbolic/analysed_arm.hpp"

using namespace singscope;
using namespace singscope::testing;

namespace {

/// constant * prod factors^m == det exactly; for non-square, every factor divides every minor
/// numerically is checked elsewhere.
void check_product(const AnalysedArm& a) {
  if (!a.det.square || a.det.degenerate) return;
  GiNaC::ex product = a.det.constant;
  for (const auto& f : a.det.factors) product *= GiNaC::pow(f.expression, f.multiplicity);
  BOOST_TEST((a.ring->normal_form(product) - a.det.determinant).is_zero(),
             a.chain->name << ": product check");
  for (const auto& f : a.det.factors)  // display form is the same function
    BOOST_TEST((symbolic::expand_compound_angles(f.display, *a.ring) - f.expression).is_zero(),
               a.chain->name << ": display form of " << f.expression);
}

/// Symbolic det (or maximal minors) = numeric det of the independent Jacobian.
void check_numeric(const AnalysedArm& a, int configurations, unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  for (int k = 0; k < configurations; ++k) {
    const std::vector<double> q = random_configuration(*a.chain, rng);
    const Eigen::MatrixXd J = numeric_task_jacobian(a, q);
    const GiNaC::exmap point = numeric_point(a, q);
    if (a.det.square) {
      const double num = J.determinant(), sym = evaluate(a.det.determinant, point);
      BOOST_TEST(std::abs(num - sym) <= 1e-10 * std::max(std::abs(num), hadamard(J)),
                 a.chain->name << ": det " << sym << " vs numeric " << num);
    } else {  // maximal minors over column subsets in lexicographic order (wide J)
      const Eigen::Index rows = J.rows(), n = J.cols();
      std::vector<Eigen::Index> pick(static_cast<std::size_t>(rows));
      for (Eigen::Index i = 0; i < rows; ++i) pick[static_cast<std::size_t>(i)] = i;
      for (const GiNaC::ex& minor : a.det.minors) {
        Eigen::MatrixXd sub(rows, rows);
        for (Eigen::Index c = 0; c < rows; ++c)
          sub.col(c) = J.col(pick[static_cast<std::size_t>(c)]);
        const double num = sub.determinant(), sym = evaluate(minor, point);
        BOOST_TEST(std::abs(num - sym) <= 1e-10 * std::max(std::abs(num), hadamard(sub)),
                   a.chain->name << ": minor");
        Eigen::Index i = rows;
        while (i > 0 && pick[static_cast<std::size_t>(i - 1)] == n - rows + i - 1) --i;
        if (i == 0) break;
        ++pick[static_cast<std::size_t>(i - 1)];
        for (Eigen::Index j = i; j < rows; ++j)
          pick[static_cast<std::size_t>(j)] = pick[static_cast<std::size_t>(j - 1)] + 1;
      }
    }
    for (const auto& f : a.det.factors)  // the display form evaluates to the same number
      BOOST_TEST(std::abs(evaluate(symbolic::expand_compound_angles(f.display, *a.ring), point) -
                          evaluate(f.expression, point)) <=
                 1e-12 * (1 + std::abs(evaluate(f.expression, point))));
  }
}

/// The factors equal `expected` up to constant multiples, with these multiplicities.
void check_factors(AnalysedArm& a, const std::vector<std::pair<std::string, int>>& expected) {
  BOOST_TEST_REQUIRE(a.det.factors.size() == expected.size(), a.chain->name << ": factor count");
  for (const auto& [text, m] : expected) {
    const GiNaC::ex e = ring_element(a, text);
    bool found = false;
    for (const auto& f : a.det.factors)
      if (proportional(f.expression, e, *a.ring)) {
        found = true;
        BOOST_TEST(f.multiplicity == m, a.chain->name << ": multiplicity of " << text);
      }
    BOOST_TEST(found, a.chain->name << ": factor " << text << " not found");
  }
}

void check_constant(AnalysedArm& a, const std::string& expected) {
  BOOST_TEST(proportional(a.det.constant, ring_element(a, expected), *a.ring),
             a.chain->name << ": constant " << a.det.constant << " vs " << expected);
}

AnalysedArm arm(const std::string& yaml) {
  AnalysedArm a = analyse(manipulators::parse_dh(yaml, "test.yaml"));
  check_product(a);
  check_numeric(a, 20);
  return a;
}

}  // namespace

BOOST_AUTO_TEST_CASE(planar_2r) {
  auto a =
      arm("name: planar 2R\nconvention: standard\nparameters: {l1: 1, l2: 0.5}\n"
          "joints:\n  - {type: R, a: l1}\n  - {type: R, a: l2}\n");
  BOOST_TEST(task_name(a.rows) == "planar-position");
  check_constant(a, "l1*l2");
  check_factors(a, {{"sin(q2)", 1}});
  BOOST_TEST(a.det.factors[0].klass == FactorClass::elbow);
}

BOOST_AUTO_TEST_CASE(elbow_rrr) {
  auto a = arm(
      "name: elbow\nconvention: standard\nparameters: {d1: 0.5, a2: 2, a3: 1}\n"
      "joints:\n  - {type: R, d: d1, alpha: pi/2}\n  - {type: R, a: a2}\n  - {type: R, a: a3}\n");
  BOOST_TEST(task_name(a.rows) == "position");
  check_constant(a, "a2*a3");
  check_factors(a, {{"sin(q3)", 1}, {"a2*cos(q2) + a3*cos(q2+q3)", 1}});
}

BOOST_AUTO_TEST_CASE(scara_rrp) {
  auto a =
      arm("name: SCARA\nconvention: standard\nparameters: {d1: 0.4, a1: 0.35, a2: 0.3}\n"
          "joints:\n  - {type: R, d: d1, a: a1}\n  - {type: R, a: a2, alpha: pi}\n  - {type: P}\n");
  check_constant(a, "a1*a2");
  check_factors(a, {{"sin(q2)", 1}});
  BOOST_TEST(a.det.factors[0].klass == FactorClass::elbow);
}

BOOST_AUTO_TEST_CASE(stanford_positioning_and_arm) {
  auto p = arm(
      "name: Stanford positioning\nconvention: standard\nparameters: {d2: 0.15}\n"
      "joints:\n  - {type: R, alpha: -pi/2}\n  - {type: R, d: d2, alpha: pi/2}\n  - {type: P}\n");
  check_factors(p, {{"q3", 2}, {"sin(q2)", 1}});
  auto a =
      arm("name: Stanford\nconvention: standard\nparameters: {d2: 0.15, d6: 0.1}\n"
          "joints:\n  - {type: R, alpha: -pi/2}\n  - {type: R, d: d2, alpha: pi/2}\n  - {type: P}\n"
          "  - {type: R, alpha: -pi/2}\n  - {type: R, alpha: pi/2}\n  - {type: R, d: d6}\n");
  check_factors(a, {{"q3", 2}, {"sin(q2)", 1}, {"sin(q5)", 1}});
  for (const auto& f : a.det.factors) {
    // q3 = 0 puts the wrist centre on axes 1 and 2: the shoulder test holds there (the slide's
    // column is not in the span of the others, so it is not a prismatic singularity).
    if (f.joints == std::vector<int>{2}) BOOST_TEST(f.klass == FactorClass::shoulder);
    if (f.joints == std::vector<int>{1}) BOOST_TEST(f.klass == FactorClass::shoulder);
    if (f.joints == std::vector<int>{4}) BOOST_TEST(f.klass == FactorClass::wrist);
  }
}

BOOST_AUTO_TEST_CASE(spherical_wrist) {
  auto a =
      arm("name: wrist\nconvention: standard\njoints:\n  - {type: R, name: q4, alpha: -pi/2}\n"
          "  - {type: R, name: q5, alpha: pi/2}\n  - {type: R, name: q6}\n");
  BOOST_TEST(task_name(a.rows) == "orientation");
  check_constant(a, "1");
  check_factors(a, {{"sin(q5)", 1}});
  BOOST_TEST(a.det.factors[0].klass == FactorClass::wrist);
}

BOOST_AUTO_TEST_CASE(puma_560) {
  auto a =
      arm("name: PUMA 560\nconvention: standard\n"
          "parameters: {a2: 0.4318, a3: 0.0203, d3: 0.15005, d4: 0.4318}\njoints:\n"
          "  - {type: R, alpha: pi/2}\n  - {type: R, a: a2}\n  - {type: R, a: a3, d: d3, alpha: "
          "-pi/2}\n"
          "  - {type: R, d: d4, alpha: pi/2}\n  - {type: R, alpha: -pi/2}\n  - {type: R}\n");
  BOOST_TEST(a.det.wrist_frame.has_value());
  check_constant(a, "a2");
  check_factors(a, {{"sin(q5)", 1},
                    {"a3*sin(q3) + d4*cos(q3)", 1},
                    {"a2*cos(q2) + a3*cos(q2+q3) - d4*sin(q2+q3)", 1}});
  BOOST_TEST(!a.det.determinant.has(manipulators::symbol_named("d3")));
  for (const auto& f : a.det.factors) {
    if (f.joints == std::vector<int>{2}) BOOST_TEST(f.klass == FactorClass::elbow);
    if (f.joints == std::vector<int>{1, 2}) {
      BOOST_TEST(f.klass == FactorClass::shoulder);
      BOOST_TEST(symbolic::term_count(f.display) == 3, "compound form " << f.display);
    }
    if (f.joints == std::vector<int>{4}) BOOST_TEST(f.klass == FactorClass::wrist);
  }
}

BOOST_AUTO_TEST_CASE(industrial_6r_with_shoulder_offset) {
  auto a =
      arm("name: industrial 6R\nconvention: standard\n"
          "parameters: {d1: 0.4, a1: 0.025, a2: 0.455, a3: 0.035, d4: 0.42}\njoints:\n"
          "  - {type: R, d: d1, a: a1, alpha: -pi/2}\n  - {type: R, a: a2}\n  - {type: R, a: a3, "
          "alpha: -pi/2}\n"
          "  - {type: R, d: d4, alpha: pi/2}\n  - {type: R, alpha: -pi/2}\n  - {type: R}\n");
  check_constant(a, "a2");
  check_factors(a, {{"sin(q5)", 1},
                    {"a3*sin(q3) + d4*cos(q3)", 1},
                    {"a1 + a2*cos(q2) + a3*cos(q2+q3) - d4*sin(q2+q3)", 1}});
}

BOOST_AUTO_TEST_CASE(ur5) {
  auto a =
      arm("name: UR5\nconvention: standard\nparameters: {d1: 0.089159, a2: -0.425, a3: -0.39225, "
          "d4: 0.10915, d5: 0.09465, d6: 0.0823}\njoints:\n"
          "  - {type: R, d: d1, alpha: pi/2}\n  - {type: R, a: a2}\n  - {type: R, a: a3}\n"
          "  - {type: R, d: d4, alpha: pi/2}\n  - {type: R, d: d5, alpha: -pi/2}\n  - {type: R, d: "
          "d6}\n");
  check_constant(a, "a2*a3");
  check_factors(
      a, {{"sin(q3)", 1}, {"sin(q5)", 1}, {"a2*cos(q2) + a3*cos(q2+q3) + d5*sin(q2+q3+q4)", 1}});
  for (const char* p : {"d1", "d4", "d6"})
    BOOST_TEST(!a.det.determinant.has(manipulators::symbol_named(p)));
  for (const auto& f : a.det.factors)
    // Published (Hawkins): where axes 5 and 6 meet lies in the plane of axes 1 and 2.
    if (f.joints.size() == 3) BOOST_TEST(f.klass == FactorClass::shoulder, f.evidence);
}

BOOST_AUTO_TEST_CASE(pai_leu_ppr) {
  // Pai & Leu 1992 sec. 5: d1, d2, theta3 variable.
  auto a = analyse(manipulators::parse_dh(
      "name: PPR\nconvention: standard\n"
      "parameters: {theta1: ~, theta2: ~, alpha1: ~, alpha2: ~, a3: ~}\njoints:\n"
      "  - {type: P, theta: theta1, alpha: alpha1}\n  - {type: P, theta: theta2, alpha: alpha2}\n"
      "  - {type: R, a: a3}\ntask: position\n",
      "ppr.yaml"));
  check_product(a);
  check_constant(a, "a3*sin(alpha1)");
  check_factors(a, {{"cos(theta2)*sin(q3) + cos(alpha2)*sin(theta2)*cos(q3)", 1}});
}

BOOST_AUTO_TEST_CASE(pai_leu_scara_type_rrp) {
  auto a = analyse(manipulators::parse_dh(
      "name: SCARA-type RRP\nconvention: standard\n"
      "parameters: {a1: ~, a2: ~, alpha2: ~}\njoints:\n"
      "  - {type: R, a: a1}\n  - {type: R, a: a2, alpha: alpha2}\n  - {type: P}\ntask: position\n",
      "rrp.yaml"));
  check_product(a);
  check_constant(a, "a1*cos(alpha2)");
  check_factors(a, {{"a2*sin(q2) - sin(alpha2)*q3*cos(q2)", 1}});
}

BOOST_AUTO_TEST_CASE(det_is_the_same_in_every_frame_and_about_every_point) {
  auto a =
      arm("name: PUMA 560\nconvention: standard\n"
          "parameters: {a2: 0.4318, a3: 0.0203, d3: 0.15005, d4: 0.4318}\njoints:\n"
          "  - {type: R, alpha: pi/2}\n  - {type: R, a: a2}\n  - {type: R, a: a3, d: d3, alpha: "
          "-pi/2}\n"
          "  - {type: R, d: d4, alpha: pi/2}\n  - {type: R, alpha: -pi/2}\n  - {type: R}\n");
  for (int K = 0; K <= 6; ++K)
    for (int ref = 1; ref <= 6; ++ref) {
      const auto J = symbolic::geometric_jacobian(*a.kin, K, ref);
      BOOST_TEST((symbolic::determinant(J.m, *a.ring) - a.det.determinant).is_zero(),
                 "frame " << K << " point " << ref);
    }
}

BOOST_AUTO_TEST_CASE(degenerate_arm_has_zero_determinant) {
  // Planar 3R asked for the full position task: vz is identically zero.
  auto a = analyse(
      manipulators::parse_dh("name: planar 3R\nconvention: standard\njoints:\n  - {type: R, a: 1}\n"
                             "  - {type: R, a: 1}\n  - {type: R, a: 1}\ntask: position\n",
                             "p3.yaml"));
  BOOST_TEST(a.det.degenerate);
  BOOST_TEST(a.det.factors.empty());
}

BOOST_AUTO_TEST_CASE(redundant_arm_gives_common_factors_of_maximal_minors) {
  // Planar 3R in the plane (vx vy): 2 x 3, minors l1 l2 s2, l2 l3 s3, l1 l3 s23 ... no common
  // factor.
  auto a = analyse(
      manipulators::parse_dh("name: planar 3R\nconvention: standard\njoints:\n  - {type: R, a: 1}\n"
                             "  - {type: R, a: 1}\n  - {type: R, a: 1}\ntask: planar-position\n",
                             "p3.yaml"));
  BOOST_TEST(!a.det.square);
  BOOST_TEST(a.det.minors.size() == 3u);
  BOOST_TEST(a.det.factors.empty());
  check_numeric(a, 10);
  // A common factor: a 2R planar arm carrying a third joint on a zero-length link: every 2x2 minor
  // of the 2 x 3 positional Jacobian contains sin(q2) ... joint 3 adds nothing to vx, vy.
  auto b = analyse(manipulators::parse_dh(
      "name: 2R plus roll\nconvention: standard\njoints:\n  - {type: R, a: 1}\n"
      "  - {type: R, a: 1}\n  - {type: R}\ntask: planar-position\n",
      "rr0.yaml"));
  BOOST_TEST(!b.det.square);
  check_numeric(b, 10);
  check_factors(b, {{"sin(q2)", 1}});
}

BOOST_AUTO_TEST_CASE(every_catalogue_arm_matches_the_numeric_jacobian) {
  for (const manipulators::CatalogueEntry& e : manipulators::catalogue()) {
    AnalysedArm a = analyse(manipulators::builtin(e.name));
    BOOST_TEST_CONTEXT(e.name) {
      check_product(a);
      if (std::all_of(a.chain->parameters.begin(), a.chain->parameters.end(),
                      [](const manipulators::Parameter& p) { return p.value.has_value(); }))
        check_numeric(a, 20);
      for (const auto& f : a.det.factors) BOOST_TEST(!f.joints.empty());
    }
  }
}

BOOST_AUTO_TEST_CASE(paul_and_craig_puma_give_the_same_factors) {
  AnalysedArm paul = analyse(manipulators::builtin("puma560")),
              craig = analyse(manipulators::builtin("puma560-craig"));
  BOOST_TEST_REQUIRE(paul.det.factors.size() == 3u);
  BOOST_TEST_REQUIRE(craig.det.factors.size() == 3u);
  // Craig's joint angles differ by constant offsets (q1 + pi, q2 + pi): compare the zero sets
  // numerically, each Paul factor against the Craig factor with the same joints.
  std::mt19937_64 rng(3);
  for (const auto& f : paul.det.factors) {
    const auto g = std::find_if(craig.det.factors.begin(), craig.det.factors.end(),
                                [&](const auto& h) { return h.joints == f.joints; });
    BOOST_TEST_REQUIRE((g != craig.det.factors.end()),
                       "no Craig factor in the joints of " << f.expression);
    BOOST_TEST(g->multiplicity == f.multiplicity);
  }
  for (int k = 0; k < 20; ++k) {
    std::vector<double> q = random_configuration(*paul.chain, rng), qc = q;
    qc[0] -= M_PI;  // q_craig = q_paul + (pi, pi, 0, ...) per the catalogue description, inverted
    qc[1] -= M_PI;
    const double dp = evaluate(paul.det.determinant, numeric_point(paul, q));
    const double dc = evaluate(craig.det.determinant, numeric_point(craig, qc));
    BOOST_TEST(std::abs(std::abs(dp) - std::abs(dc)) <= 1e-12 * (1 + std::abs(dp)));
  }
}

namespace {

/// A random DH table as a DH file: both conventions, R and P joints, twists 0, +-pi/2, pi and
/// atan(3/4)-type angles, zero lengths drawn on purpose, some lengths as named parameters: L with a
/// value, M without one (purely symbolic: the exact checks only).
std::string random_arm(std::mt19937_64& rng, int joints) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  static const char* twists[] = {"0", "pi/2", "-pi/2", "pi", "atan(3/4)", "-atan(5/12)"};
  static const char* lengths[] = {"0", "0", "1/2", "3/10", "-2/5", "L", "M"};
  std::string yaml = "name: random\nconvention: " + std::string(pick(2) ? "standard" : "modified") +
                     "\nparameters: {L: 0.35, M: ~}\njoints:\n";
  for (int j = 0; j < joints; ++j) {
    const bool prismatic = pick(5) == 0;
    yaml += "  - {type: " + std::string(prismatic ? "P" : "R") + ", a: " + lengths[pick(7)] +
            ", alpha: " + twists[pick(6)] +
            (prismatic ? ", theta: " + std::string(twists[pick(4)])
                       : ", d: " + std::string(lengths[pick(7)])) +
            (prismatic ? ", limits: [0.2, 1.2]" : "") + "}\n";
  }
  return yaml;
}

/// Seed and count from the command line: test_singularity_functions -- --seed S --count N.
std::pair<unsigned, int> seed_and_count() {
  unsigned seed = 1;
  int count = 200;
  const auto& suite = boost::unit_test::framework::master_test_suite();
  for (int i = 1; i + 1 < suite.argc; ++i) {
    if (std::string(suite.argv[i]) == "--seed")
      seed = static_cast<unsigned>(std::stoul(suite.argv[i + 1]));
    if (std::string(suite.argv[i]) == "--count") count = std::stoi(suite.argv[i + 1]);
  }
  return {seed, count};
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_dh_tables_factor_exactly_and_match_the_numeric_jacobian) {
  const auto [seed, count] = seed_and_count();
  std::mt19937_64 rng(seed);
  for (int k = 0; k < count; ++k) {
    const int joints = 2 + static_cast<int>(rng() % 3);  // 2 .. 4 joints
    const std::string yaml = random_arm(rng, joints) + (joints == 3 ? "task: position\n" : "");
    BOOST_TEST_CONTEXT("seed " << seed << ", arm " << k << ":\n" << yaml) {
      manipulators::Chain chain;
      try {
        chain = manipulators::parse_dh(yaml, "random.yaml");
      } catch (const InputError& e) {
        BOOST_FAIL("generated arm does not parse: " << e.what());
      }
      if (joints != 3)
        chain.task = joints == 2 ? named_task("planar-position") : named_task("position");
      AnalysedArm a = analyse(std::move(chain));
      check_product(a);
      if (yaml.find(": M") == std::string::npos)
        check_numeric(a, 6, seed + static_cast<unsigned>(k));
    }
  }
}

BOOST_AUTO_TEST_CASE(rational_angles_plus_multiples_of_pi_are_exact_numbers) {
  // Regression: cos(pi + atan(3/4)) is left unevaluated by GiNaC and used to become a pair.
  auto a =
      arm("name: t\nconvention: standard\njoints:\n  - {type: R, a: 1, alpha: pi+atan(3/4)}\n"
          "  - {type: R, a: 1, alpha: pi/2-atan(5/12)}\n  - {type: R, a: 1}\ntask: position\n");
  for (const auto& t : a.ring->trig_variables())
    BOOST_TEST(t.joint >= 0, "constant pair for " << t.angle);
}

BOOST_AUTO_TEST_CASE(compact_angles_takes_the_same_form_over_flint_and_over_ginac) {
  // compact_angles works in FLINT on polynomials over Q and with GiNaC's subs and expand on the
  // rest: e and sqrt(2) e must get the same run and form. The inputs are random sums of
  // products of compound-angle terms, expanded, so that a rewrite often wins.
  AnalysedArm a = analyse(manipulators::parse_dh(
      "name: two runs\nconvention: standard\nparameters: {a2: 0.4, d4: 0.3}\njoints:\n"
      "  - {type: R, alpha: pi/2}\n  - {type: R, a: a2}\n  - {type: R, alpha: -pi/2}\n"
      "  - {type: P, alpha: pi/2}\n  - {type: R, d: d4, alpha: -pi/2}\n  - {type: R}\n"
      "  - {type: R}\n",
      "test.yaml"));
  const std::vector<std::pair<int, int>> runs{{1, 3}, {5, 7}};  // revolute q1..q3, q5..q7
  std::mt19937_64 rng(11);
  const auto angle = [&] {
    const auto [lo, hi] = runs[rng() % 2];
    const int first = lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1));
    const int last = first + static_cast<int>(rng() % static_cast<unsigned>(hi - first + 1));
    std::string out = std::string(rng() % 2 ? "cos(" : "sin(") + "q" + std::to_string(first);
    for (int j = first + 1; j <= last; ++j) out += "+q" + std::to_string(j);
    return out + ")";
  };
  const GiNaC::ex root2 = GiNaC::sqrt(GiNaC::ex(2));
  int shortened = 0;
  for (int k = 0; k < 60; ++k) {
    std::string text = "0";
    for (int t = 0, terms = 1 + static_cast<int>(rng() % 4); t < terms; ++t) {
      text += " + " + std::to_string(static_cast<int>(rng() % 7) - 3) + (rng() % 2 ? "*a2" : "");
      for (int f = 0, factors = 1 + static_cast<int>(rng() % 3); f < factors; ++f)
        text += "*" + angle();
    }
    const GiNaC::ex e = ring_element(a, text);
    const GiNaC::ex flint = symbolic::compact_angles(e, *a.ring);
    const GiNaC::ex ginac = symbolic::compact_angles((root2 * e).expand(), *a.ring);
    BOOST_TEST_CONTEXT(text << " -> " << flint) {
      BOOST_TEST((symbolic::expand_compound_angles(flint, *a.ring) - e).is_zero());
      BOOST_TEST((ginac - root2 * flint).expand().is_zero(), ginac);
      BOOST_TEST(symbolic::term_count(ginac) == symbolic::term_count(flint));
    }
    if (symbolic::term_count(flint) < symbolic::term_count(e)) ++shortened;
  }
  BOOST_TEST(shortened >= 20, shortened << " of 60 inputs got a compound form");
}
