// Generated code (`singscope codegen puma560`) per call: J(q) plus every singularity function,
// gradient and distance, against the per-cycle cost it replaces in a servo loop (KDL's Jacobian
// solver, and that plus Eigen's JacobiSVD for sigma_min). Figures: BENCHMARKS.md.
#include <benchmark/benchmark.h>

#include <Eigen/SVD>
#include <random>
#include <vector>

#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // Eigen 3.4 fixed-size SVD under g++ 12

#include "puma560_generated.hpp"

#ifdef SINGSCOPE_BENCH_KDL
#include <kdl/chain.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#endif

namespace {

// 4096 random configurations, cycled through by every benchmark.
const std::vector<double>& configurations() {
  static const std::vector<double> q = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-3.1, 3.1);
    std::vector<double> v(4096 * 6);
    for (double& x : v) x = u(rng);
    return v;
  }();
  return q;
}

void generated_everything(benchmark::State& state) {
  const auto& qs = configurations();
  double J[36], s[3], g[18], d[3];
  std::size_t i = 0;
  for (auto _ : state) {
    puma560_generated::evaluate(qs.data() + (i++ % 4096) * 6, J, s, g, d);
    benchmark::DoNotOptimize(J);
    benchmark::DoNotOptimize(d);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(generated_everything)->Name("puma6x6/generated_J+s+grad+distance");

void generated_jacobian(benchmark::State& state) {
  const auto& qs = configurations();
  double J[36];
  std::size_t i = 0;
  for (auto _ : state) {
    puma560_generated::jacobian(qs.data() + (i++ % 4096) * 6, J);
    benchmark::DoNotOptimize(J);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(generated_jacobian)->Name("puma6x6/generated_J");

void generated_distances(benchmark::State& state) {
  const auto& qs = configurations();
  double d[3];
  std::size_t i = 0;
  for (auto _ : state) {
    puma560_generated::singularity_distances(qs.data() + (i++ % 4096) * 6, d);
    benchmark::DoNotOptimize(d);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(generated_distances)->Name("puma6x6/generated_distances");

void eigen_svd_of_generated_j(benchmark::State& state) {
  const auto& qs = configurations();
  Eigen::Matrix<double, 6, 6, Eigen::RowMajor> J;
  std::size_t i = 0;
  for (auto _ : state) {
    puma560_generated::jacobian(qs.data() + (i++ % 4096) * 6, J.data());
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(J);
    double smallest = svd.singularValues().minCoeff();
    benchmark::DoNotOptimize(smallest);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(eigen_svd_of_generated_j)->Name("puma6x6/generated_J+eigen_jacobisvd");

#ifdef SINGSCOPE_BENCH_KDL
KDL::Chain kdl_puma() {
  const double pi = 3.14159265358979323846;
  const double rows[6][3] = {{0, pi / 2, 0},      {0.4318, 0, 0},  {0.0203, -pi / 2, 0.15005},
                             {0, pi / 2, 0.4318}, {0, -pi / 2, 0}, {0, 0, 0}};
  KDL::Chain chain;
  for (const auto& r : rows)
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(r[0], r[1], r[2], 0)));
  return chain;
}

void kdl_jacobian(benchmark::State& state) {
  const KDL::Chain chain = kdl_puma();
  KDL::ChainJntToJacSolver solver(chain);
  KDL::JntArray q(6);
  KDL::Jacobian jac(6);
  const auto& qs = configurations();
  std::size_t i = 0;
  for (auto _ : state) {
    const double* qi = qs.data() + (i++ % 4096) * 6;
    for (int j = 0; j < 6; ++j) q(j) = qi[j];
    solver.JntToJac(q, jac);
    benchmark::DoNotOptimize(jac.data.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(kdl_jacobian)->Name("puma6x6/kdl_jacobian");

void kdl_jacobian_svd(benchmark::State& state) {
  const KDL::Chain chain = kdl_puma();
  KDL::ChainJntToJacSolver solver(chain);
  KDL::JntArray q(6);
  KDL::Jacobian jac(6);
  const auto& qs = configurations();
  std::size_t i = 0;
  for (auto _ : state) {
    const double* qi = qs.data() + (i++ % 4096) * 6;
    for (int j = 0; j < 6; ++j) q(j) = qi[j];
    solver.JntToJac(q, jac);
    const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(jac.data);
    double smallest = svd.singularValues().minCoeff();
    benchmark::DoNotOptimize(smallest);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(kdl_jacobian_svd)->Name("puma6x6/kdl_jacobian+eigen_jacobisvd");
#endif

}  // namespace

BENCHMARK_MAIN();
