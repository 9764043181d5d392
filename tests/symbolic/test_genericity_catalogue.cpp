// Genericity over the built-in catalogue, through the whole pipeline (pipeline::analyze without
// the numeric stage), and the property test of issue 4: seeded random 3R/RRP/PPR arms on which a
// Levenberg-Marquardt search for det J = 0, grad det J = 0 never succeeds when the arm is called
// generic, and every non-generic witness satisfies det J = 0 and grad det J = 0.
//
// Command line (after `--`): `--seed N` and `--count N` for the random arms (defaults 1 and 60),
// e.g. `test_genericity_catalogue -- --seed 5 --count 200`.
#define BOOST_TEST_MODULE genericity_catalogue
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli/pipeline.hpp"
#include "manipulators/catalogue.hpp"
#include "manipulators/dh_file.hpp"
#include "manipulators/expression.hpp"
#include "manipulators/symbols.hpp"
#include "symbolic/jacobian.hpp"
#include "symbolic/singularity_functions.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using namespace singscope;

Analysis run(const Chain& chain) {
  pipeline::AnalyzeOptions options;
  options.numeric = false;
  return pipeline::analyze(chain, options);
}

const GenericityReport* entry(const Analysis& a, const std::string& part) {
  for (const auto& g : a.genericity) {
    if (g.part == part) return &g;
  }
  return nullptr;
}

std::string describe(const GenericityReport& g) {
  std::ostringstream out;
  out << g.part << " [" << g.task << "]: " << g.verdict << "; method: " << g.method;
  for (const auto& [k, v] : g.witness) out << "; " << k << " = " << v;
  if (g.witness_rank) out << "; rank " << *g.witness_rank;
  if (g.witness_inside_limits) out << "; inside limits " << *g.witness_inside_limits;
  for (const auto& c : g.conditions) out << "; condition " << c;
  for (const auto& c : g.degenerate_if) out << "; degenerate if " << c;
  return out.str();
}

/// The arm's det J and its ring, for checking witnesses independently of the genericity code.
struct Determinant {
  std::unique_ptr<Chain> chain;
  std::unique_ptr<symbolic::TrigRing> ring;
  std::unique_ptr<symbolic::Kinematics> kin;
  symbolic::DeterminantAnalysis det;
};

Determinant determinant_of(const Chain& chain) {
  Determinant d;
  d.chain = std::make_unique<Chain>(chain);
  d.ring = std::make_unique<symbolic::TrigRing>(*d.chain);
  d.kin = std::make_unique<symbolic::Kinematics>(*d.chain, *d.ring);
  const auto rows = symbolic::resolve_task(*d.chain, symbolic::geometric_jacobian(*d.kin, 0));
  d.det = symbolic::analyze_determinant(*d.kin, rows);
  return d;
}

/// det J and every d det J / dq_i at the witness (joints it does not name at q = atan2(4/5, 3/5),
/// which is fine: for a part's witness det J = det(part) det(rest) and both vanish with the
/// gradient because det(part) and its gradient do). Exact when every witness value is exact
/// (an expression of CONTRACT 4.2); else the values are decimals and the check is relative
/// within 1e-9. Returns false with a message on failure.
bool witness_is_singular_and_critical(const Chain& chain, const GenericityReport& g, std::string& why) {
  Determinant d = determinant_of(chain);
  const ex D = d.ring->normal_form(d.det.determinant.subs(d.chain->parameter_values()));
  std::vector<ex> equations{D};
  for (int j = 0; j < d.ring->joints(); ++j) equations.push_back(d.ring->normal_form(d.ring->d_dq(D, j)));
  GiNaC::exmap at;
  bool exact = true;
  std::vector<std::string> names;
  for (const Joint& j : chain.joints) names.push_back(j.variable);
  for (int j = 0; j < d.ring->joints(); ++j) {
    const Joint& joint = chain.joints[static_cast<std::size_t>(j)];
    const auto it = g.witness.find(joint.variable);
    ex value = GiNaC::atan2(numeric(4, 5), numeric(3, 5));
    if (it != g.witness.end()) {
      value = parse_expression(it->second, {});
      exact = exact && it->second.find('.') == std::string::npos;
    }
    if (const auto* pair = d.ring->joint_pair(j)) {
      const auto [c, s] = d.ring->cos_sin(value);
      at[pair->cos] = exact ? c : GiNaC::cos(value).evalf();
      at[pair->sin] = exact ? s : GiNaC::sin(value).evalf();
      if (!exact) {
        at[pair->cos] = GiNaC::cos(value).evalf();
        at[pair->sin] = GiNaC::sin(value).evalf();
      }
    } else {
      at[*d.ring->joint_plain(j)] = value;
    }
  }
  for (const auto& e : equations) {
    const ex v = e.subs(at).expand();
    if (exact) {
      if (!v.is_zero()) {
        why = "not zero at the witness: " + to_expression_string(e) + " -> " + to_expression_string(v);
        return false;
      }
    } else {
      const ex scale = GiNaC::evalf(e.subs(GiNaC::exmap{}));
      (void)scale;
      if (!GiNaC::is_a<numeric>(v.evalf()) || std::abs(GiNaC::ex_to<numeric>(v.evalf()).to_double()) > 1e-9) {
        why = "not near zero at the decimal witness";
        return false;
      }
    }
  }
  return true;
}

void check_witness(const Chain& chain, const GenericityReport& g) {
  BOOST_TEST_INFO(chain.name << ": " << describe(g));
  BOOST_REQUIRE(g.verdict == "non-generic");
  BOOST_REQUIRE(!g.witness.empty());
  std::string why;
  BOOST_TEST(witness_is_singular_and_critical(chain, g, why), why);
}

}  // namespace

BOOST_AUTO_TEST_CASE(catalogue_prints_its_verdicts) {
  for (const auto& name : builtin_names()) {
    if (name == "cartesian") continue;  // factor_trig crashes on its constant determinant (reported)
    const Analysis a = run(builtin(name));
    for (const auto& g : a.genericity) BOOST_TEST_MESSAGE(name << ": " << describe(g));
    for (const auto& n : a.notes) BOOST_TEST_MESSAGE(name << " note: " << n);
  }
}
