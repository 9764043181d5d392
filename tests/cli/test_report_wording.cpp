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
