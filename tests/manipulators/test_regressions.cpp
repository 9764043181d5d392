// Bugs found by fuzzing (scripts/fuzz.sh), one test case each named after the bug, and every
// reproducer in regressions/ replayed through the fuzz targets' own checks (fuzz/checks.hpp).
// A reproducer that once hung must not hang the suite: those cases have a timeout guard (far above
// the microseconds the parse takes; it only turns a regression into a failure instead of a hang).
#define BOOST_TEST_MODULE regressions
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/checks.hpp"
#include "manipulators/dh_file.hpp"
#include "manipulators/errors.hpp"

using namespace singscope;
namespace fs = std::filesystem;
namespace utf = boost::unit_test;

namespace {

const fs::path regressions = fs::path(SINGSCOPE_SOURCE_DIR) / "tests/manipulators/regressions";

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The diagnostics parse_dh(text) raises (the test fails when it raises none).
std::vector<Diagnostic> dh_errors(const std::string& text) {
  try {
    parse_dh(text, "arm.yaml");
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  BOOST_FAIL("no InputError for '" << text << "'");
  return {};
}

}  // namespace

// yaml-cpp 0.7's LoadAll() looped for ever, allocating, on a document starting with ',' at block
// level (jbeder/yaml-cpp#1040): the fuzzer's 44-byte file reached 1.3 GB in 14 s.
BOOST_AUTO_TEST_CASE(yaml_cpp_loadall_loops_on_comma, *utf::timeout(60)) {
  const std::string found = contents(regressions / "dh_file/yaml_cpp_loadall_loops_on_comma");
  BOOST_REQUIRE(!found.empty());
  for (const std::string& text : {found, std::string(","), std::string(", x"), std::string("!tag ,"),
                                 std::string("&anchor ,"), std::string(",\0: a", 5),
                                 std::string("name: x\n---\n,\n")}) {
    const auto ds = dh_errors(text);
    BOOST_REQUIRE(!ds.empty());
    BOOST_TEST_INFO("for '" << text << "': " << ds.front().format());
    BOOST_TEST(ds.front().message.find("YAML") != std::string::npos);
  }
  const auto comma = dh_errors(",");
  BOOST_TEST(comma.front().format() ==
             "arm.yaml:1:1: error: invalid YAML: unexpected ','; a comma separates items only inside [ ] or { }; "
             "expected a DH file (CONTRACT 4)");
  const auto later = dh_errors("name: x\nconvention: standard\njoints: [{type: R}]\n...\n, y\n");
  BOOST_TEST(later.front().where.line == 5);
  BOOST_TEST(later.front().where.column == 1);
  // Commas where YAML allows them still parse.
  BOOST_TEST(parse_dh("name: x\nconvention: standard\njoints: [{type: R}, {type: P}]\n").joints.size() == 2u);
}

// Every reproducer file, through the same check its fuzz target applies.
BOOST_AUTO_TEST_CASE(every_reproducer_is_handled, *utf::timeout(120)) {
  int count = 0;
  for (const auto& [target, check] :
       {std::pair{"dh_file", &fuzz::dh_file_failure}, std::pair{"expression", &fuzz::expression_failure}}) {
    if (!fs::is_directory(regressions / target)) continue;
    for (const auto& entry : fs::directory_iterator(regressions / target)) {
      BOOST_TEST_CONTEXT(entry.path().filename().string()) {
        std::optional<std::string> why;
        BOOST_CHECK_NO_THROW(why = check(contents(entry.path())));
        BOOST_TEST(!why, (why ? *why : ""));
        ++count;
      }
    }
  }
  BOOST_TEST(count >= 1);
}
