// Numeric section of the analysis: SVD sampling of the arm, two-way agreement with the symbolic
// singularity functions, degenerate directions, and the data of the slice pictures.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>

#include "singscope/manipulators/to_numeric.hpp"
#include "singscope/numeric/agreement.hpp"
#include "singscope/numeric/chain_evaluator.hpp"
#include "singscope/numeric/condition_thresholds.hpp"
#include "singscope/numeric/singular_values.hpp"
#include "singscope/numeric/svd_sampling.hpp"
#include "singscope/numeric/trig_polynomial_eval.hpp"
#include "singscope/pipeline/pipeline_detail.hpp"
#include "singscope/symbolic/numeric_form.hpp"

namespace singscope::pipeline::detail {

namespace {

std::string describe_direction(const Eigen::VectorXd& u, const std::vector<std::string>& rows) {
  // The dominant components of a unit direction, in words: "q3 - q4 + q6".
  std::string out;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (std::abs(u[i]) < 0.3) continue;
    const std::string& name = rows[static_cast<std::size_t>(i)];
    out += out.empty() ? (u[i] < 0 ? "-" + name : name) : (u[i] < 0 ? " - " : " + ") + name;
  }
  return out.empty() ? "a mixed direction" : out;
}

/// Median over a coarse grid of the (x, y) slice through q of |f_k| for every singularity function
/// but the drawn one, multiplied: zero when some other function vanishes on the whole slice (the
/// UR5's sin(q5) with q5 fixed at pi), so that the picture would be singular everywhere. Also
/// whether the drawn function changes sign on the grid (its zero set crosses the slice).
struct SliceScore {
  bool crosses = false;
  double others = 0;
};

SliceScore score_slice(const std::vector<NumericTrigPolynomial>& polys, int drawn,
                       std::vector<double> q, int x, int y, const reports::SlicePicture& pic) {
  constexpr int kGrid = 9;
  SliceScore s;
  s.others = 1;
  std::vector<std::vector<double>> values(polys.size());
  for (int r = 0; r < kGrid; ++r)
    for (int c = 0; c < kGrid; ++c) {
      q[static_cast<std::size_t>(x)] = pic.x_lo + (pic.x_hi - pic.x_lo) * (c + 0.5) / kGrid;
      q[static_cast<std::size_t>(y)] = pic.y_lo + (pic.y_hi - pic.y_lo) * (r + 0.5) / kGrid;
      for (std::size_t k = 0; k < polys.size(); ++k)
        values[k].push_back(numeric::evaluate(polys[k], q));
    }
  for (std::size_t k = 0; k < polys.size(); ++k) {
    auto& v = values[k];
    if (static_cast<int>(k) == drawn) {
      const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
      s.crosses = *lo < 0 && *hi > 0;
      continue;
    }
    for (double& x_k : v) x_k = std::abs(x_k);
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    s.others *= v[v.size() / 2];
  }
  return s;
}

reports::SlicePicture slice(const symbolic::GenericityAnalysis& genericity, int index,
                            const symbolic::SingularityFunction& f,
                            const numeric::CompiledChain& compiled,
                            const std::vector<NumericTrigPolynomial>& polys,
                            const manipulators::Chain& chain, int resolution) {
  const int n = static_cast<int>(chain.size());
  reports::SlicePicture pic;
  pic.factor = index;
  pic.resolution = resolution;
  int x = f.joints.at(0), y = f.joints.size() > 1 ? f.joints[1] : (x + 1 < n ? x + 1 : x - 1);
  if (y < 0) y = x;
  pic.x_variable = chain.joints[static_cast<std::size_t>(x)].variable;
  pic.y_variable = chain.joints[static_cast<std::size_t>(y)].variable;
  std::vector<double> lo(static_cast<std::size_t>(n)), hi(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const manipulators::Joint& joint = chain.joints[static_cast<std::size_t>(j)];
    lo[static_cast<std::size_t>(j)] = manipulators::to_double(joint.limits.lo, chain);
    hi[static_cast<std::size_t>(j)] = manipulators::to_double(joint.limits.hi, chain);
  }
  pic.x_lo = lo[static_cast<std::size_t>(x)];
  pic.x_hi = hi[static_cast<std::size_t>(x)];
  pic.y_lo = lo[static_cast<std::size_t>(y)];
  pic.y_hi = hi[static_cast<std::size_t>(y)];
  // Candidates for the other joints, in order of preference: a witness's values when one involves
  // both plotted joints (the picture then marks it), then fractions of each joint's range, 30%
  // first (a stated, deliberately unspecial value), shifted from joint to joint so that the
  // candidates mix.
  std::vector<std::vector<double>> candidates;
  std::optional<std::pair<double, double>> witness;
  // Joint j at the fraction t of its range.
  auto within = [&](int j, double t) {
    const auto uj = static_cast<std::size_t>(j);
    return lo[uj] + t * (hi[uj] - lo[uj]);
  };
  for (const symbolic::PartGenericity& part : genericity.parts) {
    const auto& w = part.design.witness;
    auto has = [&](const std::string& v) {
      return std::any_of(w.begin(), w.end(),
                         [&](const symbolic::WitnessValue& value) { return value.joint == v; });
    };
    if (w.empty() || !has(pic.x_variable) || !has(pic.y_variable)) continue;
    std::vector<double> q(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) q[static_cast<std::size_t>(j)] = within(j, 0.3);
    for (const symbolic::WitnessValue& value : w)
      for (int j = 0; j < n; ++j)
        if (chain.joints[static_cast<std::size_t>(j)].variable == value.joint)
          q[static_cast<std::size_t>(j)] = value.value;
    witness = std::pair{q[static_cast<std::size_t>(x)], q[static_cast<std::size_t>(y)]};
    candidates.push_back(std::move(q));
    break;
  }
  const std::vector<double> fractions{0.3, 0.1, 0.2, 0.4, 0.6, 0.7, 0.8, 0.9};
  for (std::size_t c = 0; c < fractions.size(); ++c) {
    std::vector<double> q(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j)
      q[static_cast<std::size_t>(j)] = within(
          j, fractions[(c + static_cast<std::size_t>(j) * (c == 0 ? 0 : 1)) % fractions.size()]);
    candidates.push_back(std::move(q));
  }
  // The first candidate whose slice the drawn function crosses and where the product of the
  // others is at least half the best such product: deterministic, and a slice singular
  // everywhere (another function zero on all of it) loses to any that is not.
  std::vector<SliceScore> scores;
  for (const auto& q : candidates) scores.push_back(score_slice(polys, index, q, x, y, pic));
  const bool any_crosses =
      std::any_of(scores.begin(), scores.end(), [](const SliceScore& s) { return s.crosses; });
  double best = 0;
  for (const auto& s : scores)
    if (s.crosses || !any_crosses) best = std::max(best, s.others);
  std::size_t chosen = 0;
  for (std::size_t c = 0; c < candidates.size(); ++c)
    if ((scores[c].crosses || !any_crosses) && scores[c].others >= 0.5 * best) {
      chosen = c;
      break;
    }
  if (witness && chosen == 0) pic.witnesses.push_back(*witness);
  fill_slice(pic, compiled, polys[static_cast<std::size_t>(index)], chain, candidates[chosen], x,
             y);
  return pic;
}

std::string detail_factor_name(std::size_t i, const reports::FactorReport& f) {
  return "s" + std::to_string(i + 1) + " = " + f.expression.text;
}

/// The numeric side of genericity: a witness the Gauss-Newton
/// search reached contradicts a `generic` verdict on a part covering every joint (a bug, said
/// loudly) and, for an `undecided` one, is a numeric hint (said as such, never a verdict). Parts
/// of a decoupled 6R are left alone: the whole 6-joint map is non-generic there by design.
void add_numeric_genericity(const reports::Analysis& a, reports::NumericReport& r,
                            const numeric::AgreementResult& agree,
                            const manipulators::Chain& chain) {
  r.witness_candidates = static_cast<long long>(agree.witnesses.size());
  if (agree.witnesses.empty()) return;
  const numeric::Witness& w = agree.witnesses.front();
  std::ostringstream at;
  at.precision(6);
  for (std::size_t j = 0; j < w.q.size() && j < chain.size(); ++j)
    at << (j ? ", " : "") << chain.joints[j].variable << " = " << w.q[j];
  std::ostringstream residual;
  residual.precision(2);
  residual << w.residual;
  for (const reports::GenericityReport& g : a.genericity) {
    if (g.joints.size() != chain.size()) continue;
    if (g.verdict == VerdictKind::generic) {
      ++r.genericity_disagreements;
      r.notes.push_back(
          "the numeric witness search reached det J = 0 and grad det J = 0 (relative residual " +
          residual.str() + ") at " + at.str() + " on the " + std::string(to_string(g.part)) +
          ", which the exact test calls generic (a bug; please report it)");
    } else if (g.verdict == VerdictKind::undecided) {
      r.notes.push_back(
          "numeric hint, not a verdict: the witness search reached det J = 0 and grad det J = 0 "
          "(relative "
          "residual " +
          residual.str() + ") at " + at.str() + "; the " + std::string(to_string(g.part)) +
          " is probably non-generic, but this was not proven");
    }
  }
}

/// Each factor's Newton projections against its exact real-zero decision.
void confirm_real_zeros(const reports::Analysis& a, reports::NumericReport& r,
                        const numeric::AgreementResult& agree, int starts) {
  for (std::size_t i = 0; i < agree.factors.size() && i < a.determinant.factors.size(); ++i) {
    const reports::FactorReport& f = a.determinant.factors[i];
    const bool projected = agree.factors[i].projected > 0;
    const std::string name = detail_factor_name(i, f);
    if (f.real == false && projected) {
      ++r.unconfirmed_factors;
      r.notes.push_back(
          name +
          " is proved never zero, yet Newton projection reached it (a bug; please report it)");
    } else if (f.real != false && !projected) {
      ++r.unconfirmed_factors;
      r.notes.push_back("no Newton projection (of " + std::to_string(starts) + ") reached " + name +
                        " = 0, " +
                        (f.real ? "although it has a real zero (" + f.real_certificate + ")"
                                : "and the exact test did not decide whether it has real zeros") +
                        ": its zero set is unconfirmed");
    }
  }
}

}  // namespace

void add_numeric(reports::Analysis& a, const manipulators::Chain& chain,
                 const symbolic::TrigRing& ring, const symbolic::DeterminantAnalysis& det,
                 const symbolic::GenericityAnalysis& genericity, const AnalyzeOptions& options,
                 const symbolic::SingularSet* set) {
  const NumericChain nc = manipulators::to_numeric(chain, det.rows);
  const numeric::CompiledChain compiled = numeric::compile(nc);
  numeric::SamplingOptions so;
  so.samples = options.samples;
  so.seed = options.seed;
  so.threads = options.threads;
  so.progress = options.progress;
  const numeric::SamplingResult s = numeric::sample_singular_values(compiled, so);

  std::vector<NumericTrigPolynomial> polys;
  numeric::AgreementOptions ao;
  ao.seed = options.seed;
  for (const auto& f : det.factors) {
    polys.push_back(symbolic::to_numeric_polynomial(f.expression, ring, chain));
    ao.multiplicities.push_back(f.multiplicity);
  }
  for (const reports::FactorReport& f : a.determinant.factors)
    ao.never_zero.push_back(f.real == false);
  if (ao.never_zero.size() != polys.size()) ao.never_zero.clear();
  numeric::AgreementResult agree = numeric::check_agreement(compiled, polys, s, ao);
  if (!det.square) {
    std::vector<NumericTrigPolynomial> minors;
    for (const auto& m : det.minors)
      if (!m.is_zero()) minors.push_back(symbolic::to_numeric_polynomial(m, ring, chain));
    std::vector<numeric::FamilyEquations> families;
    if (set)
      for (const symbolic::SingularComponent& c : set->components) {
        numeric::FamilyEquations f;
        for (const GiNaC::ex& e : c.equations)
          f.equations.push_back(symbolic::to_numeric_polynomial(e, ring, chain));
        families.push_back(std::move(f));
      }
    const numeric::NonSquareExplanation ns =
        numeric::explain_non_square(compiled, polys, minors, s, ao, families);
    agree.unexplained_near_singular = ns.unexplained;
    agree.first_unexplained = ns.first_unexplained;
  }

  reports::NumericReport r;
  r.samples = static_cast<long long>(s.samples);
  r.seed = s.seed;
  r.threads = s.threads;
  r.seconds = s.seconds;
  r.min_sigma = s.min_normalised_sigma;
  r.near_singular_threshold = s.threshold;
  r.distance_tolerance = ao.explained_distance;
  r.length_scale = nc.reach;
  r.near_singular = static_cast<long long>(s.near_singular);
  r.unexplained_near_singular = static_cast<long long>(agree.unexplained_near_singular);
  r.spurious_factors = agree.spurious_factors;
  r.manipulability_mean = s.manipulability_mean;
  r.manipulability_max = s.manipulability_max;
  r.condition_min = s.condition_min;
  const int lowest = numeric::SigmaHistogram::lowest_decade;
  for (std::size_t k = 0; k < s.histogram.counts.size(); ++k) {
    reports::HistogramBin b;
    b.lo = k == 0 ? 0.0 : std::pow(10.0, lowest + static_cast<int>(k) - 1);
    b.hi = std::pow(10.0, lowest + static_cast<int>(k));
    b.count = static_cast<long long>(s.histogram.counts[k]);
    r.sigma_histogram.push_back(b);
  }
  if (r.unexplained_near_singular > 0) {
    if (set != nullptr && !set->complete)
      r.notes.push_back(std::to_string(r.unexplained_near_singular) +
                        " near-singular samples lie near no family found: the singular-set "
                        "decomposition stopped at a work limit or a size bound, so families are "
                        "missing and agreement is not established");
    else
      r.notes.push_back(std::to_string(r.unexplained_near_singular) +
                        " near-singular samples lie near no singularity function: the factor list "
                        "is incomplete (a bug; please report it)");
  }
  if (r.spurious_factors > 0)
    r.notes.push_back(
        std::to_string(r.spurious_factors) +
        " singularity function(s) show no rank drop on their zero set (a bug; please report it)");
  confirm_real_zeros(a, r, agree, ao.projection_starts);
  add_numeric_genericity(a, r, agree, chain);
  for (std::size_t i = 0; i < agree.factors.size() && i < a.determinant.factors.size(); ++i) {
    const numeric::FactorCheck& fc = agree.factors[i];
    if (fc.representative.empty()) continue;
    reports::DirectionReport d;
    for (std::size_t j = 0; j < fc.representative.size(); ++j)
      d.configuration[chain.joints[j].variable] = fc.representative[j];
    d.degenerate_direction.assign(fc.degenerate_direction.data(),
                                  fc.degenerate_direction.data() + fc.degenerate_direction.size());
    d.self_motion.assign(fc.self_motion.data(), fc.self_motion.data() + fc.self_motion.size());
    d.sigma_min = fc.representative_sigma;
    d.description =
        "the tool cannot move along " + describe_direction(fc.degenerate_direction, a.task_rows) +
        "; the joint motion " + describe_direction(fc.self_motion, a.manipulator.variables) +
        " moves nothing to first order";
    a.determinant.factors[i].direction = d;
  }
  a.numeric = r;
  if (options.pictures)
    for (std::size_t i = 0; i < det.factors.size(); ++i)
      a.pictures.push_back(slice(genericity, static_cast<int>(i), det.factors[i], compiled, polys,
                                 chain, options.picture_resolution));
}

void add_thresholds(reports::Analysis& a, const manipulators::Chain& chain,
                    const symbolic::TrigRing& ring, const symbolic::DeterminantAnalysis& det,
                    const AnalyzeOptions& options) {
  NumericChain nc = manipulators::to_numeric(chain, det.rows);
  nc.reach = 1;  // the controller's J: the input's length unit and radians, unscaled
  const numeric::CompiledChain compiled = numeric::compile(nc);
  std::vector<NumericTrigPolynomial> polys;
  for (const auto& f : det.factors)
    polys.push_back(symbolic::to_numeric_polynomial(f.expression, ring, chain));
  numeric::ConditionThresholdOptions o;
  const double degree = std::numbers::pi / 180;
  for (double d : {1.0, 2.0, 5.0}) o.distances.push_back(d * degree);
  o.seed = options.seed;
  const std::vector<numeric::FunctionConditions> c =
      numeric::condition_thresholds(compiled, polys, o);
  reports::ThresholdsReport t;
  t.isolation = o.isolation / degree;
  t.method =
      "at up to " + std::to_string(o.starts) +
      " real points p of each s_i = 0 within the joint limits (Newton projections of quasi-random "
      "configurations, seed " +
      std::to_string(options.seed) +
      "), q = p +- delta * grad s_i(p) / |grad s_i(p)| for delta = 1, 2, 5 degrees; kappa = "
      "sigma_max / "
      "sigma_min of the task Jacobian J(q) about the end point, base frame, lengths in the input's "
      "own unit (metres for a URDF that follows its convention) and angles in radians, no "
      "scaling (one-sided Jacobi SVD), so kappa depends on the length unit; q is used when it is "
      "within the limits and every other "
      "function's first-order distance there is at least 10 degrees; min, median and max over the "
      "points used (measured, not bounds: a threshold at or below min triggers at least delta away "
      "at every point measured)";
  for (std::size_t i = 0; i < c.size() && i < a.determinant.factors.size(); ++i) {
    reports::FunctionThresholds f;
    f.factor = a.determinant.factors[i].expression.text;
    f.zero_points = c[i].zero_points;
    for (const auto& at : c[i].at) {
      reports::ThresholdRow r;
      r.degrees = at.distance / degree;
      r.points = at.points;
      r.min = at.min, r.median = at.median, r.max = at.max;
      for (std::size_t j = 0; j < at.worst.size() && j < chain.size(); ++j)
        r.worst[chain.joints[j].variable] = at.worst[j];
      f.rows.push_back(std::move(r));
    }
    t.functions.push_back(std::move(f));
  }
  a.thresholds = std::move(t);
}

void fill_slice(reports::SlicePicture& pic, const numeric::CompiledChain& compiled,
                const NumericTrigPolynomial& drawn, const manipulators::Chain& chain,
                std::vector<double> q, int x, int y) {
  for (int j = 0; j < static_cast<int>(chain.size()); ++j)
    if (j != x && j != y)
      pic.fixed[chain.joints[static_cast<std::size_t>(j)].variable] =
          q[static_cast<std::size_t>(j)];
  const int resolution = pic.resolution;
  const auto cells = static_cast<std::size_t>(resolution) * static_cast<std::size_t>(resolution);
  pic.sigma.reserve(cells);
  pic.factor_values.reserve(cells);
  for (int r = 0; r < resolution; ++r)
    for (int c = 0; c < resolution; ++c) {
      q[static_cast<std::size_t>(x)] = pic.x_lo + (pic.x_hi - pic.x_lo) * c / (resolution - 1);
      q[static_cast<std::size_t>(y)] = pic.y_lo + (pic.y_hi - pic.y_lo) * r / (resolution - 1);
      // J of (p / reach, orientation) against (rad, length / reach): sigma_min / sigma_max does
      // not change when every length is given in other units (numeric/chain_evaluator.hpp).
      pic.sigma.push_back(numeric::normalised_sigma_min(numeric::jacobian(compiled, q)));
      pic.factor_values.push_back(numeric::evaluate(drawn, q));
    }
}

}  // namespace singscope::pipeline::detail
