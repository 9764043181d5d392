// Runs the built singscope program: list, --help, --version, and the exit codes and messages of
// bad input (docs/command-line.md: exit 2, `FILE:LINE:COL: error: ...` on stderr).
#define BOOST_TEST_MODULE cli
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/manipulators/parallel.hpp"

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

const std::filesystem::path scratch =
    std::filesystem::temp_directory_path() / ("singscope-test-cli-" + std::to_string(::getpid()));

/// Runs `singscope <args>` (args are passed through the shell as written), stdin from `input`.
Run run(const std::string& args, const std::string& input = "") {
  std::filesystem::create_directories(scratch);
  const auto in = scratch / "stdin", out = scratch / "stdout", err = scratch / "stderr";
  std::ofstream(in) << input;
  const std::string command = std::string("'") + SINGSCOPE_EXE + "' " + args + " <'" + in.string() +
                              "' >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string write_file(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(scratch);
  const auto path = scratch / name;
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace

BOOST_AUTO_TEST_CASE(list_shows_every_built_in_arm_in_aligned_columns) {
  const Run r = run("list");
  BOOST_TEST(r.code == 0);
  BOOST_TEST(r.err.empty());
  std::istringstream lines(r.out);
  std::size_t count = 0, description_column = 0;
  const std::size_t serial = singscope::manipulators::catalogue().size();
  for (std::string line; std::getline(lines, line); ++count) {
    if (count >= serial) {  // then the parallel mechanisms, in the same columns
      const auto& p = singscope::manipulators::parallel_catalogue().at(count - serial);
      BOOST_TEST(line.starts_with(p.name + " "), line);
      BOOST_TEST(line.ends_with("(parallel)"), line);
      continue;
    }
    const auto& e = singscope::manipulators::catalogue().at(count);
    BOOST_TEST(line.starts_with(e.name + " "), line);
    BOOST_TEST(line.ends_with(e.description), line);
    const std::size_t column = line.size() - e.description.size();
    if (count == 0) description_column = column;
    BOOST_TEST(column == description_column, line);
    std::ostringstream joints;  // (string + to_string trips a false -Wrestrict in GCC 12)
    joints << ' ' << e.joints << "  ";
    BOOST_TEST(line.find(joints.str()) != std::string::npos, line);
  }
  BOOST_TEST(count == serial + singscope::manipulators::parallel_catalogue().size());
}

BOOST_AUTO_TEST_CASE(help_and_version) {
  const Run help = run("--help");
  BOOST_TEST(help.code == 0);
  BOOST_TEST(help.out.find("list") != std::string::npos);
  // verbs appear when they work: every subcommand line of --help names a registered verb
  std::istringstream lines(help.out);
  bool in_subcommands = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("Subcommands:"))
      in_subcommands = true;
    else if (in_subcommands && line.starts_with("  ")) {
      const std::string verb = line.substr(2, line.find(' ', 2) - 2);
      BOOST_TEST(run(verb + " --help").code == 0, verb);
    }
  }
  BOOST_TEST(in_subcommands);
  BOOST_TEST(run("list --help").code == 0);
  const Run version = run("--version");
  BOOST_TEST(version.code == 0);
  BOOST_TEST(version.out.starts_with("singscope "));
  BOOST_TEST(run("").code == 0);
}

BOOST_AUTO_TEST_CASE(usage_errors_exit_2) {
  BOOST_TEST(run("frobnicate").code == 2);
  const Run verb = run("analyse puma560");
  BOOST_TEST(verb.code == 2);
  BOOST_TEST(verb.out.empty(), verb.out);
  BOOST_TEST(verb.err.find("error: unknown verb 'analyse'; expected one of analyze, check") !=
                 std::string::npos,
             verb.err);
  BOOST_TEST(verb.err.find("did you mean 'analyze'?") != std::string::npos, verb.err);
  BOOST_TEST(run("jacobain puma560").err.find("did you mean 'jacobian'?") != std::string::npos);
  BOOST_TEST(run("frobnicate").err.find("did you mean") == std::string::npos);
  BOOST_TEST(run("--no-such-option").code == 2);
  BOOST_TEST(run("list extra").code == 2);
}

BOOST_AUTO_TEST_CASE(option_mistakes_are_named_with_a_suggestion) {
  // One "error:" line per problem, a "did you mean" for a misspelt option or choice, and where
  // the options are listed; the value after an unknown option is not a second problem.
  const Run option = run("jacobian puma560 --fromat json");
  BOOST_TEST(option.code == 2);
  BOOST_TEST(option.err ==
                 "error: unknown option '--fromat' for jacobian; did you mean '--format'? "
                 "(singscope jacobian --help lists its options)\n",
             option.err);
  const Run two = run("jacobian puma560 extra --frme=3");
  BOOST_TEST(two.code == 2);
  BOOST_TEST(two.err.find("error: unexpected argument 'extra' for jacobian") != std::string::npos,
             two.err);
  BOOST_TEST(two.err.find("error: unknown option '--frme' for jacobian; did you mean '--frame'?") !=
                 std::string::npos,
             two.err);
  const Run choice = run("check puma560 --require genric");
  BOOST_TEST(choice.code == 2);
  BOOST_TEST(choice.err.find("error: --require: 'genric' is not one of generic, not-degenerate, "
                             "agreement or generic-within-limits; did you mean 'generic'?") !=
                 std::string::npos,
             choice.err);
  const Run missing = run("jacobian");
  BOOST_TEST(missing.code == 2);
  BOOST_TEST(missing.err.find("error: ROBOT is required") == 0u, missing.err);
  BOOST_TEST(run("--bogus").err.find("(singscope --help lists the verbs and options)") !=
             std::string::npos);
}

// The verbs that take ROBOT: every one must read the file the same way; these tests use jacobian
// (the cheapest) and the loop below checks that the others exist.
namespace {
std::string robot_verb() {
  const Run help = run("--help");
  for (const char* verb : {"jacobian", "analyze", "check", "sample"})
    BOOST_TEST(help.out.find(std::string("  ") + verb + " ") != std::string::npos,
               verb << " missing from --help");
  return "jacobian";
}
}  // namespace

BOOST_AUTO_TEST_CASE(a_malformed_file_gets_file_line_col_and_exit_2) {
  const std::string verb = robot_verb();
  const std::string path = write_file("bad.yaml",
                                      "name: bad\nconvention: standard\nparameters: {a2: 1}\n"
                                      "joints:\n  - {type: R, a: a22}\n  - {type: Q}\n");
  const Run r = run(verb + " '" + path + "'");
  BOOST_TEST(r.code == 2, r.err);
  BOOST_TEST(r.out.empty(), r.out);
  BOOST_TEST(r.err.find(path + ":5:18: error: joint 1 a: unknown name 'a22'") != std::string::npos,
             r.err);
  BOOST_TEST(r.err.find("did you mean 'a2'?") != std::string::npos, r.err);
  BOOST_TEST(r.err.find(path + ":6:12: error: joint 2 has unknown type 'Q'") != std::string::npos,
             r.err);

  const std::string swapped = write_file(
      "alpah.yaml", "name: x\nconvention: standard\njoints:\n  - {type: R, alpah: pi/2}\n");
  const Run key = run(verb + " '" + swapped + "'");
  BOOST_TEST(key.code == 2);
  BOOST_TEST(
      key.err.find(swapped + ":4:15: error: unknown key 'alpah' in joint 1") != std::string::npos,
      key.err);
  BOOST_TEST(key.err.find("did you mean 'alpha'?") != std::string::npos, key.err);

  const Run syntax = run(verb + " '" + write_file("syntax.yaml", "name: [\n") + "'");
  BOOST_TEST(syntax.code == 2);
  BOOST_TEST(syntax.err.find("syntax.yaml:2:1: error: invalid YAML") != std::string::npos,
             syntax.err);

  const Run stdin_input = run(verb + " -", "name: x\nconvention: sideways\njoints: [{type: R}]\n");
  BOOST_TEST(stdin_input.code == 2);
  BOOST_TEST(stdin_input.err.find("<stdin>:2:13: error: unknown convention 'sideways'") !=
                 std::string::npos,
             stdin_input.err);
}

BOOST_AUTO_TEST_CASE(degrees_without_deg_and_near_sixths_warn_on_stderr_and_exit_0) {
  const std::string path = write_file("units.yaml",
                                      "name: units\nconvention: standard\njoints:\n"
                                      "  - {type: R, alpha: 90, d: 0.3}\n"
                                      "  - {type: R, a: 0.4, alpha: 1.0472}\n"
                                      "  - {type: R, a: 0.3}\n");
  const Run r = run("analyze '" + path + "' --no-numeric");
  BOOST_TEST(r.code == 0, r.err);
  BOOST_TEST(
      r.err.find(path + ":4:22: warning: joint 1 alpha = 90 is read in radians (5156.6 degrees); "
                        "write 90deg if degrees were meant\n") != std::string::npos,
      r.err);
  BOOST_TEST(r.err.find(path + ":5:30: note: joint 2 alpha = 1.0472 is 2.4e-06 from pi/3") !=
                 std::string::npos,
             r.err);
  // The report lists the same sentences where it lists the input's assumptions.
  BOOST_TEST(r.out.find("  assumed: " + path + ":4:22: joint 1 alpha = 90 is read in radians") !=
                 std::string::npos,
             r.out);
  BOOST_TEST(r.out.find("  assumed: " + path + ":5:30: joint 2 alpha = 1.0472 is 2.4e-06") !=
                 std::string::npos,
             r.out);
  const Run json = run("analyze '" + path + "' --no-numeric --format json");
  BOOST_TEST(json.out.find("joint 1 alpha = 90 is read in radians") != std::string::npos);
  // Nothing on stderr for an arm written in radians and degrees as such.
  const Run clean = run("analyze '" +
                        write_file("clean.yaml",
                                   "name: clean\nconvention: standard\njoints:\n"
                                   "  - {type: R, alpha: pi/2, d: 0.3, limits: [-6.2832, 6.2832]}\n"
                                   "  - {type: R, a: 0.4, alpha: 90deg}\n") +
                        "' --no-numeric");
  BOOST_TEST(clean.code == 0, clean.err);
  BOOST_TEST(clean.err.empty(), clean.err);
  // A space before deg.
  const Run space = run("analyze '" +
                        write_file("space.yaml",
                                   "name: s\nconvention: standard\njoints:\n"
                                   "  - {type: R, theta: 90 deg}\n") +
                        "'");
  BOOST_TEST(space.code == 2);
  BOOST_TEST(space.err.find(":4:25: error: joint 1 theta: 'deg' after a space; write 90deg without "
                            "a space") != std::string::npos,
             space.err);
}

BOOST_AUTO_TEST_CASE(an_unknown_built_in_name_or_missing_file_exits_2) {
  const std::string verb = robot_verb();
  const Run r = run(verb + " puma650");
  BOOST_TEST(r.code == 2);
  BOOST_TEST(r.err.find("error: unknown robot 'puma650'") != std::string::npos, r.err);
  BOOST_TEST(r.err.find("puma560") != std::string::npos, r.err);
  const Run typo = run(verb + " pumma560");
  BOOST_TEST(typo.code == 2);
  BOOST_TEST(typo.err.find("error: unknown robot 'pumma560'") != std::string::npos, typo.err);
  BOOST_TEST(typo.err.find("did you mean 'puma560'?") != std::string::npos, typo.err);
  const Run parallel = run(verb + " detla");  // the parallel built-ins are names too
  BOOST_TEST(parallel.err.find("did you mean 'delta'?") != std::string::npos, parallel.err);
  const Run missing = run(verb + " missing/arm.yaml");
  BOOST_TEST(missing.code == 2);
  BOOST_TEST(missing.err.find("no such file 'missing/arm.yaml'") != std::string::npos, missing.err);
}
