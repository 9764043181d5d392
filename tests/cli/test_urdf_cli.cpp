// URDF arms through the program: the report's equivalent DH tables in every format (JSON valid
// against the schema and read back unchanged, LaTeX through pdflatex), limits printed as decimals,
// a URDF on standard input, and `check --baseline` between the URDF and the DH report of one arm.
#define BOOST_TEST_MODULE urdf_cli
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include "singscope/reports/json_report.hpp"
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
  return quoted(source_dir() / "singscope" / "manipulators" / "catalogue" / "urdf" /
                (arm + ".urdf"));
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_CASE(json_report_of_a_urdf_arm) {
  ScratchDir dir("singscope-urdf-cli");
  const SplitResult r =
      run_in(dir, exe() + " analyze " + urdf("ur5") + " --format json --no-numeric");
  BOOST_TEST_REQUIRE(r.status == 0, r.err);
  write_file(dir.path() / "ur5.json", r.out);
  const CommandResult valid =
      run("/usr/bin/python3 " + quoted(source_dir() / "tests/reports/validate_report.py") + " " +
          quoted(source_dir() / "singscope/reports/schema/singscope.report.schema.json") + " " +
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
  BOOST_TEST(reports::render_json(reports::analysis_from_json(r.out)) == r.out);
  // A table that does not exist is a reason, and still valid.
  auto broken = json;
  broken["manipulator"]["equivalent_dh"][0] = {{"convention", "standard"}, {"exists", false}};
  write_file(dir.path() / "broken.json", broken.dump(2));
  const CommandResult invalid =
      run("/usr/bin/python3 " + quoted(source_dir() / "tests/reports/validate_report.py") + " " +
          quoted(source_dir() / "singscope/reports/schema/singscope.report.schema.json") + " " +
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
  BOOST_TEST(contains(text.out, "[-2.792526803, 2.792526803]"),
             text.out);  // -160deg as the URDF wrote it
  BOOST_TEST(!contains(text.out, "2792526803/1000000000"), text.out);
  const SplitResult md =
      run_in(dir, exe() + " analyze " + urdf("puma560") + " --no-numeric --format md");
  BOOST_TEST_REQUIRE(md.status == 0, md.err);
  BOOST_TEST(contains(md.out, "Equivalent DH table, modified convention"), md.out);
  BOOST_TEST(contains(md.out, "Joint-offset map: $\\theta_{1} = q_{1}$"), md.out);
  const SplitResult tex =
      run_split(exe() + " analyze " + urdf("ur5") + " --no-numeric --format tex -o " +
                    quoted(dir.path() / "ur5.tex"),
                dir.path());
  BOOST_TEST_REQUIRE(tex.status == 0, tex.err);
  const CommandResult pdf =
      run("cd " + quoted(dir.path()) +
          " && pdflatex -halt-on-error -interaction=nonstopmode ur5.tex </dev/null");
  BOOST_TEST(pdf.status == 0,
             pdf.output.substr(pdf.output.size() > 3000 ? pdf.output.size() - 3000 : 0));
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
  BOOST_TEST(
      contains(r.out,
               "equivalent DH table, standard convention: none, the distance between axes 1 and 2"),
      r.out);
}

BOOST_AUTO_TEST_CASE(a_urdf_on_standard_input) {
  ScratchDir dir("singscope-urdf-cli");
  const SplitResult file = run_in(dir, exe() + " jacobian " + urdf("ur5"));
  const SplitResult in = run_in(dir, exe() + " jacobian - < " + urdf("ur5"));
  BOOST_TEST_REQUIRE(file.status == 0, file.err);
  BOOST_TEST(in.status == 0, in.err);
  BOOST_TEST(in.out == file.out);
  const SplitResult tip = run_in(dir, exe() + " jacobian - --tip wrist_3_link < " + urdf("ur5"));
  BOOST_TEST(tip.status == 0, tip.err);
  // Leading blanks and a byte-order mark before '<' are still XML.
  write_file(dir.path() / "bom.urdf",
             "\xEF\xBB\xBF\n  " +
                 read_file(source_dir() / "singscope/manipulators/catalogue/urdf/puma560.urdf"));
  const SplitResult bom = run_in(dir, exe() + " sample - --samples 100 < bom.urdf");
  BOOST_TEST(bom.status == 0, bom.err);
  // A DH file on standard input is still one; --tip is for URDF.
  write_file(dir.path() / "arm.yaml",
             "name: a\nconvention: standard\njoints:\n  - {type: R, a: 1}\n  - {type: R, a: 1}\n");
  const SplitResult dh = run_in(dir, exe() + " jacobian - < arm.yaml");
  BOOST_TEST(dh.status == 0, dh.err);
  const SplitResult wrong = run_in(dir, exe() + " jacobian - --tip x < arm.yaml");
  BOOST_TEST(wrong.status == 2);
  BOOST_TEST(contains(wrong.err, "standard input holds a DH file"), wrong.err);
  // Malformed XML on standard input is named as such.
  write_file(dir.path() / "bad.urdf", "<robot name=\"x\"><link name=\"a\"></robot>");
  const SplitResult bad = run_in(dir, exe() + " jacobian - < bad.urdf");
  BOOST_TEST(bad.status == 2);
  BOOST_TEST(contains(bad.err, "<stdin>"), bad.err);
  BOOST_TEST(contains(bad.err, "malformed XML"), bad.err);
}

BOOST_AUTO_TEST_CASE(a_urdf_under_another_extension_is_read_by_its_content) {
  ScratchDir dir("singscope-urdf-cli");
  const std::string ur5 =
      read_file(source_dir() / "singscope/manipulators/catalogue/urdf/ur5.urdf");
  const SplitResult reference = run_in(dir, exe() + " jacobian " + urdf("ur5"));
  BOOST_TEST_REQUIRE(reference.status == 0, reference.err);
  for (const std::string name : {"arm.xml", "arm.txt", "arm"}) {
    write_file(dir.path() / name, "\xEF\xBB\xBF\n  " + ur5);
    const SplitResult r = run_in(dir, exe() + " jacobian " + name);
    BOOST_TEST(r.status == 0, name << ": " << r.err);
    BOOST_TEST(r.out == reference.out, name);
    BOOST_TEST(run_in(dir, exe() + " jacobian " + name + " --tip wrist_3_link").status == 0, name);
  }
  // A DH file under another extension is still a DH file.
  write_file(dir.path() / "arm.dh",
             "name: a\nconvention: standard\njoints:\n  - {type: R, a: 1}\n");
  BOOST_TEST(run_in(dir, exe() + " jacobian arm.dh").status == 0);
  // .yaml stays a DH file; XML in one gets a short message, not the file's text.
  write_file(dir.path() / "arm.yaml", ur5);
  const SplitResult yaml = run_in(dir, exe() + " jacobian arm.yaml");
  BOOST_TEST(yaml.status == 2);
  BOOST_TEST(
      contains(yaml.err, "arm.yaml:1:1: error: the file looks like URDF (XML), not a DH file"),
      yaml.err);
  BOOST_TEST(yaml.err.size() < 300u, yaml.err);
}

BOOST_AUTO_TEST_CASE(baseline_between_the_urdf_and_the_dh_report_of_one_arm) {
  ScratchDir dir("singscope-urdf-cli");
  const SplitResult dh =
      run_in(dir, exe() + " analyze ur5 --no-numeric --format json -o ur5-dh.json");
  const SplitResult ur = run_in(
      dir, exe() + " analyze " + urdf("ur5") + " --no-numeric --format json -o ur5-urdf.json");
  BOOST_TEST_REQUIRE(dh.status == 0, dh.err);
  BOOST_TEST_REQUIRE(ur.status == 0, ur.err);
  // The DH report names a2, d4, ...; the URDF one has their values: compared by value, both ways.
  const SplitResult a = run_in(
      dir, exe() + " check " + urdf("ur5") + " --no-numeric --baseline ur5-dh.json --verbose");
  BOOST_TEST(a.status == 0, a.out << a.err);
  BOOST_TEST(contains(a.out, "PASS baseline"), a.out);
  BOOST_TEST(contains(a.out, "every parameter replaced by its value"), a.out);
  const SplitResult b = run_in(dir, exe() + " check ur5 --no-numeric --baseline ur5-urdf.json");
  BOOST_TEST(b.status == 0, b.out << b.err);
  // Another arm's report still fails, with the factors named and a word on joint zeros.
  const SplitResult c =
      run_in(dir, exe() + " check " + urdf("puma560") + " --no-numeric --baseline ur5-dh.json");
  BOOST_TEST(c.status == 1, c.out << c.err);
  BOOST_TEST(contains(c.out, "FAIL baseline: factor"), c.out);
  BOOST_TEST(contains(c.out, "joint-offset map"), c.out);
  // A baseline whose parameter has no value cannot be compared with numbers: said so.
  auto json = nlohmann::json::parse(read_file(dir.path() / "ur5-dh.json"));
  json["manipulator"]["parameters"]["a2"] = nullptr;
  write_file(dir.path() / "symbolic.json", json.dump(2));
  const SplitResult d =
      run_in(dir, exe() + " check " + urdf("ur5") + " --no-numeric --baseline symbolic.json");
  BOOST_TEST(d.status == 1, d.out << d.err);
  BOOST_TEST(contains(d.out, "a2 (the baseline) have no value to compare by"), d.out);
}

BOOST_AUTO_TEST_CASE(truncated_angles_give_the_analysis_of_the_exact_ones) {
  // A 7-joint S-R-S arm written as published descriptions write it (1.5708, 3.14159): snapped,
  // its analysis is the one of the same file with full double-precision angles, and every snap
  // is listed; as written, the angles stay the file's rationals.
  ScratchDir dir("singscope-urdf-snap");
  const auto truncated = source_dir() / "tests/cli/arms/srs7-truncated.urdf";
  std::string digits = read_file(truncated);
  for (auto [from, to] : {std::pair<std::string, std::string>{"1.5708", "1.5707963267948966"},
                          std::pair<std::string, std::string>{"3.14159", "3.141592653589793"}})
    for (std::size_t at = digits.find(from); at != std::string::npos;
         at = digits.find(from, at + to.size()))
      digits.replace(at, from.size(), to);
  write_file(dir.path() / "srs7-digits.urdf", digits);
  auto report = [&](const std::string& file, const std::string& options) {
    const SplitResult r =
        run_in(dir, exe() + " analyze " + file + " --no-numeric --format json " + options);
    BOOST_TEST_REQUIRE(r.status == 0, r.err);
    auto json = nlohmann::json::parse(r.out);
    json.erase("timings");
    return json;
  };
  auto a = report(quoted(truncated), ""), b = report("srs7-digits.urdf", "");
  const auto assumptions = a["manipulator"]["assumptions"];
  BOOST_TEST(assumptions.size() == 11u);  // ten snaps and the bound on the change of J
  BOOST_TEST(contains(assumptions[10].get<std::string>(), "the 10 snapped angle(s)"),
             assumptions[10]);
  BOOST_TEST(contains(assumptions[0].get<std::string>(),
                      "rpy roll 1.5708 taken as pi/2 exactly (difference 3.7e-06 rad"));
  for (auto* j : {&a, &b}) {
    (*j)["manipulator"].erase("assumptions");
    (*j)["manipulator"].erase("source");
    (*j)["manipulator"].erase("name");
  }
  BOOST_TEST(a.dump() == b.dump());
  BOOST_TEST(a["determinant"]["factors"][0]["expression"] == "sin(q4)");  // the stretched elbow
  // As written on a small chain of the same file (the whole arm's det J then has too many terms):
  // no assumption, and the written pitch 3.14159 survives as the rational 314159/100000.
  const auto w = report(quoted(truncated), "--angles as-written --tip l3");
  BOOST_TEST(!w["manipulator"].contains("assumptions"));
  BOOST_TEST(contains(w.dump(), "314159/100000"), w.dump().substr(0, 400));
}
