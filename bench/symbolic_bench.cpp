// Cost of the symbolic engine (issue 3, "Performance"): Jacobian + det J + factors +
// classification, i.e. one analyze_determinant call including the construction of the trig ring
// and the forward kinematics, for
//   puma560_symbolic  catalogue PUMA 560: lengths are named parameters, results stay symbolic
//                     (target <= 5 ms);
//   ur5_numeric       the catalogue UR5 with its exact decimal lengths written into the joint
//                     table instead of parameters (target <= 20 ms);
//   random6r_rational a fixed seeded 6R with exact rational lengths and offsets and twists with
//                     rational cosine and sine, no parallel or intersecting axes on purpose
//                     (target <= 10 s).
// The task rows (all six: spatial, explicit in each file) are taken outside the timed loop. Counters: the
// engine's own split of the time (jacobian / determinant / factor, seconds per call).
// SINGSCOPE_BENCH_PRINT_RANDOM=1 prints the random arm's DH file on stderr.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "manipulators/catalogue.hpp"
#include "manipulators/dh_file.hpp"
#include "symbolic/jacobian.hpp"
#include "symbolic/kinematics.hpp"
#include "symbolic/singularity_functions.hpp"
#include "symbolic/trig_ring.hpp"

namespace {

using namespace singscope;
using namespace singscope::symbolic;

constexpr const char* ur5_numeric_yaml = R"(name: UR5 (numeric)
description: catalogue ur5 with the lengths written into the joint table
convention: standard
joints:
  - {type: R, d: 0.089159, alpha: pi/2}
  - {type: R, a: -0.425}
  - {type: R, a: -0.39225}
  - {type: R, d: 0.10915, alpha: pi/2}
  - {type: R, d: 0.09465, alpha: -pi/2}
  - {type: R, d: 0.0823}
task: spatial
)";

/// A seeded 6R: a, d uniform in {-0.50, ..., 0.50} \ {0} (hundredths), twists and offsets
/// +-atan(p/q) or +-(pi/2 + atan(p/q)) for a Pythagorean ratio p/q (exact rational cos and sin; the
/// ring gives pi + atan(p/q) a symbolic pair of its own, so that form is avoided), drawn from the
/// engine's raw output so the table is the same on every platform.
std::string random_6r_yaml(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto draw = [&](std::uint64_t n) { return rng() % n; };
  const auto length = [&] {
    std::int64_t v = 0;
    while (v == 0) v = static_cast<std::int64_t>(draw(101)) - 50;
    std::ostringstream os;
    os << (v < 0 ? "-" : "") << "0." << (std::abs(v) < 10 ? "0" : "") << std::abs(v);
    return os.str();
  };
  static constexpr const char* ratios[] = {"3/4", "4/3", "5/12", "12/5", "8/15", "15/8", "7/24", "24/7", "20/21", "21/20"};
  const auto angle = [&] {
    static constexpr const char* forms[] = {"atan(", "-atan(", "pi/2 + atan(", "-pi/2 - atan("};
    const char* r = ratios[draw(std::size(ratios))];
    std::ostringstream os;
    os << forms[draw(4)] << r << ')';
    return os.str();
  };
  std::ostringstream y;
  y << "name: random 6R (seed " << seed << ")\nconvention: standard\njoints:\n";
  for (int i = 0; i < 6; ++i) {
    const std::string a = length(), d = length(), alpha = angle(), theta = angle();
    y << "  - {type: R, a: " << a << ", d: " << d << ", alpha: " << alpha << ", theta: " << theta << "}\n";
  }
  y << "task: spatial\n";
  return y.str();
}

void run(benchmark::State& state, const Chain& chain) {
  // An explicit task needs no Jacobian (resolve_task's J0 argument is only read by the default
  // rule, and J0 in the base frame alone takes minutes on the random 6R).
  std::vector<TaskRow> rows;
  if (chain.task) {
    rows = *chain.task;
  } else {
    TrigRing ring(chain);
    Kinematics kin(chain, ring);
    rows = resolve_task(chain, geometric_jacobian(kin, 0));
  }
  double jac = 0, det = 0, fac = 0;
  std::size_t factors = 0;
  for (auto _ : state) {
    TrigRing ring(chain);
    Kinematics kin(chain, ring);
    const DeterminantAnalysis a = analyze_determinant(kin, rows);
    benchmark::DoNotOptimize(a.factors.data());
    jac += a.jacobian_seconds;
    det += a.determinant_seconds;
    fac += a.factor_seconds;
    factors = a.factors.size();
  }
  const auto per_call = benchmark::Counter::kAvgIterations;
  state.counters["jacobian_s"] = benchmark::Counter(jac, per_call);
  state.counters["determinant_s"] = benchmark::Counter(det, per_call);
  state.counters["factor_s"] = benchmark::Counter(fac, per_call);
  state.counters["factors"] = static_cast<double>(factors);
}

void puma560_symbolic(benchmark::State& state) { run(state, builtin("puma560")); }
BENCHMARK(puma560_symbolic)->Unit(benchmark::kMillisecond);

void ur5_numeric(benchmark::State& state) { run(state, parse_dh(ur5_numeric_yaml, "ur5-numeric")); }
BENCHMARK(ur5_numeric)->Unit(benchmark::kMillisecond);

void random6r_rational(benchmark::State& state) {
  const std::string yaml = random_6r_yaml(20240601);
  if (std::getenv("SINGSCOPE_BENCH_PRINT_RANDOM")) std::cerr << yaml;
  run(state, parse_dh(yaml, "random6r"));
}
BENCHMARK(random6r_rational)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
