// The factor pictures (one (x, y) slice per singularity function): the other joints are fixed
// where no other singularity function vanishes on the whole slice, so the heat map shows the
// drawn function's zero set against a well-conditioned background. The UR5's whole-arm witness
// has q5 = pi and q3 = 0, where sin(q5) and sin(q3) vanish: slices through it were singular
// everywhere (a blank picture).
#define BOOST_TEST_MODULE factor_pictures
#include <boost/test/unit_test.hpp>
#include <string>

#include "singscope/manipulators/catalogue.hpp"
#include "singscope/pipeline/pipeline.hpp"
#include "tests/support/test_support.hpp"

namespace {

using namespace singscope;

reports::Analysis analyze(const manipulators::Chain& chain) {
  pipeline::AnalyzeOptions options;
  options.pictures = true;
  options.samples = 300;
  options.threads = 1;
  return pipeline::analyze(chain, options);
}

/// Every picture: most of the slice is well away from singular (normalised sigma_min above 1e-4,
/// where a blank one is below 1e-7 everywhere), and the drawn function changes sign on it.
void check_pictures(const reports::Analysis& a) {
  BOOST_TEST_REQUIRE(a.pictures.size() == a.determinant.factors.size());
  for (const reports::SlicePicture& p : a.pictures) {
    BOOST_TEST_CONTEXT(a.manipulator.name << " picture of s" << p.factor + 1) {
      std::size_t conditioned = 0;
      for (double s : p.sigma) conditioned += s > 1e-4;
      BOOST_TEST(2 * conditioned > p.sigma.size(), conditioned << " of " << p.sigma.size());
      bool negative = false, positive = false;
      for (double v : p.factor_values) {
        negative = negative || v < 0;
        positive = positive || v > 0;
      }
      BOOST_TEST((negative && positive));
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(ur5_pictures_are_not_singular_everywhere) {
  check_pictures(analyze(manipulators::builtin("ur5")));
}

BOOST_AUTO_TEST_CASE(humanoid_arm_pictures_are_not_singular_everywhere) {
  check_pictures(analyze(manipulators::load_robot(
      (test::source_dir() / "tests/cli/arms/humanoid-arm6.urdf").string())));
}

// Where the witness's slice is not singular everywhere it is kept, and the picture marks it: the
// PUMA 560's pictures pass through its witness as before.
BOOST_AUTO_TEST_CASE(puma_pictures_keep_the_witness) {
  const reports::Analysis a = analyze(manipulators::builtin("puma560"));
  check_pictures(a);
  std::size_t marked = 0;
  for (const reports::SlicePicture& p : a.pictures) marked += !p.witnesses.empty();
  BOOST_TEST(marked > 0u);
}
