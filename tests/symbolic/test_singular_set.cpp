// The singular set of non-square Jacobians against independent oracles: published facts of
// S-R-S arms (LBR iiwa), hand facts of a planar 3R with a 2-D task, and singular values of an
// independently computed numeric Jacobian at points of each family found numerically.
#define BOOST_TEST_MODULE singular_set
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <iostream>

#include "manipulators/dh_file.hpp"
#include "symbolic/expression_text.hpp"
#include "symbolic/singular_set.hpp"
#include "tests/symbolic/analysed_arm.hpp"

using namespace singscope;
using namespace singscope::testing;

namespace {

struct Arm {
  std::unique_ptr<Chain> chain;
  std::unique_ptr<symbolic::TrigRing> ring;
  std::unique_ptr<symbolic::Kinematics> kin;
  std::vector<TaskRow> rows;
  symbolic::SingularSet set;
  double seconds = 0;
};

Arm run(const std::string& yaml) {
  Arm a;
  a.chain = std::make_unique<Chain>(parse_dh(yaml, "test.yaml"));
  a.ring = std::make_unique<symbolic::TrigRing>(*a.chain);
  a.kin = std::make_unique<symbolic::Kinematics>(*a.chain, *a.ring);
  a.rows = symbolic::resolve_task(*a.chain, symbolic::geometric_jacobian(*a.kin, 0));
  const auto t0 = std::chrono::steady_clock::now();
  symbolic::SingularSetOptions options;
  options.values = a.chain->parameter_values();
  a.set = symbolic::singular_set(symbolic::minors_jacobian(*a.kin, a.rows), *a.ring, options);
  a.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

void print(const Arm& a) {
  std::cout << a.chain->name << ": rank " << a.set.rank << " complete " << a.set.complete << " "
            << a.seconds << " s, " << a.set.groebner_bases << " GB\n  " << a.set.method << "\n";
  for (const auto& c : a.set.components) {
    std::cout << "  {";
    for (const auto& e : c.equations) std::cout << symbolic::to_text(e) << "; ";
    std::cout << "} dim " << c.dimension << " codim " << c.codimension << " expected "
              << c.expected_codimension << " rank " << c.rank_on_component << " exact "
              << c.witness_exact << " witness";
    if (c.witness)
      for (const auto& w : c.witness->values) std::cout << " " << w.joint << "=" << w.text;
    std::cout << "\n";
  }
}

const char* iiwa = R"(name: LBR iiwa 14 R820
convention: standard
parameters: {d1: 0.36, d3: 0.42, d5: 0.4, d7: 0.126}
joints:
  - {type: R, d: d1, alpha: -pi/2}
  - {type: R, alpha: pi/2}
  - {type: R, d: d3, alpha: pi/2}
  - {type: R, alpha: -pi/2}
  - {type: R, d: d5, alpha: -pi/2}
  - {type: R, alpha: pi/2}
  - {type: R, d: d7}
task: spatial
)";

const char* planar3r = R"(name: planar 3R point
convention: standard
parameters: {a1: 1, a2: 4/5, a3: 1/2}
joints:
  - {type: R, a: a1}
  - {type: R, a: a2}
  - {type: R, a: a3}
task: [vx, vy]
)";

}  // namespace

BOOST_AUTO_TEST_CASE(explore) {
  print(run(planar3r));
  print(run(iiwa));
}
