// URDF input: the project's URDF arms read exactly, fixed joints folded, axes normalised, right
// angles snapped (and reported), chain selection with --base/--tip, and bad files rejected with
// a message naming the element, by the library and by the program (exit 2).
#define BOOST_TEST_MODULE urdf
#include <boost/test/unit_test.hpp>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/manipulators/dh_file.hpp"
#include "singscope/manipulators/urdf_file.hpp"
#include "singscope/vocabulary/errors.hpp"
#include "tests/support/test_support.hpp"

using namespace singscope;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

std::string urdf_path(const std::string& arm) {
  return (test::source_dir() / "singscope" / "manipulators" / "catalogue" / "urdf" /
          (arm + ".urdf"))
      .string();
}

bool same(const manipulators::Vec3& v, const manipulators::Vec3& w) {
  for (std::size_t k = 0; k < 3; ++k)
    if (!(v[k] - w[k]).expand().is_zero()) return false;
  return true;
}

/// A robot with the given joints (XML text) and links named in them.
std::string robot(const std::string& links, const std::string& joints) {
  std::string out = "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n";
  std::istringstream names(links);
  for (std::string l; names >> l;) out += "  <link name=\"" + l + "\"/>\n";
  return out + joints + "</robot>\n";
}

std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& inner = "") {
  return "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child + "\"/>\n" + inner + "  </joint>\n";
}

/// The message of the InputError parse_urdf throws for `text` (empty if it throws none).
std::string error_of(const std::string& text, const manipulators::UrdfChainOptions& options = {}) {
  try {
    manipulators::parse_urdf(text, "bad.urdf", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

BOOST_AUTO_TEST_CASE(ur5_is_read_exactly) {
  const manipulators::Chain c = manipulators::load_robot(urdf_path("ur5"));
  BOOST_TEST(c.name == "ur5");
  BOOST_REQUIRE(c.size() == 6u);
  BOOST_TEST(c.has_origin_axis());
  const manipulators::OriginAxis& lift = *c.joints[1].origin_axis;
  BOOST_TEST(lift.name == "shoulder_lift_joint");
  BOOST_TEST(same(lift.xyz, manipulators::Vec3{0, numeric(2717, 20000), 0}));  // 0.13585 exactly
  BOOST_TEST(same(lift.rpy, manipulators::Vec3{0, GiNaC::Pi / 2, 0}));
  BOOST_TEST(same(lift.axis, manipulators::Vec3{0, 1, 0}));
  BOOST_TEST(same(c.joints[0].origin_axis->xyz, manipulators::Vec3{0, 0, numeric(89159, 1000000)}));
  BOOST_TEST(c.joints[0].variable == "q1");
  BOOST_TEST((c.joints[0].limits.hi - numeric(628318530718, 100000000000)).is_zero());
  BOOST_REQUIRE(c.tool_origin.has_value());
  BOOST_TEST(c.tool_origin->name == "ee_fixed_joint");
  BOOST_TEST(same(c.tool_origin->xyz, manipulators::Vec3{0, numeric(823, 10000), 0}));
  BOOST_TEST(same(c.tool_origin->rpy, manipulators::Vec3{0, 0, GiNaC::Pi / 2}));
  // Three right angles written as 1.5707963267948966: each snap is reported with the original text.
  BOOST_REQUIRE(c.assumptions.size() == 3u);
  BOOST_TEST(contains(c.assumptions[0], "shoulder_lift_joint"));
  BOOST_TEST(contains(c.assumptions[0], "1.5707963267948966 taken as pi/2"));
  BOOST_CHECK_THROW(manipulators::to_dh_file(c), InputError);
}

BOOST_AUTO_TEST_CASE(puma560_folds_fixed_joints) {
  const manipulators::Chain c = manipulators::load_robot(urdf_path("puma560"));
  BOOST_REQUIRE(c.size() == 6u);
  // The fixed pedestal (0.672 m, no rotation) adds to joint 1's origin exactly.
  BOOST_TEST(same(c.joints[0].origin_axis->xyz, manipulators::Vec3{0, 0, numeric(84, 125)}));
  BOOST_TEST(c.joints[0].origin_axis->fixed_before.empty());
  BOOST_TEST(same(c.joints[3].origin_axis->rpy, manipulators::Vec3{-GiNaC::Pi / 2, 0, 0}));
  BOOST_REQUIRE(c.tool_origin.has_value());
  BOOST_TEST(same(c.tool_origin->xyz, manipulators::Vec3{0, 0, numeric(7, 125)}));
  BOOST_TEST(c.description == "URDF chain from link world to link flange");
}

BOOST_AUTO_TEST_CASE(rotated_fixed_joints_are_kept_before_the_origin) {
  const std::string text = robot(
      "a b c d",
      joint("f", "fixed", "a", "b", "    <origin xyz=\"0.1 0 0\" rpy=\"0.3 0 0\"/>\n") +
          joint("j", "continuous", "b", "c",
                "    <origin xyz=\"0 0.2 0\" rpy=\"0 0 0.25\"/>\n    <axis xyz=\"3 4 0\"/>\n") +
          joint("p", "prismatic", "c", "d",
                "    <axis xyz=\"0 0 -2\"/>\n    <limit lower=\"-0.5\" upper=\"0.5\" effort=\"1\" "
                "velocity=\"1\"/>\n"));
  const manipulators::Chain c = manipulators::parse_urdf(text, "t.urdf");
  BOOST_REQUIRE(c.size() == 2u);
  const manipulators::OriginAxis& g = *c.joints[0].origin_axis;
  BOOST_REQUIRE(g.fixed_before.size() == 1u);
  BOOST_TEST(same(g.fixed_before[0][0], manipulators::Vec3{numeric(1, 10), 0, 0}));
  BOOST_TEST(same(g.fixed_before[0][1],
                  manipulators::Vec3{numeric(3, 10), 0, 0}));  // a constant angle of its own
  BOOST_TEST(same(g.rpy, manipulators::Vec3{0, 0, numeric(1, 4)}));
  BOOST_TEST(same(g.axis, manipulators::Vec3{numeric(3, 5), numeric(4, 5), 0}));
  BOOST_TEST((c.joints[0].limits.hi - GiNaC::Pi).is_zero());  // continuous: [-pi, pi]
  BOOST_TEST((c.joints[1].type == JointType::prismatic));
  BOOST_TEST(same(c.joints[1].origin_axis->axis, manipulators::Vec3{0, 0, -1}));
  BOOST_TEST((c.joints[1].limits.lo + numeric(1, 2)).is_zero());
  BOOST_TEST(c.assumptions.empty());
  BOOST_TEST(!c.tool_origin.has_value());
}

BOOST_AUTO_TEST_CASE(axis_defaults_and_tiny_angles) {
  const std::string text =
      robot("a b", joint("j", "revolute", "a", "b",
                         "    <origin rpy=\"1e-12 0 -3.1415926535\"/>\n    <limit lower=\"0\" "
                         "upper=\"0\" effort=\"1\" velocity=\"1\"/>\n"));
  const manipulators::Chain c = manipulators::parse_urdf(text, "t.urdf");
  BOOST_TEST(
      same(c.joints[0].origin_axis->axis, manipulators::Vec3{1, 0, 0}));  // URDF's default axis
  BOOST_TEST(same(c.joints[0].origin_axis->rpy, manipulators::Vec3{0, 0, -GiNaC::Pi}));
  BOOST_REQUIRE(c.assumptions.size() == 3u);  // roll 1e-12 -> 0, yaw -> -pi, unusable limits
  BOOST_TEST(contains(c.assumptions[0], "roll 1e-12 taken as 0 exactly"));
  BOOST_TEST(contains(c.assumptions[1], "-3.1415926535 taken as -pi"));
  BOOST_TEST(contains(c.assumptions[2], "<limit"));
}

BOOST_AUTO_TEST_CASE(truncated_angles_snap_to_multiples_of_a_quarter_turn) {
  // Published descriptions write 1.57, 3.14159, -1.5708 and 0.785 for multiples of pi/4.
  const std::string text = robot(
      "a b", joint("j", "continuous", "a", "b", "    <origin rpy=\"1.57 3.14159 -0.785\"/>\n"));
  const manipulators::Chain c = manipulators::parse_urdf(text, "t.urdf");
  BOOST_TEST(same(c.joints[0].origin_axis->rpy,
                  manipulators::Vec3{GiNaC::Pi / 2, GiNaC::Pi, -GiNaC::Pi / 4}));
  BOOST_REQUIRE(c.assumptions.size() == 3u);
  BOOST_TEST(contains(c.assumptions[0], "roll 1.57 taken as pi/2 exactly (difference 0.0008 rad"),
             c.assumptions[0]);
  BOOST_TEST(
      contains(c.assumptions[1], "pitch 3.14159 taken as pi exactly (difference 2.7e-06 rad"),
      c.assumptions[1]);
  BOOST_TEST(contains(c.assumptions[2], "yaw -0.785 taken as -pi/4 exactly"), c.assumptions[2]);
  // --angles as-written keeps the rationals; a tolerance of 1e-4 keeps 1.57 (8e-4 away) only.
  const manipulators::Chain w = manipulators::parse_urdf(
      text, "t.urdf",
      manipulators::UrdfChainOptions{"", "", manipulators::AngleReading{true, 1e-3}});
  BOOST_TEST(
      same(w.joints[0].origin_axis->rpy,
           manipulators::Vec3{numeric(157, 100), numeric(314159, 100000), numeric(-157, 200)}));
  BOOST_TEST(w.assumptions.empty());
  const manipulators::Chain t = manipulators::parse_urdf(
      text, "t.urdf",
      manipulators::UrdfChainOptions{"", "", manipulators::AngleReading{false, 1e-4}});
  BOOST_TEST(same(t.joints[0].origin_axis->rpy,
                  manipulators::Vec3{numeric(157, 100), GiNaC::Pi, numeric(-157, 200)}));
  BOOST_TEST(t.assumptions.size() == 1u);
}

BOOST_AUTO_TEST_CASE(degrees_written_in_a_urdf_warn_and_stay_radians) {
  const std::string text = robot(
      "a b c d",
      joint("j", "revolute", "a", "b",
            "    <origin rpy=\"90 0 0\"/>\n    <limit lower=\"-180\" upper=\"180\" effort=\"1\" "
            "velocity=\"1\"/>\n") +
          joint("ur", "revolute", "b", "c",
                "    <origin rpy=\"0 -6.2832 0\"/>\n    <limit lower=\"-6.2832\" "
                "upper=\"6.28318530718\" effort=\"1\" velocity=\"1\"/>\n") +
          joint("p", "prismatic", "c", "d",
                "    <limit lower=\"0\" upper=\"40\" effort=\"1\" velocity=\"1\"/>\n"));
  const manipulators::Chain c = manipulators::parse_urdf(text, "d.urdf");
  BOOST_TEST(same(c.joints[0].origin_axis->rpy, manipulators::Vec3{90, 0, 0}));  // as written
  BOOST_TEST((c.joints[0].limits.lo + 180).is_zero());
  std::string all;
  for (const std::string& a : c.assumptions) all += a + "\n";
  BOOST_TEST_INFO("assumptions:\n" << all);
  // None for UR's full turns (the rpy one is snapped to -2 pi, as before) or the prismatic stroke.
  BOOST_REQUIRE(c.assumptions.size() == 4u);
  BOOST_TEST(contains(c.assumptions[3], "pitch -6.2832 taken as -2*pi exactly"));
  BOOST_REQUIRE(c.warnings.size() == 3u);
  BOOST_TEST((c.warnings[0].severity == Severity::warning));
  BOOST_TEST(c.warnings[0].located() == c.assumptions[0]);
  BOOST_TEST(c.assumptions[0] ==
             "d.urdf:10:13: joint 'j' <origin> rpy roll = 90 is read in radians (5156.6 degrees); "
             "URDF angles are radians: write 1.5707963 if 90 degrees were meant");
  BOOST_TEST(contains(c.assumptions[1],
                      "d.urdf:11:12: joint 'j' <limit> lower = -180 is read in "
                      "radians (-10313.2 degrees)"));
  BOOST_TEST(contains(c.assumptions[1], "write -3.1415927 if -180 degrees were meant"));
  BOOST_TEST(c.assumptions[2].rfind("d.urdf:11:25: joint 'j' <limit> upper = 180 ", 0) == 0);
}

BOOST_AUTO_TEST_CASE(urdf_decimals_near_sixths_of_a_turn_get_a_hint) {
  const std::string text =
      robot("a b", joint("j", "continuous", "a", "b", "    <origin rpy=\"0 1.0472 1.5708\"/>\n"));
  const manipulators::Chain c = manipulators::parse_urdf(text, "s.urdf");
  BOOST_TEST(same(c.joints[0].origin_axis->rpy,
                  manipulators::Vec3{0, numeric(1309, 1250), GiNaC::Pi / 2}));
  BOOST_REQUIRE(c.assumptions.size() == 2u);
  BOOST_TEST(
      c.assumptions[0] ==
          "s.urdf:8:13: joint 'j' <origin> rpy pitch = 1.0472 is 2.4e-06 from pi/3, which a "
          "URDF cannot write exactly: it is kept as written; write 60deg in a DH file for an "
          "exact analysis (the cosine and sine of pi/3 are in Q(sqrt(3)))",
      c.assumptions[0]);
  BOOST_TEST(contains(c.assumptions[1], "yaw 1.5708 taken as pi/2 exactly"), c.assumptions[1]);
  BOOST_REQUIRE(c.warnings.size() == 1u);
  BOOST_TEST((c.warnings[0].severity == Severity::note));
  BOOST_TEST(c.warnings[0].format().rfind("s.urdf:8:13: note: joint 'j' <origin> rpy pitch", 0) ==
             0);
}

BOOST_AUTO_TEST_CASE(chain_selection) {
  const std::string tree =
      robot("base arm1 arm2 hand finger_l finger_r",
            joint("j1", "revolute", "base", "arm1",
                  "    <axis xyz=\"0 0 1\"/>\n    <limit lower=\"-1\" upper=\"1\" effort=\"1\" "
                  "velocity=\"1\"/>\n") +
                joint("j2", "revolute", "arm1", "arm2",
                      "    <axis xyz=\"0 1 0\"/>\n    <limit lower=\"-1\" upper=\"1\" effort=\"1\" "
                      "velocity=\"1\"/>\n") +
                joint("wrist", "fixed", "arm2", "hand") +
                joint("fl", "prismatic", "hand", "finger_l",
                      "    <limit lower=\"0\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/>\n") +
                joint("fr", "prismatic", "hand", "finger_r",
                      "    <limit lower=\"0\" upper=\"0.04\" effort=\"1\" velocity=\"1\"/>\n"));
  const std::string branching = error_of(tree);
  BOOST_TEST(contains(branching, "branches below 'base'"));
  BOOST_TEST(contains(branching, "finger_l, finger_r"));
  BOOST_TEST(manipulators::parse_urdf(tree, "t.urdf", {"", "hand", {}}).size() == 2u);
  BOOST_TEST(manipulators::parse_urdf(tree, "t.urdf", {"", "finger_l", {}}).size() == 3u);
  BOOST_TEST(manipulators::parse_urdf(tree, "t.urdf", {"arm1", "finger_r", {}}).size() == 2u);
  BOOST_TEST(contains(error_of(tree, {"", "hanf", {}}), "did you mean 'hand'"));
  BOOST_TEST(contains(error_of(tree, {"arm2", "arm1", {}}), "is not below link 'arm2'"));
  BOOST_TEST(
      contains(error_of(tree, {"arm2", "hand", {}}), "no revolute, continuous or prismatic joint"));
  // --base/--tip belong to URDF files only.
  BOOST_CHECK_THROW(manipulators::load_robot("puma560", {"", "x", {}}), InputError);
}

BOOST_AUTO_TEST_CASE(bad_files_name_the_element) {
  const std::string limit = "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n";
  struct Case {
    std::string what, text, expected;
  };
  const std::vector<Case> cases{
      {"malformed XML", "<robot name=\"x\"><link name=\"a\"></robot>", "malformed XML"},
      {"no robot", "<model/>", "no <robot> element"},
      {"missing parent", robot("b", joint("j_orphan", "revolute", "ghost", "b", limit)),
       "j_orphan"},
      {"cycle",
       robot("a b", joint("j_ab", "revolute", "a", "b", limit) +
                        joint("j_ba", "revolute", "b", "a", limit)),
       "form a cycle"},
      {"two parents",
       robot("a b c", joint("j1", "fixed", "a", "c") + joint("j2", "fixed", "b", "c")),
       "link 'c' is the child of both joint 'j1' and joint 'j2'"},
      {"floating", robot("a b", joint("j_float", "floating", "a", "b")),
       "joint 'j_float' is floating"},
      {"planar", robot("a b", joint("j_plane", "planar", "a", "b", limit)),
       "joint 'j_plane' is planar"},
      {"mimic",
       robot("a b c",
             joint("j1", "revolute", "a", "b", limit) +
                 joint("j_copy", "revolute", "b", "c", limit + "    <mimic joint=\"j1\"/>\n")),
       "joint 'j_copy' mimics joint 'j1'"},
      {"unknown type", robot("a b", joint("j_odd", "helical", "a", "b")), "j_odd"},
      {"non-numeric origin",
       robot("a b", joint("j_text", "revolute", "a", "b", "    <origin xyz=\"0 x 0\"/>\n" + limit)),
       "j_text"},
      {"irrational axis",
       robot("a b", joint("j_diag", "revolute", "a", "b", "    <axis xyz=\"1 1 0\"/>\n" + limit)),
       "joint 'j_diag': the axis has length"},
      {"zero axis",
       robot("a b", joint("j_zero", "revolute", "a", "b", "    <axis xyz=\"0 0 0\"/>\n" + limit)),
       "j_zero"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.text);
    BOOST_TEST(contains(message, c.expected), c.what << ": " << message);
    BOOST_TEST(contains(message, "bad.urdf"), c.what << ": names the file: " << message);
  }
  // Element positions where TinyXML knows them.
  BOOST_TEST(contains(error_of(robot("a b", joint("j_float", "floating", "a", "b"))),
                      "bad.urdf:5:3: error:"));
}

BOOST_AUTO_TEST_CASE(the_program_exits_2_naming_the_element) {
  test::ScratchDir dir("singscope-urdf");
  const std::string limit = "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n";
  const std::vector<std::pair<std::string, std::string>> files{
      {"<robot name=\"x\"><link name=\"a\"></robot>", "malformed XML"},
      {robot("b", joint("j_orphan", "revolute", "ghost", "b", limit)), "j_orphan"},
      {robot("a b", joint("j_ab", "revolute", "a", "b", limit) +
                        joint("j_ba", "revolute", "b", "a", limit)),
       "j_ab"},
      {robot("a b", joint("j_float", "floating", "a", "b")), "j_float"},
      {robot("a b",
             joint("j_text", "revolute", "a", "b", "    <origin rpy=\"0 0 pi\"/>\n" + limit)),
       "j_text"},
  };
  int k = 0;
  for (const auto& [text, name] : files) {
    const auto path = dir.path() / ("bad" + std::to_string(k++) + ".urdf");
    test::write_file(path, text);
    for (const char* verb : {"analyze", "jacobian", "sample", "check --require generic"}) {
      const test::SplitResult r = test::run_split(
          std::string(SINGSCOPE_EXE) + " " + verb + " " + test::quoted(path), dir.path());
      BOOST_TEST(r.status == 2, verb << " " << name << ": " << r.err);
      BOOST_TEST(r.out.empty(), verb << " " << name);
      BOOST_TEST(contains(r.err, name), verb << ": " << r.err);
      BOOST_TEST(contains(r.err, "error:"), verb << ": " << r.err);
    }
  }
  const test::SplitResult branching = test::run_split(
      std::string(SINGSCOPE_EXE) + " jacobian " + test::quoted(urdf_path("ur5")) + " --tip nowhere",
      dir.path());
  BOOST_TEST(branching.status == 2);
  BOOST_TEST(contains(branching.err, "--tip 'nowhere'"));
  const test::SplitResult ok =
      test::run_split(std::string(SINGSCOPE_EXE) + " jacobian " +
                          test::quoted(urdf_path("puma560")) + " --base base_link --tip link6",
                      dir.path());
  BOOST_TEST(ok.status == 0, ok.err);
}
