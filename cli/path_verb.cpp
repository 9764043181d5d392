// `singscope path ROBOT TRAJECTORY.csv` (trajectory check): every crossing of the singular set by
// the straight joint-space segments between waypoints, certified (symbolic/path_crossings), and
// each segment's closest approach measured (numeric/path_sampling); `--require no-crossing` and
// `--require margin RAD` for CI (exit 1, one FAIL line each).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>

#include "cli/analysis_options.hpp"
#include "cli/robot_input.hpp"
#include "cli/verbs.hpp"
#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/manipulators/to_numeric.hpp"
#include "singscope/manipulators/trajectory_file.hpp"
#include "singscope/numeric/chain_evaluator.hpp"
#include "singscope/numeric/path_sampling.hpp"
#include "singscope/reports/atomic_write.hpp"
#include "singscope/reports/path_report.hpp"
#include "singscope/symbolic/compound_angles.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/symbolic/jacobian.hpp"
#include "singscope/symbolic/numeric_form.hpp"
#include "singscope/symbolic/path_crossings.hpp"
#include "singscope/symbolic/singular_set.hpp"
#include "singscope/symbolic/singularity_functions.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::cli {

namespace {

struct PathOptions {
  std::string trajectory;
  std::vector<std::string> require;
  std::string format = "text";
  std::string output, svg;
  bool timings = false;
};

struct Requirement {
  std::string name;   ///< "no-crossing" | "margin"
  double margin = 0;  ///< radians
  std::string text;   ///< as shown on PASS/FAIL lines
};

std::vector<Requirement> parse_requirements(const std::vector<std::string>& tokens) {
  std::vector<Requirement> out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (t == "no-crossing") {
      out.push_back({"no-crossing", 0, "no-crossing"});
    } else if (t == "margin" || t.rfind("margin=", 0) == 0) {
      std::string value = t == "margin" ? (i + 1 < tokens.size() ? tokens[++i] : "") : t.substr(7);
      GiNaC::numeric v;
      if (!manipulators::parse_decimal(value, v) || v.csgn() < 0)
        throw InputError(
            "--require margin needs a distance in radians (a non-negative number), got '" + value +
            "'");
      out.push_back({"margin", v.to_double(), "margin " + value});
    } else {
      throw InputError("unknown requirement '" + t +
                       "' for path; expected no-crossing or margin RAD");
    }
  }
  return out;
}

// A joint value printed to 12 decimals, trailing zeros dropped ("0", "0.5", "-1.570796326795").
std::string joint_value(double v) {
  std::string s = fmt::format("{:.12f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double min_known(double a, double b) {
  return std::isnan(a) ? b : std::isnan(b) ? a : std::min(a, b);
}

// Keeps at most `limit` samples, the smallest value of every series in each bucket of x (NaN:
// the series has no value there).
std::vector<reports::PathSample> thin(std::vector<reports::PathSample> samples, std::size_t limit) {
  std::sort(samples.begin(), samples.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  if (samples.size() <= limit) return samples;
  std::vector<reports::PathSample> out;
  const std::size_t per = (samples.size() + limit - 1) / limit;
  for (std::size_t i = 0; i < samples.size(); i += per) {
    reports::PathSample b = samples[i];
    for (std::size_t k = i + 1; k < std::min(samples.size(), i + per); ++k) {
      b.sigma_ratio = min_known(b.sigma_ratio, samples[k].sigma_ratio);
      for (std::size_t f = 0; f < b.distance.size(); ++f)
        b.distance[f] = min_known(b.distance[f], samples[k].distance[f]);
    }
    out.push_back(std::move(b));
  }
  return out;
}

int run_path(const RobotOptions& robot, const PathOptions& o) {
  const reports::Format format =
      parse_format(o.format, {reports::Format::text, reports::Format::md, reports::Format::json});
  const std::vector<Requirement> requirements = parse_requirements(o.require);
  const auto t0 = std::chrono::steady_clock::now();
  const manipulators::Chain chain = load_robot(robot);
  const manipulators::Trajectory trajectory = manipulators::parse_trajectory(
      manipulators::read_trajectory_file(o.trajectory), o.trajectory, chain);
  const double t_read = seconds_since(t0);

  symbolic::TrigRing ring(chain);
  symbolic::Kinematics kin(chain, ring);
  const std::vector<TaskRow> rows =
      symbolic::resolve_task(chain, symbolic::geometric_jacobian(kin, 0));
  const symbolic::DeterminantAnalysis det = symbolic::analyze_determinant(kin, rows);
  if (det.degenerate)
    throw InputError("path: " + std::string(det.square ? "det J" : "every maximal minor of J") +
                     " of " + chain.name + " is identically zero: every configuration is singular");
  // One entry per singularity function (square J: the factors of det J) or per family of the
  // singular set (non-square J: the equations that vanish together on it).
  std::vector<std::vector<symbolic::CrossingFunction>> functions;
  std::vector<numeric::SingularEquations> numeric_functions;
  reports::PathReport report;
  report.manipulator = chain.name;
  report.trajectory = o.trajectory;
  report.waypoints = trajectory.waypoints.size();
  report.assumptions = chain.assumptions;
  for (const manipulators::Joint& j : chain.joints) {
    report.variables.push_back(j.variable);
    report.joint_names.push_back(j.origin_axis ? j.origin_axis->name : "");
  }
  std::string family_method;
  if (det.square) {
    for (const auto& f : det.factors) {
      functions.push_back({symbolic::prepare_crossing_function(f.expression, ring, chain)});
      numeric_functions.push_back({symbolic::to_numeric_polynomial(f.expression, ring, chain)});
      report.factors.push_back(symbolic::to_text(f.display));
    }
  } else {
    for (const manipulators::Parameter& p : chain.parameters)
      if (!p.value)
        throw InputError("path: parameter " + p.name + " of " + chain.name +
                         " has no value; the singular set needs every length and angle");
    symbolic::SingularSetOptions so;
    so.values = chain.parameter_values();
    const symbolic::SingularSet set =
        symbolic::singular_set(symbolic::minors_jacobian(kin, det.rows), ring, so);
    int unreal = 0, several = 0;
    for (const auto& c : set.components) {
      if (c.real == false) {
        ++unreal;
        continue;
      }
      std::vector<symbolic::CrossingFunction> eqs;
      numeric::SingularEquations neqs;
      std::string name;
      for (const GiNaC::ex& e : c.equations) {
        eqs.push_back(symbolic::prepare_crossing_function(e, ring, chain));
        neqs.push_back(symbolic::to_numeric_polynomial(e, ring, chain));
        name += (name.empty() ? "" : " = ") + symbolic::to_text(symbolic::compact_angles(e, ring));
      }
      if (c.equations.size() > 1) name += " = 0", ++several;
      functions.push_back(std::move(eqs));
      numeric_functions.push_back(std::move(neqs));
      report.factors.push_back(name);
    }
    family_method = fmt::format(
        "; non-square J ({}x{}): the functions are the singular set's families (rank below {}; "
        "{} here{}{}); a family of several equations ({} here) is crossed where all vanish "
        "together: certified when at most one of its equations is not identically zero along "
        "the segment, or exactly at a waypoint, else reported undecided; its distance is the "
        "largest of its equations' first-order distances (a first-order lower bound)",
        det.rows.size(), chain.size(), set.rank, functions.size(),
        unreal ? fmt::format(", leaving out {} proved to have no real point", unreal) : "",
        set.complete
            ? ""
            : "; the decomposition stopped at a work limit or a size bound: there may be more",
        several);
  }
  const numeric::CompiledChain compiled = numeric::compile(manipulators::to_numeric(chain, rows));
  const double t_symbolic = seconds_since(t0) - t_read;

  const auto t1 = std::chrono::steady_clock::now();
  const std::size_t n = chain.size(), count = trajectory.waypoints.size();
  std::vector<symbolic::Waypoint> exact;
  std::vector<std::vector<double>> q(count, std::vector<double>(n));
  exact.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    exact.push_back(symbolic::make_waypoint(trajectory.waypoints[k]));
    for (std::size_t j = 0; j < n; ++j) q[k][j] = trajectory.waypoints[k][j].to_double();
  }
  numeric::PathWorkspace workspace(compiled);
  double t_crossings = 0, t_approach = 0;
  std::vector<reports::PathSample> samples;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto sample = [&](double x, double sigma, std::vector<double> distance) {
    distance.resize(functions.size(), nan);
    samples.push_back({x, sigma, std::move(distance)});
  };
  for (std::size_t k = 0; k + 1 < count; ++k) {
    reports::PathSegmentReport seg;
    seg.from = static_cast<int>(k);
    seg.to = static_cast<int>(k + 1);
    const bool last = k + 2 == count;
    const auto tc = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < functions.size(); ++i) {
      const symbolic::SegmentZeros z =
          symbolic::family_segment_zeros(functions[i], exact[k], exact[k + 1]);
      if (z.on_singular_set) seg.on_singular_set.push_back(static_cast<int>(i));
      for (const auto& zero : z.zeros) {
        if (zero.at_waypoint && zero.lower == 1 && !last)
          continue;  // reported at s = 0 of the next segment
        reports::PathCrossingReport c;
        c.factor = static_cast<int>(i);
        c.s_lower = zero.lower;
        c.s_upper = zero.upper;
        c.s = zero.at_waypoint ? zero.lower : 0.5 * zero.lower + 0.5 * zero.upper;
        c.exact = zero.at_waypoint;
        const std::size_t w = zero.lower == 0 ? k : k + 1;
        for (std::size_t j = 0; j < n; ++j)
          c.configuration.emplace_back(
              chain.joints[j].variable,
              c.exact ? manipulators::to_decimal_string(trajectory.waypoints[w][j])
                      : joint_value(q[k][j] + c.s * (q[k + 1][j] - q[k][j])));
        seg.crossings.push_back(std::move(c));
      }
      for (const auto& u : z.undecided)
        seg.undecided.push_back({static_cast<int>(i), u.lower, u.upper, u.bound, u.why});
    }
    const auto ta = std::chrono::steady_clock::now();
    t_crossings += std::chrono::duration<double>(ta - tc).count();
    const numeric::SegmentApproach a =
        numeric::closest_approach(compiled, numeric_functions, q[k], q[k + 1], workspace);
    t_approach += seconds_since(ta);
    seg.closest = {a.factor, a.s, a.distance, a.sigma_s, a.sigma_ratio};
    // A certified crossing (or a segment inside the singular set) is distance zero there.
    if (!seg.on_singular_set.empty())
      seg.closest.factor = seg.on_singular_set.front(), seg.closest.s = 0, seg.closest.distance = 0;
    else if (!seg.crossings.empty()) {
      seg.closest.factor = seg.crossings.front().factor;
      seg.closest.s = seg.crossings.front().s;
      seg.closest.distance = 0;
    }
    // The picture: values at the waypoint, and each minimum where it was found (NaN: not known
    // there).
    const double x = static_cast<double>(k);
    sample(x, a.start_sigma_ratio, a.start_distance);
    if (a.sigma_s > 0) sample(x + a.sigma_s, a.sigma_ratio, {});
    for (const auto& c : seg.crossings) {
      std::vector<double> d(functions.size(), nan);
      d[static_cast<std::size_t>(c.factor)] = 0;
      sample(x + c.s, nan, d);
    }
    if (a.factor >= 0 && seg.crossings.empty() && a.s > 0) {
      std::vector<double> d(functions.size(), nan);
      d[static_cast<std::size_t>(a.factor)] = a.distance;
      sample(x + a.s, nan, d);
    }
    if (last) {
      const numeric::SegmentApproach end =
          numeric::closest_approach(compiled, numeric_functions, q[k + 1], q[k + 1], workspace);
      sample(x + 1, end.start_sigma_ratio, end.start_distance);
    }
    report.segments.push_back(std::move(seg));
  }
  report.samples = thin(std::move(samples), 3000);
  report.seconds = seconds_since(t1);
  report.method =
      "crossings: zeros of s_i(q(s)) on [0, 1] isolated with outward-rounded interval enclosures "
      "and the interval "
      "Newton test (each certified interval holds exactly one simple zero; zeros at waypoints "
      "confirmed in exact "
      "arithmetic on the decimals as written); closest approach: |s_i|/|grad s_i| and "
      "sigma_min/sigma_max sampled "
      "at least every 0.05 rad and refined around the best sample (measured, not certified)" +
      family_method;

  // Requirements.
  const reports::PathSegmentReport* first_crossing = nullptr;
  std::size_t crossings = 0, undecided = 0, inside = 0;
  const reports::PathSegmentReport* closest = nullptr;
  for (const auto& seg : report.segments) {
    crossings += seg.crossings.size(), undecided += seg.undecided.size(),
        inside += seg.on_singular_set.size();
    if (!first_crossing &&
        (!seg.crossings.empty() || !seg.on_singular_set.empty() || !seg.undecided.empty()))
      first_crossing = &seg;
    if (seg.closest.factor >= 0 && (!closest || seg.closest.distance < closest->closest.distance))
      closest = &seg;
  }
  bool all_hold = true;
  for (const Requirement& r : requirements) {
    reports::PathRequirementResult res;
    res.requirement = r.text;
    if (r.name == "no-crossing") {
      res.holds = crossings == 0 && undecided == 0 && inside == 0;
      if (!res.holds) {
        const reports::PathSegmentReport& s = *first_crossing;
        std::string where;
        if (!s.crossings.empty())
          where = fmt::format("first s{} = 0 on segment {}-{} at s = {:.6g}",
                              s.crossings.front().factor + 1, s.from, s.to, s.crossings.front().s);
        else if (!s.on_singular_set.empty())
          where = fmt::format("segment {}-{} lies in s{} = 0", s.from, s.to,
                              s.on_singular_set.front() + 1);
        else
          where = fmt::format("undecided on segment {}-{} (s{}, s in [{:.6g}, {:.6g}])", s.from,
                              s.to, s.undecided.front().factor + 1, s.undecided.front().s_lower,
                              s.undecided.front().s_upper);
        res.why = fmt::format(
            "{} certified crossing(s), {} segment(s) inside the singular set, {} undecided "
            "piece(s); {}",
            crossings, inside, undecided, where);
      }
    } else {
      res.holds = !closest || closest->closest.distance >= r.margin;
      if (!res.holds)
        res.why = fmt::format(
            "closest approach {:.6g} rad < {:g} rad: s{} on segment {}-{} at s = {:.6g}",
            closest->closest.distance, r.margin, closest->closest.factor + 1, closest->from,
            closest->to, closest->closest.s);
    }
    all_hold = all_hold && res.holds;
    report.requirements.push_back(std::move(res));
  }

  std::string text;
  switch (format) {
    case reports::Format::json:
      text = reports::render_path_json(report);
      break;
    case reports::Format::md:
      text = reports::render_path_markdown(report);
      break;
    default:
      text = reports::render_path_text(report);
  }
  if (!o.svg.empty()) reports::write_atomically(o.svg, reports::render_path_svg(report));
  if (o.output.empty()) {
    std::cout << text;
  } else {
    const std::filesystem::path out(o.output);
    reports::write_atomically(out.parent_path() / (out.stem().string() + "-path.svg"),
                              reports::render_path_svg(report));
    reports::write_atomically(out, text);
  }
  if (format != reports::Format::text || !o.output.empty())
    for (const auto& r : report.requirements)
      if (!r.holds) std::cerr << "FAIL " << r.requirement << ": " << r.why << '\n';
  if (o.timings)
    std::cerr << fmt::format(
        "timings: read {:.3f} s, symbolic {:.3f} s, segments {:.3f} s ({} segments x {} functions; "
        "crossings {:.3f} s, closest approach {:.3f} s)\n",
        t_read, t_symbolic, report.seconds, report.segments.size(), functions.size(), t_crossings,
        t_approach);
  return all_hold ? 0 : 1;
}

}  // namespace

Verb add_path_verb(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "path", "check a joint-space trajectory (CSV waypoints) against the singular set, for CI");
  auto robot = std::make_shared<RobotOptions>();
  auto opts = std::make_shared<PathOptions>();
  add_robot_options(*command, *robot);
  command
      ->add_option("TRAJECTORY", opts->trajectory,
                   "CSV file: header q1,...,qn (optionally t first), one waypoint a line")
      ->required();
  command
      ->add_option("--require", opts->require,
                   "no-crossing, or margin RAD (repeatable; after ROBOT TRAJECTORY)")
      ->expected(1, 2)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command->add_option("--format", opts->format, "text, md or json")->capture_default_str();
  command->add_option("-o,--output", opts->output,
                      "write the report here (atomically), the picture beside it");
  command->add_option("--svg", opts->svg,
                      "write the picture (sigma ratio and distances along the path) here");
  command->add_flag("--timings", opts->timings, "print the time of each phase on stderr");
  return {command, [robot, opts] {
            for (const std::string& file : {opts->output, opts->svg})
              if (!file.empty()) reports::check_output_path(file);
            return run_path(*robot, *opts);
          }};
}

}  // namespace singscope::cli
