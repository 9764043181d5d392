// URDF arms through the program: the report's equivalent DH tables in every format (JSON valid
// against the schema and read back unchanged, LaTeX through pdflatex), limits printed as decimals.
#define BOOST_TEST_MODULE urdf_cli
#include <boost/test/unit_test.hpp>

#include <nlohmann/json.hpp>

#include "reports/json_report.hpp"
#include "tests/support/test_support.hpp"

using namespace singscope;
using namespace singscope::test;

namespace {

std::string exe() { return SINGSCOPE_EXE; }

/// Runs `command` in `dir` (where the test writes its files).
SplitResult run_in(const ScratchDir& dir, const std::string& command) {
  return run_split("cd " + quoted(dir.path()) + " && " + command, dir.path());
}

std::string urdf(const std::string& arm) {
  return quoted(source_dir() / "manipulators" / "catalogue" / "urdf" / (arm + ".urdf"));
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_CASE(json_report_of_a_urdf_arm) {
  ScratchDir dir("singscope-urdf-cli");
  const SplitResult r = run_in(dir, exe() + " analyze " + urdf("ur5") + " --format json --no-numeric");
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  write_file(dir.path() / "ur5.json", r.out);
  const CommandResult valid = run("/usr/bin/python3 " + quoted(source_dir() / "tests/reports/validate_report.py") + " " +
                                  quoted(source_dir() / "reports/schema/singscope.report.schema.json") + " " +
                                  quoted(dir.path() / "ur5.json"));
  BOOST_TEST(valid.status == 0, valid.output);
  const auto json = nlohmann::json::parse(r.out);
  const auto& tables = json["manipulator"]["equivalent_dh"];
  BOOST_TEST_REQUIRE(tables.size() == 2u);
  BOOST_TEST(tables[0]["convention"] == "standard");
  BOOST_TEST(tables[0]["exists"] == true);
  BOOST_TEST(tables[0]["dh_table"].size() == 6u);
  BOOST_TEST(tables[0]["dh_table"][1]["a"] == "0.425");
  BOOST_TEST(tables[0]["joint_map"][0]["offset"] == "pi");
  BOOST_TEST(contains(tables[0]["check"].get<std::string>(), "16 random configurations"));
  BOOST_TEST(tables[1]["convention"] == "modified");
  BOOST_TEST(contains(tables[1]["tip_rotation"].get<std::string>(), "rpy"));
  BOOST_TEST(json["manipulator"]["origin_axis_table"][0]["limits"][1] == "6.28318530718");
  // The reader keeps every key: reading back and writing gives the same text.
  BOOST_TEST(render_json(analysis_from_json(r.out)) == r.out);
  // A table that does not exist is a reason, and still valid.
  auto broken = json;
  broken["manipulator"]["equivalent_dh"][0] = {{"convention", "standard"}, {"exists", false}};
  write_file(dir.path() / "broken.json", broken.dump(2));
  const CommandResult invalid = run("/usr/bin/python3 " + quoted(source_dir() / "tests/reports/validate_report.py") + " " +
                                    quoted(source_dir() / "reports/schema/singscope.report.schema.json") + " " +
                                    quoted(dir.path() / "broken.json"));
  BOOST_TEST(invalid.status == 1, "a missing why_not must be rejected: " << invalid.output);
}

BOOST_AUTO_TEST_CASE(text_markdown_and_latex_reports) {
  ScratchDir dir("singscope-urdf-cli");
  const SplitResult text = run_in(dir, exe() + " analyze " + urdf("puma560") + " --no-numeric");
  BOOST_TEST_REQUIRE(text.status == 0, text.err);
  BOOST_TEST(contains(text.out, "equivalent DH table, standard convention"), text.out);
  BOOST_TEST(contains(text.out, "equivalent DH table, modified convention"), text.out);
  BOOST_TEST(contains(text.out, "0.4318"), text.out);
  BOOST_TEST(contains(text.out, "[-2.792526803, 2.792526803]"), text.out);  // -160deg as the URDF wrote it
  BOOST_TEST(!contains(text.out, "2792526803/1000000000"), text.out);
  const SplitResult md = run_in(dir, exe() + " analyze " + urdf("puma560") + " --no-numeric --format md");
  BOOST_TEST_REQUIRE(md.status == 0, md.err);
  BOOST_TEST(contains(md.out, "Equivalent DH table, modified convention"), md.out);
  BOOST_TEST(contains(md.out, "Joint-offset map: $\\theta_{1} = q_{1}$"), md.out);
  const SplitResult tex = run_split(exe() + " analyze " + urdf("ur5") + " --no-numeric --format tex -o " +
                                        quoted(dir.path() / "ur5.tex"),
                                    dir.path());
  BOOST_TEST_REQUIRE(tex.status == 0, tex.err);
  const CommandResult pdf = run("cd " + quoted(dir.path()) + " && pdflatex -halt-on-error -interaction=nonstopmode ur5.tex </dev/null");
  BOOST_TEST(pdf.status == 0, pdf.output.substr(pdf.output.size() > 3000 ? pdf.output.size() - 3000 : 0));
}

BOOST_AUTO_TEST_CASE(a_urdf_without_exact_table_says_why) {
  ScratchDir dir("singscope-urdf-cli");
  write_file(dir.path() / "mixed.urdf", R"(<robot name="mixed">
  <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><origin xyz="0.1 0 0.2" rpy="0.3 0.2 0"/><axis xyz="0 0 1"/></joint>
  <joint name="j3" type="continuous"><parent link="c"/><child link="d"/><origin xyz="0.2 0 0"/><axis xyz="0 0 1"/></joint>
</robot>
)");
  const SplitResult r = run_in(dir, exe() + " analyze mixed.urdf --no-numeric");
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  BOOST_TEST(contains(r.out, "equivalent DH table, standard convention: none, the distance between axes 1 and 2"), r.out);
}
