// Two-way agreement between singularity functions and the SVD, and the witness search.
#include "singscope/numeric/agreement.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>

#include "singscope/numeric/singular_values.hpp"
#include "singscope/numeric/trig_polynomial_eval.hpp"

namespace singscope::numeric {

void AgreementOptions::validate(std::size_t factor_count) const {
  if (!(explained_distance > 0))
    throw std::invalid_argument("numeric: explained_distance must be > 0");
  if (!(rank_drop > 0 && rank_drop < 1))
    throw std::invalid_argument("numeric: rank_drop must lie in (0, 1)");
  if (projection_starts < 1 || newton_iterations < 1 || projection_iterations < 1 ||
      segment_points < 1 || witness_starts < 0 || witness_iterations < 0)
    throw std::invalid_argument("numeric: agreement iteration counts must be positive");
  if (!multiplicities.empty() && multiplicities.size() != factor_count)
    throw std::invalid_argument("numeric: " + std::to_string(multiplicities.size()) +
                                " multiplicities for " + std::to_string(factor_count) + " factors");
  for (int m : multiplicities)
    if (m < 1) throw std::invalid_argument("numeric: multiplicities must be at least 1");
  if (!never_zero.empty() && never_zero.size() != factor_count)
    throw std::invalid_argument("numeric: never_zero has " + std::to_string(never_zero.size()) +
                                " entries for " + std::to_string(factor_count) + " factors");
}

double product_with_gradient(std::span<const NumericTrigPolynomial> factors,
                             std::span<const int> multiplicities, std::span<const double> q,
                             std::span<double> gradient) {
  const std::size_t k = factors.size(), n = gradient.size();
  std::vector<double> value(k), power(k), dpower_scale(k), prefix(k + 1), suffix(k + 1);
  std::vector<std::vector<double>> grads(k, std::vector<double>(n, 0.0));
  for (std::size_t i = 0; i < k; ++i) {
    const int m = multiplicities.empty() ? 1 : multiplicities[i];
    value[i] = evaluate(factors[i], q, grads[i]);
    power[i] = std::pow(value[i], m);
    dpower_scale[i] = m * std::pow(value[i], m - 1);  // d(s^m)/ds
  }
  prefix[0] = 1;
  for (std::size_t i = 0; i < k; ++i) prefix[i + 1] = prefix[i] * power[i];
  suffix[k] = 1;
  for (std::size_t i = k; i-- > 0;) suffix[i] = suffix[i + 1] * power[i];
  std::fill(gradient.begin(), gradient.end(), 0.0);
  for (std::size_t i = 0; i < k; ++i) {
    const double others = prefix[i] * suffix[i + 1];
    for (std::size_t j = 0; j < n; ++j) gradient[j] += dpower_scale[i] * others * grads[i][j];
  }
  return prefix[k];
}

namespace {

double norm(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

/// |g| in the normalised coordinates u_j = q_j / w_j: sqrt(sum (w_j g_j)^2).
double weighted_norm(std::span<const double> g, std::span<const double> w) {
  double s = 0;
  for (std::size_t j = 0; j < g.size(); ++j) s += (w[j] * g[j]) * (w[j] * g[j]);
  return std::sqrt(s);
}

/// Minimum-norm Newton iteration onto s = 0 in the normalised coordinates (steps at most 0.5
/// long there); true when |s| <= projection_residual * scale.
bool project(const NumericTrigPolynomial& s, std::span<const double> w, std::vector<double>& q,
             int iterations) {
  const double tolerance = thresholds::projection_residual * std::max(coefficient_scale(s), 1e-300);
  std::vector<double> g(q.size());
  for (int it = 0; it < iterations; ++it) {
    const double v = evaluate(s, q, g);
    if (!std::isfinite(v)) return false;
    if (std::fabs(v) <= tolerance) return true;
    const double gn = weighted_norm(g, w);
    if (!(gn > 0)) return false;
    double step = v / (gn * gn);
    const double length = std::fabs(step) * gn;
    if (length > 0.5) step *= 0.5 / length;  // keep far starts from jumping across the space
    for (std::size_t j = 0; j < q.size(); ++j) q[j] -= step * w[j] * w[j] * g[j];
  }
  return std::fabs(evaluate(s, q)) <= tolerance;
}

bool inside(const CompiledChain& chain, std::span<const double> q) {
  for (int j = 0; j < chain.joint_count(); ++j)
    if (q[j] < chain.lower[j] || q[j] > chain.upper[j]) return false;
  return true;
}

/// F(q) = (det, grad det) / scale, n + 1 entries.
Eigen::VectorXd witness_residual(std::span<const NumericTrigPolynomial> factors,
                                 std::span<const int> mult, const std::vector<double>& q,
                                 double scale) {
  const std::size_t n = q.size();
  std::vector<double> g(n);
  const double det = product_with_gradient(factors, mult, q, g);
  Eigen::VectorXd f(n + 1);
  f(0) = det / scale;
  for (std::size_t j = 0; j < n; ++j) f(static_cast<Eigen::Index>(j + 1)) = g[j] / scale;
  return f;
}

/// Levenberg-Marquardt-damped Gauss-Newton on F = 0 with a central-difference Jacobian.
double witness_search(std::span<const NumericTrigPolynomial> factors, std::span<const int> mult,
                      std::vector<double>& q, double scale, int iterations) {
  const std::size_t n = q.size();
  constexpr double h = 1e-6;
  Eigen::VectorXd f = witness_residual(factors, mult, q, scale);
  double lambda = 1e-6;
  for (int it = 0; it < iterations && f.norm() > thresholds::witness_residual * 1e-3; ++it) {
    Eigen::MatrixXd jac(n + 1, n);
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      jac.col(static_cast<Eigen::Index>(j)) = (witness_residual(factors, mult, qp, scale) -
                                               witness_residual(factors, mult, qm, scale)) /
                                              (2 * h);
    }
    const Eigen::MatrixXd normal = jac.transpose() * jac;
    const Eigen::VectorXd rhs = -jac.transpose() * f;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal().array() += lambda * (1.0 + normal.diagonal().array());
      const Eigen::VectorXd delta = damped.ldlt().solve(rhs);
      std::vector<double> trial = q;
      for (std::size_t j = 0; j < n; ++j) trial[j] += delta(static_cast<Eigen::Index>(j));
      const Eigen::VectorXd ft = witness_residual(factors, mult, trial, scale);
      if (ft.allFinite() && ft.norm() < f.norm()) {
        q = trial;
        f = ft;
        lambda = std::max(lambda * 0.1, 1e-12);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  return f.norm();
}

/// max_j |a_j - b_j| / w_j: the max-norm distance in the normalised coordinates.
double distance_between(std::span<const double> a, std::span<const double> b,
                        std::span<const double> w) {
  double d = 0;
  for (std::size_t j = 0; j < a.size(); ++j) d = std::max(d, std::fabs(a[j] - b[j]) / w[j]);
  return d;
}

/// min_i |s_i(q)| / |grad s_i(q)| in the normalised coordinates (infinite without factors).
double first_order_distance(std::span<const NumericTrigPolynomial> factors,
                            std::span<const double> q, std::span<const double> w,
                            std::vector<double>& g) {
  double best = std::numeric_limits<double>::infinity();
  for (const NumericTrigPolynomial& f : factors) {
    const double v = std::fabs(evaluate(f, q, g));
    const double gn = weighted_norm(g, w);
    best =
        std::min(best, gn > 0 ? v / gn : (v == 0 ? 0.0 : std::numeric_limits<double>::infinity()));
  }
  return best;
}

/// F = (e_i / scale_i) and its Jacobian at q with respect to the normalised coordinates.
void scaled_equations(std::span<const NumericTrigPolynomial> equations,
                      std::span<const double> scales, std::span<const double> w,
                      std::span<const double> q, std::vector<double>& g, Eigen::VectorXd& f,
                      Eigen::MatrixXd& jf) {
  for (std::size_t i = 0; i < equations.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    f(r) = evaluate(equations[i], q, g) / scales[i];
    for (std::size_t j = 0; j < g.size(); ++j)
      jf(r, static_cast<Eigen::Index>(j)) = w[j] * g[j] / scales[i];
  }
}

}  // namespace

double project_onto_equations(std::span<const NumericTrigPolynomial> equations,
                              std::span<const double> w, std::vector<double>& q, int iterations,
                              double max_distance) {
  const std::size_t n = q.size();
  const auto k = static_cast<Eigen::Index>(equations.size());
  const auto cols = static_cast<Eigen::Index>(n);
  if (w.size() != n)
    throw std::invalid_argument("numeric: project_onto_equations needs a scale per coordinate");
  for (const NumericTrigPolynomial& e : equations)
    if (e.joints != static_cast<int>(n))
      throw std::invalid_argument("numeric: an equation over " + std::to_string(e.joints) +
                                  " joints for a point of " + std::to_string(n));
  std::vector<double> scales;
  for (const NumericTrigPolynomial& e : equations)
    scales.push_back(std::max(coefficient_scale(e), 1e-300));
  const std::vector<double> start = q;
  std::vector<double> g(n), trial(n);
  Eigen::VectorXd f(k), ft(k);
  Eigen::MatrixXd jf(k, cols), unused(k, cols);
  scaled_equations(equations, scales, w, q, g, f, jf);
  // Damping lambda (diag(J^T J) + I): the Marquardt term scales with each coordinate's gain, the
  // identity (the equations are unitless, the coordinates normalised) bounds the step where
  // J^T J is nearly singular, along the set, and keeps a joint absent from every equation from
  // making the system singular. Marquardt's term alone let the steps run along Baxter's
  // singular set beyond slab_path_length (measured: 1 to 3 samples of ~95 left unexplained).
  double lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    // Converged: every equation within projection_residual of its own coefficient scale.
    if (!f.allFinite() || f.lpNorm<Eigen::Infinity>() <= thresholds::projection_residual) break;
    const Eigen::MatrixXd normal = jf.transpose() * jf;
    const Eigen::VectorXd gradient = jf.transpose() * f;
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal().array() += lambda * (normal.diagonal().array() + 1.0);
      Eigen::VectorXd step = damped.ldlt().solve(gradient);
      if (step.norm() > 0.5) step *= 0.5 / step.norm();  // at most 0.5 long (normalised)
      for (std::size_t j = 0; j < n; ++j)
        trial[j] = q[j] - w[j] * step(static_cast<Eigen::Index>(j));
      scaled_equations(equations, scales, w, trial, g, ft, unused);
      improved = ft.allFinite() && ft.norm() < f.norm();
      lambda = improved ? std::max(lambda * 0.3, 1e-12) : lambda * 10;
    }
    if (!improved) break;
    q = trial;
    scaled_equations(equations, scales, w, q, g, f, jf);
    if (distance_between(q, start, w) > max_distance) break;
  }
  return f.lpNorm<Eigen::Infinity>();
}

namespace {

/// One steepest-descent step of f (central differences, normalised coordinates) from q with
/// f(q) = value, halved until f decreases; false if none does.
template <class F>
bool descend(F& f, std::span<const double> w, std::vector<double>& q, double& value,
             std::vector<double>& grad, std::vector<double>& trial) {
  constexpr double h = 1e-7;
  for (std::size_t j = 0; j < q.size(); ++j) {
    const double keep = q[j];
    q[j] = keep + h * w[j];
    const double up = f(q);
    q[j] = keep - h * w[j];
    grad[j] = (up - f(q)) / (2 * h);  // d f / d u_j
    q[j] = keep;
  }
  const double g2 = std::inner_product(grad.begin(), grad.end(), grad.begin(), 0.0);
  if (!(g2 > 0)) return false;
  double step = std::min(value / g2, 0.1 / std::sqrt(g2));  // to f = 0 to first order, <= 0.1 long
  for (int halvings = 0; halvings < 30; ++halvings, step *= 0.5) {
    for (std::size_t j = 0; j < q.size(); ++j) trial[j] = q[j] - step * w[j] * grad[j];
    const double t = f(trial);
    if (t < value) {
      value = t;
      q.swap(trial);
      return true;
    }
  }
  return false;
}

/// Steps down sigma_min / sigma_max from a segment point towards the near-singular region (a work
/// cap: the point found must still be below the threshold and within explained_distance).
/// Steepest descent zigzags in the Baxter arm's slab: 100000 samples (seeds 2, 4) had segment
/// points 0.03 from the slab whose walks stopped at sigma ratio 1.001e-3 after 20 and 60 steps.
constexpr int relax_steps = 100;
/// Steps down sigma_min / sigma_max before the last projection of explain_non_square.
constexpr int descent_steps = 200;
/// A point is on a minor's zero set when |minor| <= this * (sum of |coefficients|).
constexpr double on_minors = 1e-10;

}  // namespace

std::vector<double> coordinate_scales(const CompiledChain& chain) {
  std::vector<double> w;
  for (const CompiledJoint& j : chain.joints)
    w.push_back(j.type == JointType::prismatic ? chain.reach : 1.0);
  return w;
}

NonSquareExplanation explain_non_square(const CompiledChain& chain,
                                        std::span<const NumericTrigPolynomial> factors,
                                        std::span<const NumericTrigPolynomial> minors,
                                        const SamplingResult& samples,
                                        const AgreementOptions& options,
                                        std::span<const FamilyEquations> families) {
  options.validate(factors.size());
  const int n = chain.joint_count();
  if (chain.row_count() == n)
    throw std::invalid_argument("numeric: explain_non_square needs a non-square Jacobian");
  for (const auto* list : {&factors, &minors})
    for (const NumericTrigPolynomial& f : *list)
      if (f.joints != n)
        throw std::invalid_argument("numeric: a polynomial over " + std::to_string(f.joints) +
                                    " joints for a chain of " + std::to_string(n));
  if (samples.near_singular_points.size() % static_cast<std::size_t>(n) != 0)
    throw std::invalid_argument("numeric: the samples come from a chain of another size");
  std::vector<double> scales;
  for (const NumericTrigPolynomial& m : minors)
    scales.push_back(std::max(coefficient_scale(m), 1e-300));
  for (const FamilyEquations& family : families)
    for (const NumericTrigPolynomial& e : family.equations)
      if (e.joints != n)
        throw std::invalid_argument("numeric: a family equation over " + std::to_string(e.joints) +
                                    " joints for a chain of " + std::to_string(n));
  NonSquareExplanation r;
  const std::vector<double> w = coordinate_scales(chain);
  std::vector<double> g(n), q(n), point(n), on_segment(n), trial(n), grad(n), start(n);
  JacobianWorkspace ws(chain);
  Eigen::MatrixXd jac(chain.row_count(), n);
  const auto normalised_at = [&](std::span<const double> at) {
    jacobian(chain, at, ws, jac);
    return normalised_sigma_min(jac);
  };
  const std::size_t points = samples.near_singular_points.size() / static_cast<std::size_t>(n);
  r.checked = points;
  for (std::size_t p = 0; p < points; ++p) {
    const std::span<const double> q0(samples.near_singular_points.data() + p * n,
                                     static_cast<std::size_t>(n));
    if (first_order_distance(factors, q0, w, g) <= options.explained_distance) continue;
    if (minors.empty()) {
      if (r.unexplained == 0) r.first_unexplained.assign(q0.begin(), q0.end());
      ++r.unexplained;
      continue;
    }
    // (b) the projection is a rank drop within explained_distance, or (c) a path to it stays
    // near-singular: each point of the segment q0 -> q* is within explained_distance of a
    // near-singular point (reached by at most `relax_steps` steps down the slope of
    // sigma_min / sigma_max: the ill-conditioned region can be a thin curved slab), the bound
    // the square test puts on a sample's distance to a zero set.
    double distance = 0, relaxation = 0;
    const auto attempt = [&](std::span<const NumericTrigPolynomial> equations,
                             std::span<const double> from) {
      q.assign(from.begin(), from.end());
      project_onto_equations(equations, w, q, options.projection_iterations,
                             thresholds::slab_path_length);
      distance = distance_between(q0, q, w);
      relaxation = 0;
      // rank_drop bounds sigma_min / sigma_max of the reach-normalised J (thresholds.hpp).
      bool ok = distance <= thresholds::slab_path_length && normalised_at(q) < options.rank_drop;
      if (ok && distance > options.explained_distance)
        for (int k = 1; k < options.segment_points && ok; ++k) {
          const double t = static_cast<double>(k) / options.segment_points;
          for (int j = 0; j < n; ++j) on_segment[j] = point[j] = q0[j] + t * (q[j] - q0[j]);
          double ratio = normalised_at(point);
          for (int step = 0; step < relax_steps && ratio >= samples.threshold; ++step) {
            if (!descend(normalised_at, w, point, ratio, grad, trial)) break;
            if (distance_between(point, on_segment, w) > options.explained_distance) break;
          }
          const double moved = distance_between(point, on_segment, w);
          ok = ratio < samples.threshold && moved <= options.explained_distance;
          relaxation = std::max(relaxation, moved);
        }
      return ok;
    };
    bool explained = attempt(minors, q0);
    for (std::size_t f = 0; f < families.size() && !explained; ++f) {
      explained = attempt(families[f].equations, q0);
      if (explained) ++r.by_family;
    }
    // (d) The projection on the minors from the sample can stop short of their zero set (seven
    // minors of a 6 x 7 J with offsets at every joint, and no family to project onto when the
    // decomposition stopped): start it instead from the end of a walk down the slope of sigma_min /
    // sigma_max, at most slab_path_length from the sample. The rank drop, its distance and the path
    // from the sample are tested as above, and the point must lie on the minors' zero set (each
    // minor within on_minors of its coefficient scale), so that the walk alone never
    // explains a sample.
    if (!explained) {
      start.assign(q0.begin(), q0.end());
      double ratio = normalised_at(start);
      for (int step = 0; step < descent_steps && ratio >= options.rank_drop; ++step) {
        if (!descend(normalised_at, w, start, ratio, grad, trial)) break;
        if (distance_between(q0, start, w) > thresholds::slab_path_length) break;
      }
      explained = attempt(minors, start);
      for (std::size_t m = 0; m < minors.size() && explained; ++m)
        explained = std::abs(evaluate(minors[m], q)) <= on_minors * scales[m];
      if (explained) ++r.by_descent;
    }
    if (explained) {
      ++r.by_projection;
      r.max_distance = std::max(r.max_distance, distance);
      r.max_relaxation = std::max(r.max_relaxation, relaxation);
    }
    if (!explained) {
      if (r.unexplained == 0) r.first_unexplained.assign(q0.begin(), q0.end());
      ++r.unexplained;
    }
  }
  return r;
}

AgreementResult check_agreement(const CompiledChain& chain,
                                std::span<const NumericTrigPolynomial> factors,
                                const SamplingResult& samples, const AgreementOptions& options) {
  options.validate(factors.size());
  const int n = chain.joint_count();
  for (const NumericTrigPolynomial& f : factors)
    if (f.joints != n)
      throw std::invalid_argument("numeric: a singularity function over " +
                                  std::to_string(f.joints) + " joints for a chain of " +
                                  std::to_string(n));
  if (samples.near_singular_points.size() % static_cast<std::size_t>(std::max(n, 1)) != 0)
    throw std::invalid_argument("numeric: the samples come from a chain of another size");
  AgreementResult r;
  const std::vector<double> w = coordinate_scales(chain);
  std::vector<double> g(n);

  // (a) near-singular samples against the first-order distance to each zero set.
  std::vector<NumericTrigPolynomial> explaining;
  for (std::size_t i = 0; i < factors.size(); ++i)
    if (options.never_zero.empty() || !options.never_zero[i]) explaining.push_back(factors[i]);
  const std::size_t points = samples.near_singular_points.size() / static_cast<std::size_t>(n);
  r.near_singular_checked = points;
  for (std::size_t p = 0; p < points; ++p) {
    const std::span<const double> q(samples.near_singular_points.data() + p * n,
                                    static_cast<std::size_t>(n));
    const double best = first_order_distance(explaining, q, w, g);
    if (best <= options.explained_distance) {
      r.max_explained_distance = std::max(r.max_explained_distance, best);
    } else {
      if (r.unexplained_near_singular == 0) r.first_unexplained.assign(q.begin(), q.end());
      ++r.unexplained_near_singular;
    }
  }

  // (b) every factor's zero set must be singular; (c) |grad det| there.
  std::vector<int> mult = options.multiplicities;
  if (mult.empty()) mult.assign(factors.size(), 1);
  double scale = 1;
  for (std::size_t i = 0; i < factors.size(); ++i)
    scale *= std::pow(std::max(coefficient_scale(factors[i]), 1e-300), mult[i]);
  JacobianWorkspace ws(chain);
  Eigen::MatrixXd jac(chain.row_count(), n);
  std::vector<std::vector<double>> projected_points;
  r.min_gradient_scaled = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < factors.size(); ++i) {
    FactorCheck fc;
    fc.min_gradient_scaled = std::numeric_limits<double>::infinity();
    const ScrambledHalton starts(n, options.seed * 7919 + i + 1);
    std::vector<double> unit(n);
    for (int s = 0; s < options.projection_starts; ++s) {
      ++fc.starts;
      starts.point(static_cast<std::uint64_t>(s), unit);
      std::vector<double> q(n);
      for (int j = 0; j < n; ++j)
        q[j] = chain.lower[j] + (chain.upper[j] - chain.lower[j]) * unit[j];
      if (!project(factors[i], w, q, options.newton_iterations)) continue;
      ++fc.projected;
      jacobian(chain, q, ws, jac);
      const SmallestSingular ss = smallest_singular(jac);
      const double normalised = ss.sigma_max > 0 ? ss.sigma / ss.sigma_max : 0.0;
      fc.max_normalised_sigma = std::max(fc.max_normalised_sigma, normalised);
      if (normalised < options.rank_drop) ++fc.rank_drops;
      if (fc.representative.empty()) {
        fc.representative = q;
        fc.representative_sigma = normalised;
        fc.degenerate_direction = ss.left;
        fc.self_motion = ss.right;
      }
      product_with_gradient(factors, mult, q, g);
      fc.min_gradient_scaled = std::min(fc.min_gradient_scaled, norm(g) / scale);
      projected_points.push_back(q);
    }
    fc.no_real_zeros = fc.projected == 0;
    fc.spurious = fc.rank_drops < fc.projected;
    if (fc.spurious) ++r.spurious_factors;
    if (fc.no_real_zeros)
      fc.min_gradient_scaled = 0;
    else
      r.min_gradient_scaled = std::min(r.min_gradient_scaled, fc.min_gradient_scaled);
    r.factors.push_back(std::move(fc));
  }
  if (!std::isfinite(r.min_gradient_scaled)) r.min_gradient_scaled = 0;

  // (c) witness search from the projected points, spread over the factors.
  const std::size_t starts = std::min<std::size_t>(
      projected_points.size(), static_cast<std::size_t>(options.witness_starts));
  for (std::size_t s = 0; s < starts && r.witnesses.size() < options.max_witnesses; ++s) {
    std::vector<double> q =
        projected_points[s * projected_points.size() / std::max<std::size_t>(starts, 1)];
    const double residual = witness_search(factors, mult, q, scale, options.witness_iterations);
    if (!(residual <= thresholds::witness_residual)) continue;
    bool duplicate = false;
    for (const Witness& other : r.witnesses) {
      double d = 0;
      for (int j = 0; j < n; ++j)
        d = std::max(d, std::fabs(other.q[j] - q[j]) / w[static_cast<std::size_t>(j)]);
      duplicate |= d < thresholds::witness_merge_distance;
    }
    if (duplicate) continue;
    r.witnesses.push_back(Witness{q, residual, inside(chain, q)});
  }
  return r;
}

}  // namespace singscope::numeric
