// The JSON report's writer and reader against each other, on analyses that together carry every
// key of reports/schema/singscope.report.schema.json: the schema is walked and each of its
// property paths must occur in one of the reports, so a key added to the schema without a report
// here fails. Each report reads back to a value equal, member by member (the structs' defaulted
// ==), to the one written, apart from what the report leaves out by design; writing that value
// again gives the same bytes; and every report validates against the schema (Python's jsonschema,
// an independent implementation). The analyses are real pipeline runs (a square arm with numeric
// checks and the thresholds table, one over Q(sqrt(3)), a redundant arm, an arm from URDF, a
// parallel mechanism) and the hand-made fixtures of sample_analyses.hpp.
#define BOOST_TEST_MODULE reports_json_round_trip
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "sample_analyses.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/manipulators/parallel.hpp"
#include "singscope/manipulators/urdf_file.hpp"
#include "singscope/pipeline/pipeline.hpp"
#include "singscope/reports/json_report.hpp"
#include "tests/support/test_support.hpp"

namespace {

using namespace singscope;
using namespace singscope::test;
using Json = nlohmann::json;

struct Case {
  std::string name;
  reports::Analysis analysis;
};

pipeline::AnalyzeOptions cheap(bool numeric) {
  pipeline::AnalyzeOptions options;
  options.numeric = numeric;
  options.samples = 300;
  options.threads = 1;
  return options;
}

reports::Analysis from_dh(const std::string& text, pipeline::AnalyzeOptions options) {
  return pipeline::analyze(manipulators::parse_dh(text, "arm.yaml"), options);
}

/// Three parallel revolute axes with joint limits, for `task`: planar (square J) or
/// planar-position (2 x 3, a singular set with families tested against the limits).
std::string planar_3r(const std::string& task) {
  return "name: planar 3R\nconvention: standard\njoints:\n  - {type: R, a: 1, limits: [-2, 2]}\n"
         "  - {type: R, a: 0.8, limits: [-2, 2]}\n  - {type: R, a: 0.5, limits: [-2, 2]}\ntask: " +
         task + "\n";
}

/// Three revolute joints with a decimal right angle (an assumption) and a rotated tool. Upright,
/// the first axis is the base z axis and both DH tables exist; tilted, it is the base x axis and
/// neither exists (each says why).
std::string urdf_arm(bool upright) {
  const std::string limit = R"(<limit lower="-2" upper="2" effort="1" velocity="1"/>)";
  return std::string(R"(<robot name="three">
  <link name="l0"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/>
  <joint name="j1" type="revolute"><parent link="l0"/><child link="l1"/><origin xyz="0 0 )") +
         (upright ? "0" : "0.2") + R"(" rpy="0 0 0"/><axis xyz=")" + (upright ? "0 0 1" : "1 0 0") +
         "\"/>" + limit + R"(</joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>)" +
         limit + R"(</joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>)" +
         limit + R"(</joint>
  <joint name="tip" type="fixed"><parent link="l3"/><child link="l4"/><origin xyz="0.1 0 0" rpy="0 0.5 0"/></joint>
</robot>)";
}

std::vector<Case> make_cases() {
  std::vector<Case> cases;
  // Real analyses.
  pipeline::AnalyzeOptions thresholds = cheap(true);
  thresholds.thresholds = true;
  cases.push_back({"planar 3R, numeric and thresholds", from_dh(planar_3r("planar"), thresholds)});
  cases.push_back(
      {"3R over Q(sqrt(3))",
       from_dh("name: tilted 3R\nconvention: standard\njoints:\n  - {type: R, alpha: pi/3}\n"
               "  - {type: R, a: 1}\n  - {type: R, a: 0.5}\ntask: position\n",
               cheap(false))});
  cases.push_back({"redundant planar 3R", from_dh(planar_3r("planar-position"), cheap(false))});
  cases.push_back(
      {"URDF arm with DH tables",
       pipeline::analyze(manipulators::parse_urdf(urdf_arm(true), "upright.urdf"), cheap(false))});
  cases.push_back(
      {"URDF arm without",
       pipeline::analyze(manipulators::parse_urdf(urdf_arm(false), "tilted.urdf"), cheap(false))});
  const manipulators::ParallelEntry* rpr3 = manipulators::find_parallel_builtin("rpr3");
  BOOST_TEST_REQUIRE(rpr3 != nullptr);
  cases.push_back(
      {"parallel rpr3",
       pipeline::analyze(manipulators::parse_parallel(rpr3->yaml, rpr3->name), cheap(true))});
  // The family's degenerate cases L1 = 0, L2 = 0, false at the design's values.
  cases.push_back(
      {"RRP + roll with values",
       from_dh("name: RRP+roll\nconvention: standard\nparameters: {L1: 400, L2: 250}\njoints:\n"
               "  - {type: R, a: L1, d: 300}\n  - {type: R, a: L2, alpha: 180deg}\n"
               "  - {type: P, limits: [0, 200]}\n  - {type: R, d: 80, theta: 0.3}\n",
               cheap(false))});
  // Fixtures, and what no real run here gives: an approximate witness with certified rank bounds.
  cases.push_back({"PUMA 560 fixture", puma560()});
  cases.push_back({"SCARA fixture", scara()});
  cases.push_back({"redundant 7R fixture", redundant7()});
  cases.push_back({"five-bar fixture", parallel_pair()});
  reports::Analysis bounded = puma560();
  bounded.genericity[0].witness_rank.reset();
  bounded.genericity[0].witness_exact = false;
  bounded.genericity[0].witness_rank_bounds = std::pair{1, 2};
  bounded.genericity[0].witness_rank_method =
      "rank >= 1 certified (Weyl); rank <= 2 since det J = 0";
  cases.push_back({"PUMA 560 fixture, rank bounds", bounded});
  reports::Analysis decided =
      parallel_pair();  // factor keys the pipeline fills for serial arms only
  for (auto* factors : {&decided.parallel->inverse.factors, &decided.parallel->direct.factors}) {
    reports::FactorReport& f = factors->front();
    f.evidence = "checked at 12 real points of the zero set";
    f.real = true;
    f.real_certificate = "it vanishes at an exact point";
  }
  decided.parallel->direct.factors.front().direction =
      reports::DirectionReport{{{"y", 0.0}, {"q1", 0.5}}, {0, 1}, {0.6, 0.8}, 0.0, "along y"};
  cases.push_back({"five-bar fixture, decided factors", decided});
  return cases;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> all = make_cases();
  return all;
}

/// What a report written with `timings` holds of `a`: the value the reader can give back.
reports::Analysis carried(reports::Analysis a, bool timings) {
  a.pictures.clear();  // the grids are for the pictures, not the report
  a.family_pictures.clear();
  if (!timings) {
    a.timings = reports::TimingReport{};
    if (a.numeric) {
      a.numeric->threads = reports::NumericReport{}.threads;
      a.numeric->seconds = reports::NumericReport{}.seconds;
    }
  }
  if (!a.determinant.square) a.determinant.expression.reset();
  for (auto& e : a.manipulator.equivalent_dh)
    if (!e.why_not.empty()) {  // the convention and the reason only
      reports::EquivalentDhReport none;
      none.convention = e.convention;
      none.why_not = e.why_not;
      e = none;
    }
  for (auto& o : a.manipulator.origins) {
    if (!o.variable.empty()) continue;  // the tool: no type, axis or limits
    o.type.clear();
    o.axis.clear();
    o.lo.clear();
    o.hi.clear();
  }
  for (auto& g : a.genericity)
    if (g.witness.empty()) g.witness_exact = false;
  if (a.singular_set)
    for (auto& c : a.singular_set->components)
      if (c.limits_point.empty()) c.limits_point_exact = false;
  if (a.parallel) {  // constraints and Jacobian entries as text only
    for (auto& c : a.parallel->constraints) c.tex.clear();
    for (auto* matrix : {&a.parallel->jx, &a.parallel->jq})
      for (auto& row : *matrix)
        for (auto& entry : row) entry.tex.clear();
  }
  return a;
}

// ---- the schema's property paths ------------------------------------------------------------
// "manipulator.parameters.*" is a member of an object keyed by name, "determinant.factors[]" an
// entry of an array: "determinant.factors[].class".

const Json& resolved(const Json& schema, const Json& node) {
  if (!node.contains("$ref")) return node;
  return schema.at(Json::json_pointer(node["$ref"].get<std::string>().substr(1)));  // "#/$defs/x"
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

/// Every property path the schema names.
void schema_paths(const Json& schema, const Json& at, const std::string& path,
                  std::set<std::string>& out) {
  const Json& node = resolved(schema, at);
  if (node.contains("properties")) {
    for (const auto& [key, sub] : node["properties"].items()) {
      out.insert(join(path, key));
      schema_paths(schema, sub, join(path, key), out);
    }
  }
  if (node.contains("additionalProperties") && node["additionalProperties"].is_object()) {
    out.insert(path + ".*");
    schema_paths(schema, node["additionalProperties"], path + ".*", out);
  }
  if (node.contains("items")) schema_paths(schema, node["items"], path + "[]", out);
}

/// The schema's property paths that occur in `value`.
void report_paths(const Json& schema, const Json& at, const Json& value, const std::string& path,
                  std::set<std::string>& out) {
  const Json& node = resolved(schema, at);
  if (value.is_object()) {
    const Json properties = node.value("properties", Json::object());
    const bool keyed =
        node.contains("additionalProperties") && node["additionalProperties"].is_object();
    for (const auto& [key, item] : value.items()) {
      if (properties.contains(key)) {
        out.insert(join(path, key));
        report_paths(schema, properties[key], item, join(path, key), out);
      } else if (keyed) {
        out.insert(path + ".*");
        report_paths(schema, node["additionalProperties"], item, path + ".*", out);
      }
    }
  }
  if (value.is_array() && node.contains("items"))
    for (const auto& item : value) report_paths(schema, node["items"], item, path + "[]", out);
}

Json report_schema() {
  return Json::parse(
      read_file(source_dir() / "singscope/reports/schema/singscope.report.schema.json"));
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_key_of_the_schema_occurs_in_a_report_of_the_set) {
  const Json schema = report_schema();
  std::set<std::string> named, seen;
  schema_paths(schema, schema, "", named);
  // The walk reaches through $ref, items and keyed objects.
  for (const char* path :
       {"parallel.numeric.samples_requested", "determinant.factors[].evidence",
        "manipulator.equivalent_dh[].joint_map[].offset",
        "singular_set.components[].limits_point.*", "thresholds.functions[].rows[].worst.*"})
    BOOST_TEST(named.count(path) == 1u, path);
  for (const Case& c : cases())
    for (bool timings : {false, true})
      report_paths(
          schema, schema,
          Json::parse(reports::render_json(c.analysis, reports::RenderOptions{timings, ""})), "",
          seen);
  for (const auto& path : named)
    BOOST_TEST(seen.count(path) == 1u,
               "no report of the round-trip set has the schema's key " << path);
  BOOST_TEST_MESSAGE(named.size() << " schema paths, all in " << cases().size() << " analyses");
}

BOOST_AUTO_TEST_CASE(write_read_write_gives_the_same_bytes_and_the_same_values) {
  for (const Case& c : cases()) {
    for (bool timings : {false, true}) {
      const reports::RenderOptions options{timings, ""};
      const std::string json = reports::render_json(c.analysis, options);
      const reports::Analysis back = reports::analysis_from_json(json);
      BOOST_TEST(reports::render_json(back, options) == json,
                 c.name << (timings ? ", with timings" : ""));
      const reports::Analysis expected = carried(c.analysis, timings);
      BOOST_TEST((back == expected), c.name << (timings ? ", with timings" : ""));
      // Where they differ, which part (the whole-value test above is the one that counts).
      BOOST_TEST((back.manipulator == expected.manipulator), c.name);
      BOOST_TEST((back.determinant == expected.determinant), c.name);
      BOOST_TEST((back.genericity == expected.genericity), c.name);
      BOOST_TEST((back.singular_set == expected.singular_set), c.name);
      BOOST_TEST((back.numeric == expected.numeric), c.name);
      BOOST_TEST((back.thresholds == expected.thresholds), c.name);
      BOOST_TEST((back.parallel == expected.parallel), c.name);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_real_analyses_are_what_the_set_says) {
  const auto& all = cases();
  BOOST_TEST(all[0].analysis.thresholds.has_value());
  BOOST_TEST(all[1].analysis.determinant.field == "Q(sqrt(3))");
  BOOST_TEST(!all[2].analysis.determinant.square);
  BOOST_TEST(all[2].analysis.singular_set.has_value());
  BOOST_TEST_REQUIRE(all[3].analysis.manipulator.equivalent_dh.size() == 2u);
  BOOST_TEST(all[3].analysis.manipulator.equivalent_dh[0].why_not.empty());
  BOOST_TEST(!all[3].analysis.manipulator.equivalent_dh[1].tip_rotation.empty());
  BOOST_TEST_REQUIRE(all[4].analysis.manipulator.equivalent_dh.size() == 2u);
  BOOST_TEST(!all[4].analysis.manipulator.equivalent_dh[0].why_not.empty());
  BOOST_TEST(!all[4].analysis.manipulator.assumptions.empty());
  BOOST_TEST(all[5].analysis.parallel.has_value());
  BOOST_TEST(all[5].analysis.parallel->numeric.has_value());
  BOOST_TEST_REQUIRE(all[6].analysis.genericity.size() == 1u);
  BOOST_TEST(all[6].analysis.genericity[0].degenerate_if_false_at_values.size() == 2u);
}

/// Removes, at the first occurrence of each schema path in `value`, that key alone, and checks
/// that the reader refuses the report exactly when the schema lists the key as required there.
/// Keys of keyed objects (parameter names, joint names) are data, not the schema's keys.
void check_required_keys(const Json& schema, const Json& at, const Json& report, Json& value,
                         const std::string& path, std::set<std::string>& done) {
  const Json& node = resolved(schema, at);
  if (value.is_object()) {
    const Json properties = node.value("properties", Json::object());
    std::set<std::string> required;
    for (const auto& key : node.value("required", Json::array()))
      required.insert(key.get<std::string>());
    // A conditional's required keys: `then`'s when its `if` matches here, else `else`'s.
    if (node.contains("if")) {
      bool matches = true;
      const Json conditions = node["if"].value("properties", Json::object());
      for (const auto& [key, cond] : conditions.items())
        matches =
            matches && value.contains(key) && cond.contains("const") && value[key] == cond["const"];
      const Json branch = node.value(matches ? "then" : "else", Json::object());
      for (const auto& key : branch.value("required", Json::array()))
        required.insert(key.get<std::string>());
    }
    std::vector<std::string> keys;
    for (const auto& [key, item] : value.items()) keys.push_back(key);
    for (const auto& key : keys) {
      if (!properties.contains(key)) continue;
      const std::string here = join(path, key);
      if (done.insert(here).second) {
        Json removed = std::move(value[key]);
        value.erase(key);
        bool refused = false;
        try {
          static_cast<void>(reports::analysis_from_json(report.dump()));
        } catch (const std::invalid_argument&) {
          refused = true;
        }
        BOOST_TEST(refused == (required.count(key) == 1),
                   here << (required.count(key) ? " is required by the schema but the reader "
                                                  "accepts a report without it"
                                                : " is optional in the schema but the reader "
                                                  "refuses a report without it"));
        value[key] = std::move(removed);
      }
      check_required_keys(schema, properties[key], report, value[key], here, done);
    }
    if (node.contains("additionalProperties") && node["additionalProperties"].is_object())
      for (auto& [key, item] : value.items())
        if (!properties.contains(key))
          check_required_keys(schema, node["additionalProperties"], report, item, path + ".*",
                              done);
  }
  if (value.is_array() && node.contains("items"))
    for (auto& item : value)
      check_required_keys(schema, node["items"], report, item, path + "[]", done);
}

BOOST_AUTO_TEST_CASE(the_reader_requires_exactly_the_keys_the_schema_requires) {
  const Json schema = report_schema();
  std::set<std::string> done;
  for (const Case& c : cases()) {
    Json report = Json::parse(reports::render_json(c.analysis, reports::RenderOptions{true, ""}));
    check_required_keys(schema, schema, report, report, "", done);
  }
  BOOST_TEST(done.size() > 100u);
}

BOOST_AUTO_TEST_CASE(every_report_of_the_set_validates_against_the_schema) {
  ScratchDir dir("singscope-json-round-trip");
  std::string reports;
  int i = 0;
  for (const Case& c : cases()) {
    const auto path = dir.path() / ("report" + std::to_string(i++) + ".json");
    write_file(path, reports::render_json(c.analysis, reports::RenderOptions{true, ""}));
    reports += " " + quoted(path);
  }
  const auto r =
      run("/usr/bin/python3 " + quoted(source_dir() / "tests/reports/validate_report.py") + " " +
          quoted(source_dir() / "singscope/reports/schema/singscope.report.schema.json") + reports);
  BOOST_TEST(r.status == 0, r.output);
}
