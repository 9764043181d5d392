// DH files (docs/dh-files.md): what a valid file becomes, every error path with its line:column,
// and that no input, however malformed, escapes as anything but an InputError.
#define BOOST_TEST_MODULE dh_file
#include <boost/test/unit_test.hpp>
#include <cstdio>
#include <fstream>
#include <random>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/manipulators/symbols.hpp"
#include "singscope/manipulators/to_numeric.hpp"
#include "singscope/vocabulary/errors.hpp"
#include "tests/support/numeric_reference.hpp"

using namespace singscope;

namespace {

std::vector<Diagnostic> diagnostics_of(const std::string& text) {
  try {
    manipulators::parse_dh(text, "arm.yaml");
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  BOOST_FAIL("no error for:\n" << text);
  return {};
}

/// Some diagnostic of `text` is at line:col and contains `message`.
void check_error(const std::string& text, int line, int col, const std::string& message) {
  const auto ds = diagnostics_of(text);
  std::string all;
  for (const auto& d : ds) all += d.format() + '\n';
  BOOST_TEST_INFO("diagnostics:\n" << all);
  const bool found = std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) {
    return d.where.line == line && d.where.column == col &&
           d.message.find(message) != std::string::npos && d.where.file == "arm.yaml";
  });
  BOOST_TEST(found, "expected arm.yaml:" << line << ":" << col << " ... " << message);
}

const std::string head = "name: arm\nconvention: standard\n";

}  // namespace

BOOST_AUTO_TEST_CASE(a_valid_file_and_its_defaults) {
  const manipulators::Chain c = manipulators::parse_dh(
      "name: PUMA 560\n"
      "description: test arm\n"
      "source: here\n"
      "convention: standard\n"
      "parameters:\n"
      "  a2: 0.4318\n"
      "  L: ~\n"
      "  M:\n"
      "joints:\n"
      "  - {type: R, alpha: 90deg}\n"
      "  - {type: P, a: a2, theta: \"atan(3/4)\", name: s}\n"
      "  - type: R\n"
      "    d: L*M\n"
      "    limits: [-pi/2, 1.5]\n"
      "tool: {d: 0.1}\n"
      "task: [vx, vy, wz]\n",
      "arm.yaml");
  BOOST_TEST(c.name == "PUMA 560");
  BOOST_TEST(c.description == "test arm");
  BOOST_TEST(c.source == "here");
  BOOST_TEST(c.size() == 3u);
  BOOST_REQUIRE(c.parameters.size() == 3u);
  BOOST_TEST(c.parameters[0].value->is_equal(GiNaC::numeric(2159, 5000)));
  BOOST_TEST(!c.parameters[1].value.has_value());
  BOOST_TEST(!c.parameters[2].value.has_value());
  BOOST_TEST(c.parameters[0].where.line == 6);
  BOOST_TEST(c.joints[0].variable == "q1");
  BOOST_TEST(c.joints[1].variable == "s");
  BOOST_TEST(c.joints[2].variable == "q3");
  BOOST_TEST(c.joints[0].dh.alpha.is_equal(GiNaC::Pi / 2));
  BOOST_TEST(GiNaC::ex(GiNaC::cos(c.joints[1].dh.theta)).is_equal(GiNaC::numeric(4, 5)));
  BOOST_TEST(c.joints[1].dh.a.is_equal(manipulators::symbol_named("a2")));
  BOOST_TEST(
      c.joints[2].dh.d.is_equal(manipulators::symbol_named("L") * manipulators::symbol_named("M")));
  BOOST_TEST(c.joints[0].limits.lo.is_equal(-GiNaC::Pi));
  BOOST_TEST(c.joints[1].limits.hi.is_equal(GiNaC::ex(1)));
  BOOST_TEST(c.joints[2].limits.hi.is_equal(GiNaC::numeric(3, 2)));
  BOOST_TEST((c.joints[1].type == JointType::prismatic));
  BOOST_TEST(c.joints[1].where.line == 11);
  BOOST_TEST(c.joints[1].where.column == 5);
  BOOST_REQUIRE(c.tool.has_value());
  BOOST_TEST(c.tool->d.is_equal(GiNaC::numeric(1, 10)));
  BOOST_REQUIRE(c.task.has_value());
  BOOST_TEST((*c.task == std::vector<TaskRow>{TaskRow::vx, TaskRow::vy, TaskRow::wz}));
}

BOOST_AUTO_TEST_CASE(modified_convention_named_tasks_and_quoted_scalars) {
  const manipulators::Chain c = manipulators::parse_dh(
      "name: 'x'\nconvention: \"modified\"\njoints:\n  - {type: \"R\", a: '1/2'}\ntask: "
      "position\nkind: serial\n");
  BOOST_TEST((c.convention == Convention::modified));
  BOOST_TEST(c.joints[0].dh.a.is_equal(GiNaC::numeric(1, 2)));
  BOOST_TEST((*c.task == std::vector<TaskRow>{TaskRow::vx, TaskRow::vy, TaskRow::vz}));
  BOOST_TEST(!manipulators::parse_dh(head + "joints: [{type: R}]\n").task.has_value());
}

BOOST_AUTO_TEST_CASE(yaml_syntax_errors) {
  check_error(head + "joints:\n  - {type: R, a: [1}\n", 4, 20, "invalid YAML");
  check_error("name: [\n", 2, 1, "invalid YAML");
  check_error("", 1, 1, "the file is empty");
  check_error("# only a comment\n", 1, 1, "the file is empty");
  check_error("just text\n", 1, 1, "the top level is 'just text'; expected a map");
  check_error("- 1\n- 2\n", 1, 1, "the top level is a list");
  check_error(head + "joints: [{type: R}]\n---\nname: b\n", 5, 1, "more than one YAML document");
  check_error(std::string(3000, '[') + "\n", 2, 1, "nested too deeply or malformed");
}

BOOST_AUTO_TEST_CASE(missing_required_keys) {
  check_error("convention: standard\njoints: [{type: R}]\n", 1, 1, "missing key 'name'");
  check_error("name: x\njoints: [{type: R}]\n", 1, 1, "missing key 'convention'");
  check_error(head, 1, 1, "missing key 'joints'");
  check_error(head + "joints:\n  - {a: 1}\n", 4, 5, "joint 1 has no type; expected type: R");
  check_error(head + "joints: []\n", 3, 9, "joints is empty");
  check_error(head + "joints:\n", 3, 1, "joints is nothing");
  check_error("name: ''\nconvention: standard\njoints: [{type: R}]\n", 1, 8, "name is empty");
}

BOOST_AUTO_TEST_CASE(wrong_types) {
  check_error("name: [a, b]\nconvention: standard\njoints: [{type: R}]\n", 1, 7,
              "name is a list; expected a single value");
  check_error(head + "joints: {type: R}\n", 3, 9, "joints is a map; expected a list");
  check_error(head + "joints:\n  - R\n", 4, 5, "joint 1 is 'R'; expected a map");
  check_error(head + "joints:\n  - {type: R, a: [1, 2]}\n", 4, 18,
              "joint 1 a is a list; expected an expression");
  check_error(head + "joints:\n  - {type: R, limits: [1, 2, 3]}\n", 4, 23,
              "limits is a list of 3 values; expected [lo, hi]");
  check_error(head + "joints:\n  - {type: R, limits: 5}\n", 4, 23, "expected [lo, hi]");
  check_error(head + "parameters: [a2]\njoints: [{type: R}]\n", 3, 13,
              "parameters is a list; expected a map");
  check_error(head + "parameters: {a2: [1]}\njoints: [{type: R}]\n", 3, 18,
              "parameter 'a2' is a list");
  check_error(head + "parameters: {2a: 1}\njoints: [{type: R}]\n", 3, 14,
              "invalid parameter name '2a'");
  check_error(head + "joints: [{type: R}]\ntool: 3\n", 4, 7, "tool is '3'; expected a map");
  check_error(head + "joints: [{type: R}]\ntask: {a: 1}\n", 4, 7, "task is a map");
  check_error(head + "joints:\n  - {type: [R]}\n", 4, 12, "joint 1 type is a list");
  check_error(head + "joints: [{type: R}]\nkind: parallel\n", 4, 7,
              "kind 'parallel' is not supported");
  check_error(head + "joints: [{type: R}]\n? [a]\n: 1\n", 4, 3, "a key of the DH file is a list");
}

BOOST_AUTO_TEST_CASE(unknown_keys_suggest_the_right_one) {
  check_error(head + "jionts: [{type: R}]\n", 3, 1,
              "unknown key 'jionts' in the DH file; expected name, convention");
  check_error(head + "jionts: [{type: R}]\n", 3, 1, "did you mean 'joints'?");
  check_error(head + "joints:\n  - {type: R, apha: 1}\n", 4, 15, "did you mean 'alpha'?");
  // two letters swapped count as one edit
  check_error(head + "joints:\n  - {type: R, alpah: 1}\n", 4, 15,
              "unknown key 'alpah' in joint 1; expected");
  check_error(head + "joints:\n  - {type: R, alpah: 1}\n", 4, 15, "did you mean 'alpha'?");
  check_error(head + "joints: [{type: R}]\ntool: {tehta: 1}\n", 4, 8, "did you mean 'theta'?");
  check_error(head + "joints:\n  - {type: R, limit: [0, 1]}\n", 4, 15, "did you mean 'limits'?");
  check_error(head + "joints: [{type: R}]\ntool: {dd: 1}\n", 4, 8, "unknown key 'dd' in the tool");
  check_error("name: x\nconvention: standrd\njoints: [{type: R}]\n", 2, 13,
              "did you mean 'standard'?");
  check_error(head + "joints: [{type: r}]\n", 3, 17,
              "unknown type 'r'; expected R (revolute) or P (prismatic); did you mean 'R'?");
  check_error(head + "joints: [{type: X}]\n", 3, 17,
              "unknown type 'X'; expected R (revolute) or P (prismatic)");
  check_error(head + "joints: [{type: R}]\ntask: positon\n", 4, 7, "did you mean 'position'?");
  check_error(head + "joints: [{type: R}]\ntask: [vx, vq]\n", 4, 12, "unknown task row 'vq'");
  check_error(head + "joints: [{type: R}]\ntask: [vx, vx]\n", 4, 12, "given twice");
}

BOOST_AUTO_TEST_CASE(duplicate_keys_are_errors) {
  check_error(head + "joints: [{type: R}]\nname: again\n", 4, 1,
              "duplicate key 'name' in the DH file (first given at line 1)");
  check_error(head + "joints:\n  - {type: R, a: 1, a: 2}\n", 4, 21, "duplicate key 'a' in joint 1");
  check_error(head + "parameters:\n  a2: 1\n  a2: 2\njoints: [{type: R}]\n", 5, 3,
              "duplicate parameter 'a2'");
}

BOOST_AUTO_TEST_CASE(unknown_symbols_point_at_the_character) {
  const std::string p = head + "parameters: {a2: 0.4318, d4: ~}\n";
  check_error(p + "joints:\n  - {type: R, a: 2*a22}\n", 5, 20, "unknown name 'a22'");
  check_error(p + "joints:\n  - {type: R, a: 2*a22}\n", 5, 20, "did you mean 'a2'?");
  // inside quotes the column still points at the name
  check_error(p + "joints:\n  - {type: R, a: \"2*a22\"}\n", 5, 21, "unknown name 'a22'");
  check_error(p + "joints:\n  - type: R\n    d: 'dd4 + 1'\n", 6, 9, "did you mean 'd4'?");
  check_error(p + "joints:\n  - {type: R, theta: q1}\n", 5, 22, "unknown name 'q1'");
  check_error(head + "parameters: {a: 1, b: a}\njoints: [{type: R}]\n", 3, 23,
              "parameter 'b': unknown name 'a'");
  check_error(head + "joints:\n  - {type: R, limits: [0, L]}\n", 4, 27,
              "joint 1 upper limit: unknown name 'L'");
}

BOOST_AUTO_TEST_CASE(joint_variable_names) {
  const std::string p = head + "parameters: {q2: 1}\n";
  check_error(p + "joints:\n  - {type: R}\n  - {type: R}\n", 6, 5,
              "joint 2 variable 'q2' clashes with the parameter");
  check_error(head + "parameters: {t: 1}\njoints:\n  - {type: R, name: t}\n", 5, 21,
              "clashes with the parameter");
  check_error(head + "joints:\n  - {type: R, name: q2}\n  - {type: R}\n", 5, 5,
              "already the variable of a joint at line 4");
  check_error(head + "joints:\n  - {type: R, name: 'q 1'}\n", 4, 22, "not a valid variable name");
  check_error(head + "joints:\n  - {type: R, name: pi}\n", 4, 21, "not a reserved word");
  check_error(head + "parameters: {sin: 1}\njoints: [{type: R}]\n", 3, 14, "'sin' is reserved");
}

BOOST_AUTO_TEST_CASE(numbers_and_expressions) {
  check_error(head + "joints:\n  - {type: R, a: 1e99}\n", 4, 18, "too large");
  check_error(head + "joints:\n  - {type: R, d: 2^1000}\n", 4, 20, "exponent too large");
  check_error(head + "joints:\n  - {type: R, d: '1/(1-1)'}\n", 4, 21, "division by zero");
  check_error(head + "joints:\n  - {type: R, alpha: 'sqrt(-1)'}\n", 4, 23, "not a real number");
  check_error(head + "joints:\n  - {type: R, alpha: pi/}\n", 4, 25, "unexpected end");
  check_error(head + "joints:\n  - {type: R, alpha: .nan}\n", 4, 22, "unexpected '.'");
  check_error(head + "joints:\n  - {type: R, alpha: .inf}\n", 4, 22, "unexpected '.'");
  check_error(head + "joints:\n  - {type: R, a: true}\n", 4, 18, "unknown name 'true'");
  check_error(head + "joints:\n  - {type: R, a: ~}\n", 4, 15, "joint 1 a is nothing (null)");
  check_error(head + "parameters: {a2: 1e13}\njoints: [{type: R}]\n", 3, 18, "too large");
}

BOOST_AUTO_TEST_CASE(limits) {
  check_error(head + "joints:\n  - {type: R, limits: [1, 0]}\n", 4, 23,
              "limits [1, 0] are empty; expected [lo, hi] with lo < hi");
  check_error(head + "joints:\n  - {type: P, limits: [1, 1]}\n", 4, 23, "are empty");
  check_error(head + "joints:\n  - {type: R, limits: [pi, 3]}\n", 4, 23, "are empty");
}

BOOST_AUTO_TEST_CASE(too_many_joints) {
  std::string text = head + "joints:\n";
  for (std::size_t i = 0; i < manipulators::max_joints; ++i) text += "  - {type: R}\n";
  BOOST_TEST(manipulators::parse_dh(text).size() == manipulators::max_joints);
  text += "  - {type: R}\n";
  check_error(text, 4, 3, "too many joints (17); expected at most 16");
}

BOOST_AUTO_TEST_CASE(several_problems_are_reported_together) {
  const auto ds = diagnostics_of(
      "name: x\nconvention: standrd\njoints:\n  - {type: X, apha: 1}\n  - {type: R, a: b}\n");
  BOOST_TEST(ds.size() == 4u);
  BOOST_TEST(ds[0].where.line == 2);  // sorted by position
  BOOST_TEST(ds.back().where.line == 5);
  BOOST_TEST(ds[0].format().starts_with("arm.yaml:2:13: error: unknown convention"));
}

BOOST_AUTO_TEST_CASE(round_trip_of_a_file_with_everything) {
  const manipulators::Chain c = manipulators::parse_dh(
      "name: 'odd: name \"quoted\"'\nconvention: modified\nparameters: {L: ~, t: 30deg}\n"
      "joints:\n  - {type: R, a: L, alpha: 'atan2(1, 2)', theta: t}\n  - {type: P, name: z, "
      "limits: [0, 2]}\n"
      "tool: {a: 0.5, theta: -pi/2}\ntask: [vx, wz]\n");
  const std::string text = manipulators::to_dh_file(c);
  BOOST_TEST_INFO(text);
  BOOST_TEST(manipulators::same_model(manipulators::parse_dh(text), c));
}

BOOST_AUTO_TEST_CASE(round_trip_of_every_catalogue_arm) {
  for (const manipulators::CatalogueEntry& e : manipulators::catalogue()) {
    const manipulators::Chain c = manipulators::builtin(e.name);
    const std::string text = manipulators::to_dh_file(c);
    BOOST_TEST_INFO(e.name << ":\n" << text);
    const manipulators::Chain back = manipulators::parse_dh(text, "round-trip");
    BOOST_TEST(manipulators::same_model(back, c));
    BOOST_TEST(back.description == c.description);
    BOOST_TEST(back.source == c.source);
    BOOST_TEST(manipulators::to_dh_file(back) == text);
  }
}

// Seeded mutations of real files (bytes replaced, deleted, duplicated, truncated): every one either
// parses or raises InputError. Any other exception, or a crash, fails the test.
BOOST_AUTO_TEST_CASE(mutated_files_never_escape_as_anything_but_input_errors) {
  std::mt19937 rng(20240611);
  const std::string alphabet = "{}[]:,-'\"#&*!|>%@`~ \n\t0123456789.eE+-*/^()abcdpiqRPdeg\x01\xff";
  int parsed = 0, rejected = 0;
  for (const manipulators::CatalogueEntry& e : manipulators::catalogue()) {
    for (int round = 0; round < 60; ++round) {
      std::string text(e.yaml);
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < edits && !text.empty(); ++k) {
        const std::size_t at = rng() % text.size();
        switch (rng() % 4) {
          case 0:
            text[at] = alphabet[rng() % alphabet.size()];
            break;
          case 1:
            text.erase(at, 1 + rng() % 8);
            break;
          case 2:
            text.insert(at, text.substr(at, 1 + rng() % 20));
            break;
          default:
            text.resize(at);
            break;
        }
      }
      try {
        manipulators::parse_dh(text, "mutant");
        ++parsed;
      } catch (const InputError& err) {
        BOOST_TEST(!err.diagnostics().empty());
        for (const auto& d : err.diagnostics()) BOOST_TEST(d.where.line >= 1);
        ++rejected;
      }
    }
  }
  BOOST_TEST(rejected > 0);
  BOOST_TEST(parsed > 0);
}

BOOST_AUTO_TEST_CASE(files_on_disk) {
  BOOST_CHECK_THROW(manipulators::load_dh_file("/nonexistent/dir/arm.yaml"), InputError);
  const std::string big = "/tmp/singscope-test-big.yaml";
  {
    std::ofstream out(big);
    out << head << "joints: [{type: R}]\n" << std::string(manipulators::max_dh_file_bytes, '#');
  }
  BOOST_CHECK_THROW(manipulators::load_dh_file(big), LimitError);
  std::remove(big.c_str());
}

BOOST_AUTO_TEST_CASE(decimal_angles_copied_from_manuals_snap_to_quarter_turns) {
  const std::string text =
      "name: manual\nconvention: standard\njoints:\n"
      "  - {type: R, alpha: 1.5708, d: 0.3}\n"
      "  - {type: R, a: 0.4, theta: -1.5708, alpha: 0.3}\n"
      "  - {type: R, a: 0.3, alpha: pi/3}\n";
  const manipulators::Chain c = manipulators::parse_dh(text, "manual.yaml");
  BOOST_TEST((c.joints[0].dh.alpha - GiNaC::Pi / 2).is_zero());
  BOOST_TEST((c.joints[1].dh.theta + GiNaC::Pi / 2).is_zero());
  BOOST_TEST(
      (c.joints[1].dh.alpha - GiNaC::numeric(3, 10)).is_zero());  // not near pi/4: as written
  BOOST_TEST((c.joints[2].dh.alpha - GiNaC::Pi / 3).is_zero());   // exact already
  BOOST_REQUIRE(c.assumptions.size() == 2u);
  BOOST_TEST(c.assumptions[0].rfind("manual.yaml:4:", 0) == 0, c.assumptions[0]);
  BOOST_TEST(c.assumptions[0].find("alpha 1.5708 taken as pi/2 exactly") != std::string::npos,
             c.assumptions[0]);
  BOOST_TEST(c.assumptions[1].find("theta -1.5708 taken as -pi/2 exactly") != std::string::npos,
             c.assumptions[1]);
  const manipulators::Chain w =
      manipulators::parse_dh(text, "manual.yaml", manipulators::AngleReading{true, 1e-3});
  BOOST_TEST((w.joints[0].dh.alpha - GiNaC::numeric(3927, 2500)).is_zero());
  BOOST_TEST(w.assumptions.empty());
}

namespace {

/// The assumption of `c` that contains `part`, or "" (with a test failure listing them all).
std::string assumption_with(const manipulators::Chain& c, const std::string& part) {
  for (const std::string& a : c.assumptions)
    if (a.find(part) != std::string::npos) return a;
  std::string all;
  for (const std::string& a : c.assumptions) all += "  " + a + "\n";
  BOOST_ERROR("no assumption contains '" << part << "'; they are:\n" << all);
  return "";
}

}  // namespace

BOOST_AUTO_TEST_CASE(degrees_written_without_deg_are_radians_with_a_warning) {
  const std::string text =
      "name: units\nconvention: standard\njoints:\n"
      "  - {type: R, alpha: 90, d: 0.3, limits: [-170, 170]}\n"
      "  - {type: R, a: 0.4, theta: 180}\n"
      "  - {type: R, a: 0.3, alpha: -90}\n"
      "  - {type: P, theta: 200, limits: [0, 300]}\n";
  const manipulators::Chain c = manipulators::parse_dh(text, "u.yaml");
  // Valid input: the values stay radians, exactly as written.
  BOOST_TEST((c.joints[0].dh.alpha - 90).is_zero());
  BOOST_TEST((c.joints[0].limits.hi - 170).is_zero());
  BOOST_TEST((c.joints[1].dh.theta - 180).is_zero());
  BOOST_TEST(assumption_with(c, "joint 1 alpha = 90 ") ==
             "u.yaml:4:22: joint 1 alpha = 90 is read in radians (5156.6 degrees); write 90deg "
             "if degrees were meant");
  BOOST_TEST(assumption_with(c, "joint 1 lower limit = -170 ").rfind("u.yaml:4:43: ", 0) == 0);
  BOOST_TEST(assumption_with(c, "joint 1 upper limit = 170 ").rfind("u.yaml:4:49: ", 0) == 0);
  BOOST_TEST(assumption_with(c, "joint 2 theta = 180 ").find("(10313.2 degrees); write 180deg") !=
             std::string::npos);
  BOOST_TEST(assumption_with(c, "joint 3 alpha = -90 ").find("write -90deg") != std::string::npos);
  BOOST_TEST(assumption_with(c, "joint 4 theta = 200 ").rfind("u.yaml:7:22: ", 0) == 0);
  // A prismatic joint's limits are lengths: 300 is no angle.
  BOOST_TEST(c.assumptions.size() == 6u);
  // The same sentences as warnings for stderr, in reading order.
  BOOST_REQUIRE(c.warnings.size() == 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    BOOST_TEST((c.warnings[i].severity == Severity::warning));
    BOOST_TEST(c.warnings[i].located() == c.assumptions[i]);
  }
  BOOST_TEST(c.warnings[0].format() ==
             "u.yaml:4:22: warning: joint 1 alpha = 90 is read in radians (5156.6 degrees); write "
             "90deg if degrees were meant");
}

BOOST_AUTO_TEST_CASE(radians_and_degrees_written_as_such_do_not_warn) {
  // Full turns as UR arms write them (6.2832, 6.28318530718), pi, deg and multiples of pi, and
  // angles below a full turn.
  const manipulators::Chain c = manipulators::parse_dh(
      "name: fine\nconvention: standard\njoints:\n"
      "  - {type: R, alpha: pi/2, limits: [-6.2832, 6.2832]}\n"
      "  - {type: R, alpha: 90deg, theta: 3*pi, limits: [-6.28318530718, 6.28318530718]}\n"
      "  - {type: R, alpha: -6.29, theta: 2.5, limits: [-360deg, 2*pi]}\n"
      "  - {type: R, alpha: 0.3}\n",
      "f.yaml");
  BOOST_TEST(c.assumptions.empty(), (c.assumptions.empty() ? "" : c.assumptions.front()));
  BOOST_TEST(c.warnings.empty());
}

BOOST_AUTO_TEST_CASE(decimals_near_sixths_of_a_turn_get_a_hint) {
  const std::string text =
      "name: tilt\nconvention: standard\njoints:\n"
      "  - {type: R, alpha: 0.5236, d: 0.2}\n"
      "  - {type: R, alpha: 1.0472, theta: 2.0944}\n"
      "  - {type: R, alpha: -0.5236, theta: 0.7854}\n"
      "  - {type: R, alpha: 30.0001deg, theta: pi/3}\n"
      "  - {type: R, alpha: 1.06, theta: 1.0}\n";
  const manipulators::Chain c = manipulators::parse_dh(text, "t.yaml");
  // Kept as written (the contract snaps multiples of pi/4 only).
  BOOST_TEST((c.joints[1].dh.alpha - GiNaC::numeric(1309, 1250)).is_zero());
  BOOST_TEST(assumption_with(c, "joint 2 alpha = 1.0472") ==
             "t.yaml:5:22: joint 2 alpha = 1.0472 is 2.4e-06 from pi/3; write 60deg (or pi/3) for "
             "an exact analysis (the cosine and sine of pi/3 are in Q(sqrt(3)))");
  BOOST_TEST(
      assumption_with(c, "joint 1 alpha = 0.5236").find("from pi/6; write 30deg (or pi/6)") !=
      std::string::npos);
  BOOST_TEST(assumption_with(c, "joint 2 theta = 2.0944").find("from 2*pi/3; write 120deg") !=
             std::string::npos);
  BOOST_TEST(assumption_with(c, "joint 3 alpha = -0.5236").find("write -30deg (or -pi/6)") !=
             std::string::npos);
  assumption_with(c, "joint 3 theta 0.7854 taken as pi/4 exactly");  // snapped, no hint
  // 30.0001deg, pi/3, 1.06 (0.013 from pi/3) and 1.0 give none.
  BOOST_TEST(c.assumptions.size() == 5u);
  BOOST_TEST(c.warnings.size() == 4u);
  for (const Diagnostic& d : c.warnings) BOOST_TEST((d.severity == Severity::note));
  // --angle-tolerance applies; --angles as-written keeps every decimal without a word.
  BOOST_TEST(manipulators::parse_dh(text, "t.yaml", manipulators::AngleReading{false, 1e-6})
                 .assumptions.empty());
  BOOST_TEST(manipulators::parse_dh(text, "t.yaml", manipulators::AngleReading{true, 1e-3})
                 .assumptions.empty());
}

BOOST_AUTO_TEST_CASE(an_undeclared_name_suggests_declaring_it) {
  check_error(head + "joints:\n  - {type: R, a: a4}\n", 4, 18,
              "unknown name 'a4'; expected a number or pi; if 'a4' is a parameter, declare it "
              "under parameters: (a4: 0.4, or a4: ~ to keep it symbolic)");
  // Limits take no parameters, so they do not suggest one.
  const auto ds = diagnostics_of(head + "joints:\n  - {type: R, limits: [-b, b]}\n");
  BOOST_REQUIRE(!ds.empty());
  for (const Diagnostic& d : ds)
    BOOST_TEST(d.message.find("declare") == std::string::npos, d.message);
}

BOOST_AUTO_TEST_CASE(the_snap_bound_holds_for_the_jacobian) {
  // The bound of snap_change_bound against J of the snapped and of the as-written table, both from
  // the independent numeric DH reference, at 200 random configurations.
  const std::string text =
      "name: manual\nconvention: standard\njoints:\n"
      "  - {type: R, alpha: 1.5708, d: 0.34}\n  - {type: R, a: 0.4, alpha: -0.786}\n"
      "  - {type: R, a: 0.3, theta: 3.141, alpha: 1.57}\n";
  const manipulators::Chain snapped = manipulators::parse_dh(text, "m.yaml"),
                            written = manipulators::parse_dh(
                                text, "m.yaml", manipulators::AngleReading{true, 1e-3});
  const auto bound = manipulators::snap_change_bound(snapped);
  BOOST_REQUIRE(bound.has_value());
  BOOST_TEST(bound->count == 4u);
  BOOST_TEST(!manipulators::snap_change_bound(written).has_value());
  auto rows = [](const manipulators::Chain& c) {
    std::vector<testing::DhNumbers> out;
    for (const manipulators::Joint& j : c.joints)
      out.push_back({false, manipulators::to_double(j.dh.a, c),
                     manipulators::to_double(j.dh.alpha, c), manipulators::to_double(j.dh.d, c),
                     manipulators::to_double(j.dh.theta, c)});
    return out;
  };
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.14, 3.14);
  double worst_linear = 0, worst_angular = 0;
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> q{angle(rng), angle(rng), angle(rng)};
    const Eigen::MatrixXd d = testing::dh_jacobian(rows(snapped), false, q) -
                              testing::dh_jacobian(rows(written), false, q);
    worst_linear = std::max(worst_linear, d.topRows(3).cwiseAbs().maxCoeff());
    worst_angular = std::max(worst_angular, d.bottomRows(3).cwiseAbs().maxCoeff());
  }
  BOOST_TEST(worst_angular <= bound->angular);
  BOOST_TEST(worst_linear <= bound->linear);
  BOOST_TEST(worst_angular > bound->angular / 20);  // and the bound is not vacuous
}
