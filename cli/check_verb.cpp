// `singscope check ROBOT --require ...`: the analysis judged against requirements for CI
// (docs/ci.md). One `FAIL <requirement>: <why>` line per failure (PASS lines with --verbose);
// exit 0 when all hold, 1 otherwise (docs/command-line.md).
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/analysis_options.hpp"
#include "cli/parallel_input.hpp"
#include "cli/requirements.hpp"
#include "cli/robot_input.hpp"
#include "cli/usage_errors.hpp"
#include "cli/verbs.hpp"
#include "cli/watchdog.hpp"
#include "singscope/reports/atomic_write.hpp"
#include "singscope/reports/json_report.hpp"
#include "singscope/symbolic/parallel_jacobians.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::cli {

namespace {

reports::Analysis read_baseline(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("cannot open the baseline report '" + path + "'", SourceLocation{path, 0, 0});
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return reports::analysis_from_json(text.str());
  } catch (const std::exception& e) {
    throw InputError(std::string("the baseline is not a singscope JSON report: ") + e.what(),
                     SourceLocation{path, 0, 0});
  }
}

}  // namespace

Verb add_check_verb(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "check", "the analysis judged against requirements, for CI (exit 1 on failure)");
  auto robot = std::make_shared<RobotOptions>();
  auto opts = std::make_shared<AnalysisCliOptions>();
  auto require = std::make_shared<std::vector<std::string>>();
  auto baseline = std::make_shared<std::string>();
  auto verbose = std::make_shared<bool>(false);
  add_robot_options(*command, *robot);
  add_analysis_options(*command, *opts);
  command
      ->add_option("--require", *require,
                   "generic, not-degenerate, agreement, generic-within-limits (repeatable)")
      ->check(one_of(requirement_names()))
      ->take_all();
  command->add_option("--baseline", *baseline,
                      "REPORT.json: require the singularity structure of a stored report");
  command->add_flag("--verbose", *verbose, "also print PASS lines");
  return {command, [robot, opts, require, baseline, verbose] {
            if (require->empty() && baseline->empty())
              throw InputError(
                  "check needs at least one --require or --baseline; requirements: generic, "
                  "not-degenerate, agreement, generic-within-limits");
            if (!opts->output.empty()) reports::check_output_path(opts->output);
            Watchdog watchdog(opts->timeout);
            const auto mechanism = load_parallel(robot->robot);
            if (mechanism)
              for (const std::string& r : *require)
                if (r == "generic" || r == "generic-within-limits")
                  throw InputError("--require " + r + " does not apply to the parallel mechanism " +
                                   mechanism->name +
                                   ": Pai & Leu's genericity test is for serial arms, so there is "
                                   "no verdict to require; "
                                   "require not-degenerate or agreement");
            // A parallel mechanism is compared in the ring of its actuated and platform variables.
            const std::unique_ptr<symbolic::ParallelAnalysis> parallel =
                mechanism ? std::make_unique<symbolic::ParallelAnalysis>(
                                symbolic::analyze_parallel(*mechanism))
                          : nullptr;
            const manipulators::Chain chain =
                parallel ? *parallel->variables_chain : load_robot(*robot);
            std::optional<reports::Analysis> stored;
            if (!baseline->empty()) stored = read_baseline(*baseline);
            pipeline::AnalyzeOptions options = to_pipeline_options(*opts);
            const bool wants_agreement =
                std::find(require->begin(), require->end(), "agreement") != require->end();
            options.numeric = !opts->no_numeric || wants_agreement;
            const reports::Analysis analysis = mechanism ? pipeline::analyze(*mechanism, options)
                                                         : pipeline::analyze(chain, options);
            watchdog.disarm();
            if (!opts->output.empty())
              emit_report(analysis,
                          parse_format(opts->format, {reports::Format::text, reports::Format::md,
                                                      reports::Format::tex, reports::Format::json}),
                          *opts);
            std::vector<RequirementResult> results;
            for (const std::string& r : *require) results.push_back(judge(r, analysis));
            if (stored) results.push_back(compare_with_baseline(analysis, chain, *stored));
            bool all = true;
            for (const RequirementResult& r : results) {
              all = all && r.holds;
              if (!r.holds || *verbose) {
                std::string why;
                for (const auto& x : r.reasons) why += (why.empty() ? "" : "; ") + x;
                std::cout << (r.holds ? "PASS " : "FAIL ") << r.requirement << ": " << why << '\n';
              }
            }
            if (!analysis.complete) {
              std::cout << "FAIL complete: the analysis hit a limit; some verdicts are undecided\n";
              std::cerr << partial_analysis_message(opts->timeout) << '\n';
              return 3;
            }
            return all ? 0 : 1;
          }};
}

}  // namespace singscope::cli
