// What the reports and `check` say to a first-time user: each FAIL line names its real reason, the
// genericity advice names the real obstacle, degenerate conditions false at the design's values
// are not printed as assumptions, and units are the input's own.
#define BOOST_TEST_MODULE report_wording
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/test_support.hpp"

using namespace singscope::test;

namespace {

const std::string exe = quoted(SINGSCOPE_EXE);

SplitResult run_singscope(const std::string& args, const ScratchDir& dir) {
  return run_split(exe + " " + args, dir.path());
}

}  // namespace

// det J of a SCARA whose prismatic joint moves along the axis the second joint's twist made
// horizontal is identically zero: `check --require generic` says so, not that the arm is of the
// wrong shape.
BOOST_AUTO_TEST_CASE(check_generic_on_a_degenerate_arm_names_det_j_identically_zero) {
  ScratchDir dir("singscope-wording-degenerate");
  write_file(dir.path() / "scara.yaml",
             "name: degenerate SCARA\nconvention: standard\nparameters: {L1: 0.325, L2: 0.275}\n"
             "joints:\n  - {type: R, a: L1, d: 0.38}\n  - {type: R, a: 0, alpha: 180deg}\n"
             "  - {type: P}\n");
  const SplitResult r = run_singscope(
      "check " + quoted(dir.path() / "scara.yaml") + " --require generic --no-numeric", dir);
  BOOST_TEST(r.status == 1, r.err);
  BOOST_TEST(r.out.find("FAIL generic: det J is identically zero") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("3-joint arm") == std::string::npos, r.out);
}

// A limit that stops the analysis before any genericity verdict is named as the reason. Where the
// run stops depends on the machine's speed: a run ended by the watchdog writes no FAIL line.
BOOST_AUTO_TEST_CASE(check_generic_stopped_by_the_timeout_names_the_limit) {
  ScratchDir dir("singscope-wording-timeout");
  const SplitResult r =
      run_singscope("check panda --require generic --no-numeric --timeout 0.001", dir);
  BOOST_TEST(r.status == 3, r.err);
  if (r.out.find("FAIL generic") != std::string::npos) {
    BOOST_TEST(r.out.find("FAIL generic: the analysis stopped at a limit") != std::string::npos,
               r.out);
    BOOST_TEST(r.out.find("3-joint arm") == std::string::npos, r.out);
  }
}

// singscope keeps the file's length unit (an arm in millimetres stays in millimetres), so the
// generated headers and the --thresholds text say so instead of "metres and radians", and say
// that a condition number depends on the length unit.
BOOST_AUTO_TEST_CASE(units_are_the_input_s_own_in_codegen_and_thresholds) {
  ScratchDir dir("singscope-wording-units");
  for (const std::string lang : {"cpp", "c"}) {
    const SplitResult r = run_singscope("codegen elbow --lang " + lang, dir);
    BOOST_TEST_REQUIRE(r.status == 0, r.err);
    BOOST_TEST(r.out.find("metres and radians") == std::string::npos);
    BOOST_TEST(r.out.find("lengths in the arm file's own unit") != std::string::npos);
    BOOST_TEST(r.out.find("depends on the length") != std::string::npos);
  }
  const SplitResult nonsquare = run_singscope("codegen panda", dir);
  BOOST_TEST_REQUIRE(nonsquare.status == 0, nonsquare.err);
  BOOST_TEST(nonsquare.out.find("Units mix metres") == std::string::npos);
  for (const std::string format : {"text", "md", "tex", "json"}) {
    const SplitResult r =
        run_singscope("analyze elbow --no-numeric --thresholds --format " + format, dir);
    BOOST_TEST_REQUIRE(r.status == 0, r.err);
    BOOST_TEST_CONTEXT(format) {
      BOOST_TEST(r.out.find("metres and radians") == std::string::npos);
      BOOST_TEST(r.out.find("depends on the length unit") != std::string::npos);
    }
  }
}

namespace {

nlohmann::json analyze_json(const std::string& yaml, const ScratchDir& dir) {
  write_file(dir.path() / "arm.yaml", yaml);
  const SplitResult r = run_singscope(
      "analyze " + quoted(dir.path() / "arm.yaml") + " --no-numeric --format json", dir);
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  return nlohmann::json::parse(r.out);
}

std::string analyze_text(const std::string& yaml, const ScratchDir& dir) {
  write_file(dir.path() / "arm.yaml", yaml);
  const SplitResult r =
      run_singscope("analyze " + quoted(dir.path() / "arm.yaml") + " --no-numeric", dir);
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  return r.out;
}

/// The RRP arm with a tool roll of the review, lengths in millimetres; `values` false leaves L1
/// and L2 free.
std::string rrpr(bool values) {
  return std::string("name: RRP+roll\nconvention: standard\nparameters: ") +
         (values ? "{L1: 400, L2: 250}" : "{L1: ~, L2: ~}") +
         "\njoints:\n  - {type: R, a: L1, d: 300}\n  - {type: R, a: L2, alpha: 180deg}\n"
         "  - {type: P, d: 0, limits: [0, 200]}\n  - {type: R, d: 80, theta: 0.3}\n";
}

}  // namespace

// A decimal twist (1.0472 rad) has a transcendental cosine; a length divided by its sine makes det
// J no polynomial over Q. The verdict says that, and that an exact angle (60deg) is the fix, not
// "give rational values", which the input already is.
BOOST_AUTO_TEST_CASE(undecided_by_a_decimal_twist_names_the_angle_and_the_fix) {
  ScratchDir dir("singscope-wording-twist");
  const auto j = analyze_json(
      "name: decimal twist in a length\nconvention: standard\njoints:\n"
      "  - {type: R, alpha: 1.0472, d: 0.2}\n"
      "  - {type: R, a: \"0.1/sin(1.0472)\", alpha: 1.0472, d: 0.1}\n  - {type: R, a: 0.25}\n",
      dir);
  BOOST_TEST_REQUIRE(j["genericity"].size() == 1u);
  const std::string method = j["genericity"][0]["method"];
  BOOST_TEST(j["genericity"][0]["verdict"] == "undecided");
  BOOST_TEST(method.find("decimals are exact") == std::string::npos, method);
  BOOST_TEST(method.find("det J divides by sin(1309/1250)") != std::string::npos, method);
  BOOST_TEST(
      method.find("the angle 1.0472 rad has no algebraic cosine and sine") != std::string::npos,
      method);
  BOOST_TEST(method.find("such as 60deg") != std::string::npos, method);
}

// The family's degenerate cases L1 = 0 and L2 = 0 are false at L1 = 400, L2 = 250 (exact
// substitution): the JSON lists them in degenerate_if_false_at_values (degenerate_if unchanged),
// and the text report does not print them as assumptions. With L1 and L2 free they stay.
BOOST_AUTO_TEST_CASE(degenerate_conditions_false_at_the_values_are_not_printed) {
  ScratchDir dir("singscope-wording-degenerate-if");
  const auto j = analyze_json(rrpr(true), dir);
  BOOST_TEST_REQUIRE(j["genericity"].size() == 1u);
  const auto& g = j["genericity"][0];
  const std::vector<std::string> both{"L1 = 0", "L2 = 0"};
  BOOST_TEST(g["degenerate_if"].get<std::vector<std::string>>() == both, g["degenerate_if"].dump());
  BOOST_TEST(g["degenerate_if_false_at_values"].get<std::vector<std::string>>() == both);
  BOOST_TEST(analyze_text(rrpr(true), dir).find("assuming not") == std::string::npos);
  const auto family = analyze_json(rrpr(false), dir);
  BOOST_TEST(!family["genericity"][0].contains("degenerate_if_false_at_values"));
  BOOST_TEST(analyze_text(rrpr(false), dir).find("assuming not: L1 = 0; L2 = 0 (degenerate)") !=
             std::string::npos);
}

// A decimal twist kept as a named constant: the family's case sin(0.5236) = 0 is false at the
// design's angle, proved by an outward-rounded enclosure of sin(1309/2500).
BOOST_AUTO_TEST_CASE(degenerate_condition_on_a_transcendental_angle_is_excluded_by_enclosure) {
  ScratchDir dir("singscope-wording-tilt");
  const std::string tilt =
      "name: tilted 3R\nconvention: standard\njoints:\n  - {type: R, alpha: 0.5236, d: 0.2}\n"
      "  - {type: R, a: 0.35, alpha: 0.7854}\n  - {type: R, a: 0.25}\n";
  const auto j = analyze_json(tilt, dir);
  BOOST_TEST_REQUIRE(j["genericity"].size() == 1u);
  const auto& g = j["genericity"][0];
  BOOST_TEST(g["degenerate_if"].dump() == R"(["sin(1309/2500) = 0"])");
  BOOST_TEST(g["degenerate_if_false_at_values"].dump() == R"(["sin(1309/2500) = 0"])");
  BOOST_TEST(analyze_text(tilt, dir).find("assuming not") == std::string::npos);
}
