// singscope: the command-line program (docs/command-line.md). Registers the verbs (verbs.hpp) and
// maps every exception onto the contract's exit codes, here and nowhere else.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli/usage_errors.hpp"
#include "cli/verbs.hpp"
#include "singscope/manipulators/suggest.hpp"
#include "singscope/reports/atomic_write.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace {

constexpr int exit_usage = 2;      ///< usage error or invalid input
constexpr int exit_limit = 3;      ///< a resource limit was reached
constexpr int exit_internal = 70;  ///< a bug in singscope (EX_SOFTWARE)

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"singscope: symbolic singularity and genericity analysis of robot manipulators"};
  app.set_version_flag("--version", std::string("singscope ") + SINGSCOPE_VERSION);
  app.require_subcommand(0, 1);
  std::vector<singscope::cli::Verb> verbs;
  verbs.push_back(singscope::cli::add_analyze_verb(app));
  verbs.push_back(singscope::cli::add_check_verb(app));
  verbs.push_back(singscope::cli::add_jacobian_verb(app));
  verbs.push_back(singscope::cli::add_list_verb(app));
  verbs.push_back(singscope::cli::add_sample_verb(app));
  verbs.push_back(singscope::cli::add_path_verb(app));
  verbs.push_back(singscope::cli::add_codegen_verb(app));
  verbs.push_back(singscope::cli::add_sweep_verb(app));
  // The program takes no positional argument of its own, so a first word that is no option
  // must be a verb; a misspelt one gets a suggestion rather than CLI11's "not expected".
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& verb : verbs) names.push_back(verb.command->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      std::cerr << "error: unknown verb '" << argv[1] << "'; expected one of " << list
                << singscope::manipulators::did_you_mean(argv[1], names)
                << " (singscope --help describes them)\n";
      return exit_usage;
    }
  }
  try {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      return singscope::cli::report_parse_error(app, e, exit_usage);
    }
    for (const auto& verb : verbs)
      if (verb.command->parsed()) return verb.run();
    std::cout << app.help();
    return 0;
  } catch (const singscope::InputError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.format() << '\n';
    return exit_usage;
  } catch (const singscope::LimitError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_limit;
  } catch (const singscope::reports::OutputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return exit_usage;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory; try a smaller model or fewer samples\n";
    return exit_limit;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what()
              << " (please report this with the input that caused it)\n";
    return exit_internal;
  }
}
