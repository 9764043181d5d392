// The text and Markdown renderers and the format dispatcher: Markdown snapshots of two arms
// (byte for byte; SINGSCOPE_UPDATE_SNAPSHOTS=1 rewrites them), content order, partial analyses
// labelled in every format, no timings unless asked for.
#define BOOST_TEST_MODULE reports_render
#include <boost/test/unit_test.hpp>
#include <cstdlib>

#include "sample_analyses.hpp"
#include "singscope/reports/json_report.hpp"
#include "singscope/reports/render.hpp"
#include "tests/support/test_support.hpp"

namespace {

using namespace singscope;
using namespace singscope::test;

/// Compares `actual` with the stored snapshot, or rewrites it when SINGSCOPE_UPDATE_SNAPSHOTS=1.
void check_snapshot(const std::string& name, const std::string& actual) {
  const auto path = source_dir() / "tests/reports/snapshots" / name;
  const char* update = std::getenv("SINGSCOPE_UPDATE_SNAPSHOTS");
  if (update != nullptr && std::string(update) == "1") {
    write_file(path, actual);
    BOOST_TEST_MESSAGE("rewrote " << path);
    return;
  }
  BOOST_REQUIRE_MESSAGE(
      std::filesystem::exists(path),
      "missing snapshot " << path << " (run with SINGSCOPE_UPDATE_SNAPSHOTS=1 to create it)");
  const std::string expected = read_file(path);
  if (expected == actual) return;
  std::size_t at = 0;
  while (at < expected.size() && at < actual.size() && expected[at] == actual[at]) ++at;
  const std::size_t line = static_cast<std::size_t>(std::count(
                               actual.begin(), actual.begin() + static_cast<long>(at), '\n')) +
                           1;
  BOOST_ERROR("output differs from "
              << path << " at line " << line
              << ":\n  expected: " << expected.substr(at - std::min<std::size_t>(at, 40), 120)
              << "\n  actual:   " << actual.substr(at - std::min<std::size_t>(at, 40), 120)
              << "\n(rerun with SINGSCOPE_UPDATE_SNAPSHOTS=1 if the change is intended)");
}

std::size_t position(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  BOOST_TEST(at != std::string::npos, "missing: " << what);
  return at;
}

}  // namespace

BOOST_AUTO_TEST_CASE(markdown_snapshots) {
  check_snapshot("puma560.md",
                 reports::render_markdown(puma560(), reports::RenderOptions{false, "puma560"}));
  check_snapshot("scara.md",
                 reports::render_markdown(scara(), reports::RenderOptions{false, "scara"}));
}

BOOST_AUTO_TEST_CASE(singular_set_section_in_text_and_markdown) {
  const std::string text = reports::render_text(redundant7());
  BOOST_TEST(
      text.find("Singular set\n  Where J has rank below 6: 2 families, the complete list.") !=
          std::string::npos,
      text);
  BOOST_TEST(text.find("F2: sin(q2) = 0, cos(q3) = 0") != std::string::npos, text);
  BOOST_TEST(text.find("witness (exact): q1 = 0, q4 = 0") != std::string::npos);
  const std::string md = reports::render_markdown(redundant7());
  BOOST_TEST(md.find("## Singular set") != std::string::npos);
  BOOST_TEST(md.find("| F2 | `sin(q2)`, `cos(q3)` | 5 | 2 | 2 | 5 | yes | no (proved) | wrist |") !=
                 std::string::npos,
             md);
  BOOST_TEST(md.find("| F1 | `sin(q4)` | 6 | 1 | 2 | 5 | yes | yes | elbow |") != std::string::npos,
             md);
  // The joint limits per family: how it was decided, and the point inside.
  BOOST_TEST(text.find("joint limits: the family's exact witness lies inside the joint limits; "
                       "inside at q1 = 0, q4 = 0 (exact)") != std::string::npos,
             text);
  BOOST_TEST(text.find("joint limits: no real point of the family lies inside the joint limits: q3 "
                       "stays in [-1, 1]") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_family_without_real_points_shows_no_rank_or_class) {
  // 17 sin(q6) + 22 = 0 has no real point: no witness gave a rank (-1), so the table shows "-"
  // for the rank, the expected codimension and the class rather than -1, 0 and "coupled".
  reports::Analysis a = redundant7();
  reports::SingularComponentReport none;
  none.equations = {"17*sin(q6)+22"};
  none.dimension = 6;
  none.codimension = 1;
  none.expected_codimension = 0;
  none.rank_on_component = -1;
  none.real = false;
  none.klass = FactorClass::coupled;
  none.meaning = "no real point of this family was found, so its class is not checked";
  none.within_limits = false;
  none.limits_method = "the family has no real point";
  a.singular_set->components.push_back(none);
  const std::string text = reports::render_text(a);
  BOOST_TEST(
      text.find("F3  6    1      -         -     no (proved)  no (proved)  -") != std::string::npos,
      text);
  const std::string md = reports::render_markdown(a);
  BOOST_TEST(md.find("| F3 | `17*sin(q6)+22` | 6 | 1 | - | - | no (proved) | no (proved) | - |") !=
                 std::string::npos,
             md);
  const std::string tex = reports::render_latex(a);
  BOOST_TEST(tex.find("& 6 & 1 & - & - & no (proved) & no (proved) & - \\\\") != std::string::npos,
             tex);
}

BOOST_AUTO_TEST_CASE(family_pictures_in_the_singular_set_section) {
  const reports::Analysis a = redundant7();
  const std::string md = reports::render_markdown(a, reports::RenderOptions{false, "srs"});
  const auto picture = md.find(
      "![F2 in the (q2, q3) slice through its witness, over normalised σ_min](srs-family2.svg)");
  BOOST_TEST_REQUIRE(picture != std::string::npos, md);
  // In the singular-set section, before the genericity section, with its caption below.
  BOOST_TEST(picture > md.find("## Singular set"));
  BOOST_TEST(picture < md.find("## Genericity"));
  BOOST_TEST(md.find("Red: cos(q3) = 0, equation 2 of F2's 2", picture) != std::string::npos);
  BOOST_TEST(md.find("so that metres and millimetres give the same picture", picture) !=
             std::string::npos);
  // Without a picture stem there are no files to reference.
  BOOST_TEST(reports::render_markdown(a).find("family2.svg") == std::string::npos);
  BOOST_TEST(reports::render_text(a, reports::RenderOptions{false, "srs"})
                 .find("picture: srs-family2.svg\n  F2 in the (q2, q3) slice") !=
             std::string::npos);
  BOOST_TEST(reports::picture_file_name("srs", a.family_pictures.at(0)) == "srs-family2.svg");
}

BOOST_AUTO_TEST_CASE(text_snapshots) {
  check_snapshot("puma560.txt", reports::render_text(puma560()));
  check_snapshot("scara.txt", reports::render_text(scara()));
}

BOOST_AUTO_TEST_CASE(markdown_content_and_order) {
  const std::string md = reports::render_markdown(puma560(), reports::RenderOptions{false, "puma"});
  const auto arm = position(md, "## The arm");
  const auto det = position(md, "## Singularities");
  const auto gen = position(md, "## Genericity");
  const auto num = position(md, "## Numeric verification");
  const auto how = position(md, "## How it was computed");
  BOOST_TEST((arm < det && det < gen && gen < num && num < how));
  position(md, "$$\\det J = -a_{2} \\, s_{5} \\, \\left(a_{3} s_{3} + d_{4} c_{3}\\right)");
  position(md, "![s3 = 0 in the (q2, q3) slice, over normalised σ_min](puma-factor3.svg)");
  position(md, "![s1 = 0 in the (q4, q5) slice, over normalised σ_min](puma-factor1.svg)");
  position(md, "| `q3` | R | $a_{3}$ | $-\\frac{\\pi}{2}$ | $d_{3}$ | $0$ | `[-pi, pi]` |");
  position(md, "`q2 = pi/2, q3 = -atan(4318/203)`; rank of J there: 1; inside the joint limits");
  BOOST_TEST(md.find("> [!WARNING]") == std::string::npos);  // the numeric check agrees
  // Without a picture stem there are no file references (nothing was written beside a report).
  BOOST_TEST(reports::render_markdown(puma560()).find("![") == std::string::npos);
  // A '|' in text is escaped inside table cells... and kept as is in prose.
  const std::string scara_md = reports::render_markdown(scara());
  position(scara_md, "The two links are in line | stretched");
  position(scara_md, "| **conditional** |");
}

BOOST_AUTO_TEST_CASE(disagreement_is_loud) {
  reports::Analysis a = puma560();
  a.numeric->unexplained_near_singular = 3;
  a.numeric->spurious_factors = 1;
  a.numeric->notes = {"3 near-singular samples lie on no factor's zero set"};
  const std::string md = reports::render_markdown(a);
  position(
      md,
      "> [!WARNING]\n> **The numeric check disagrees with the symbolic result:** 3 unexplained");
  position(md, "| unexplained near-singular samples | **3** |");
  const std::string text = reports::render_text(a);
  position(text, "!! DISAGREEMENT: 3 unexplained near-singular samples, 1 spurious factors");
  position(text, "!! 3 near-singular samples lie on no factor's zero set");
  position(reports::render_latex(a),
           "\\textbf{The numeric check disagrees with the symbolic result:}");
}

BOOST_AUTO_TEST_CASE(partial_analysis_is_labelled_at_the_top_of_every_format) {
  reports::Analysis a = scara();
  a.complete = false;
  a.notes = {"genericity: --timeout 5 reached during elimination"};
  const std::string text = reports::render_text(a);
  BOOST_TEST(text.find("!! PARTIAL ANALYSIS") < text.find("Arm\n"));
  const std::string md = reports::render_markdown(a);
  BOOST_TEST(md.find("**Partial analysis:**") < md.find("## The arm"));
  position(md, "> - genericity: --timeout 5 reached during elimination");
  const std::string tex = reports::render_latex(a);
  BOOST_TEST(tex.find("\\textbf{Partial analysis:}") < tex.find("\\section{The arm}"));
  const std::string json = reports::render_json(a);
  BOOST_TEST(json.find("\"complete\": false") < json.find("\"manipulator\""));
  BOOST_TEST(reports::render_text(scara()).find("PARTIAL") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(timings_only_when_asked_and_output_is_reproducible) {
  const reports::Analysis a = puma560();
  for (reports::Format f :
       {reports::Format::text, reports::Format::md, reports::Format::tex, reports::Format::json}) {
    const std::string plain = reports::render(a, f);
    BOOST_TEST(plain == reports::render(a, f), reports::format_name(f));
    BOOST_TEST(plain.find("timings") == std::string::npos, reports::format_name(f));
    BOOST_TEST(plain.find("0.0645") == std::string::npos, reports::format_name(f));
    const std::string timed = reports::render(a, f, reports::RenderOptions{true, ""});
    BOOST_TEST(timed.find("0.0645") != std::string::npos, reports::format_name(f));
  }
}

BOOST_AUTO_TEST_CASE(format_names) {
  BOOST_TEST((reports::format_from_string("text") == reports::Format::text));
  BOOST_TEST((reports::format_from_string("md") == reports::Format::md));
  BOOST_TEST((reports::format_from_string("markdown") == reports::Format::md));
  BOOST_TEST((reports::format_from_string("tex") == reports::Format::tex));
  BOOST_TEST((reports::format_from_string("latex") == reports::Format::tex));
  BOOST_TEST((reports::format_from_string("json") == reports::Format::json));
  BOOST_TEST(!reports::format_from_string("html").has_value());
  BOOST_TEST(!reports::format_from_string("").has_value());
  for (reports::Format f :
       {reports::Format::text, reports::Format::md, reports::Format::tex, reports::Format::json})
    BOOST_TEST((reports::format_from_string(reports::format_name(f)) == f));
  BOOST_TEST(reports::render(puma560(), reports::Format::json) == reports::render_json(puma560()));
  BOOST_TEST(reports::picture_file_name("out/report", puma560().pictures[0]) ==
             "out/report-factor3.svg");
}

BOOST_AUTO_TEST_CASE(text_report_is_aligned_and_complete) {
  const std::string text = reports::render_text(puma560(), reports::RenderOptions{false, "puma"});
  position(text, "singscope report: PUMA 560\n");
  position(text,
           "  det J = -a2 * sin(q5) * (a3*sin(q3)+d4*cos(q3)) * "
           "(a2*cos(q2)+a3*cos(q2+q3)-d4*sin(q2+q3))\n");
  position(text, "  s1  sin(q5)                                 wrist     q5      1\n");
  position(text, "  positioning part (q1 q2 q3; task position): NOT generic\n");
  position(text,
           "      witness: q2 = pi/2, q3 = -atan(4318/203), rank 1, inside the joint limits\n");
  position(text, "picture: puma-factor3.svg");
  for (std::size_t at = text.find(" \n"); at != std::string::npos; at = std::string::npos)
    BOOST_ERROR("trailing blank at offset " << at);
}

// A degenerate case proved false at the design's values is the family's, not this design's: the
// text, Markdown and LaTeX reports leave it out of "assuming not" (the JSON keeps both lists).
BOOST_AUTO_TEST_CASE(degenerate_cases_false_at_the_values_are_left_out) {
  reports::Analysis a = scara();
  a.genericity[0].degenerate_if = {"a1 = 0", "a3 = 0"};
  a.genericity[0].degenerate_if_false_at_values = {"a1 = 0"};
  const std::string text = reports::render_text(a);
  BOOST_TEST(text.find("assuming not: a3 = 0 (degenerate)") != std::string::npos, text);
  const std::string md = reports::render_markdown(a);
  BOOST_TEST(md.find("- assumed away (degenerate): `a3 = 0`\n") != std::string::npos, md);
  const std::string tex = reports::render_latex(a);
  BOOST_TEST(tex.find("assumed away (degenerate): \\texttt{a3 = 0}\n") != std::string::npos, tex);
  const std::string json = reports::render_json(a);
  const std::size_t key = json.find("\"degenerate_if_false_at_values\"");
  BOOST_TEST_REQUIRE(key != std::string::npos, json);
  BOOST_TEST(json.find("\"a1 = 0\"", key) < json.find(']', key), json);
  a.genericity[0].degenerate_if_false_at_values = {"a1 = 0", "a3 = 0"};
  BOOST_TEST(reports::render_text(a).find("assuming not") == std::string::npos);
  BOOST_TEST(reports::render_markdown(a).find("- assumed away") == std::string::npos);
}
