// Cost of Pai & Leu's Theorem 2 test (symbolic/genericity.hpp) on the determinants of
// published.md: PUMA 560's two halves (target: both together <= 20 ms), the elbow arm and the
// orthogonal 3R (basis not {1}, real-root certificate).
#include <benchmark/benchmark.h>

#include <string>

#include "manipulators/symbols.hpp"
#include "symbolic/genericity.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using singscope::symbol_named;
using namespace singscope::symbolic;

const GiNaC::symbol& c(int i) { return symbol_named(std::string("cos(q") + static_cast<char>('0' + i) + ")"); }
const GiNaC::symbol& s(int i) { return symbol_named(std::string("sin(q") + static_cast<char>('0' + i) + ")"); }
GenericityJoint rev(int i) {
  return GenericityJoint::revolute(std::string("q") + static_cast<char>('0' + i), c(i), s(i));
}

ex puma_positioning() {
  const numeric a2(4318, 10000), a3(203, 10000), d4(4318, 10000);
  const ex c23 = c(2) * c(3) - s(2) * s(3), s23 = s(2) * c(3) + c(2) * s(3);
  return a2 * (a3 * s(3) + d4 * c(3)) * (a2 * c(2) + a3 * c23 - d4 * s23);
}

void puma_both_halves(benchmark::State& state) {
  const ex positioning = puma_positioning();
  const ex orienting = -s(5);
  const std::vector<GenericityJoint> arm{rev(1), rev(2), rev(3)}, wrist{rev(4), rev(5), rev(6)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(decide_genericity(positioning, arm));
    benchmark::DoNotOptimize(decide_genericity(orienting, wrist));
  }
}
BENCHMARK(puma_both_halves)->Unit(benchmark::kMillisecond);

void puma_positioning_with_factors(benchmark::State& state) {
  const numeric a2(4318, 10000), a3(203, 10000), d4(4318, 10000);
  const ex c23 = c(2) * c(3) - s(2) * s(3), s23 = s(2) * c(3) + c(2) * s(3);
  const ex elbow = a3 * s(3) + d4 * c(3), shoulder = a2 * c(2) + a3 * c23 - d4 * s23;
  const std::vector<GenericityJoint> arm{rev(1), rev(2), rev(3)};
  for (auto _ : state) benchmark::DoNotOptimize(decide_genericity(a2 * elbow * shoulder, arm, {}, {{elbow, 1}, {shoulder, 1}}));
}
BENCHMARK(puma_positioning_with_factors)->Unit(benchmark::kMillisecond);

void elbow_rrr(benchmark::State& state) {
  const ex d = -2 * s(3) * (2 * c(2) + c(2) * c(3) - s(2) * s(3));
  const std::vector<GenericityJoint> arm{rev(1), rev(2), rev(3)};
  for (auto _ : state) benchmark::DoNotOptimize(decide_genericity(d, arm));
}
BENCHMARK(elbow_rrr)->Unit(benchmark::kMillisecond);

void orthogonal_3r(benchmark::State& state) {
  const ex d = numeric(3, 4) * (3 * c(3) + 4) * (s(3) + 2 * c(2) * s(3) - c(2) * c(3));
  const std::vector<GenericityJoint> arm{rev(1), rev(2), rev(3)};
  for (auto _ : state) benchmark::DoNotOptimize(decide_genericity(d, arm));
}
BENCHMARK(orthogonal_3r)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
