// Command-line mistakes in the program's own words (usage_errors.hpp).
#include "cli/usage_errors.hpp"

#include <iostream>

#include "singscope/manipulators/suggest.hpp"

namespace singscope::cli {
namespace {

using manipulators::alternatives_text;
using manipulators::did_you_mean;

/// The verb being parsed (the deepest parsed subcommand), or the program itself.
CLI::App* parsed_verb(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands()) return parsed_verb(*sub);
  return &app;
}

/// Every long option of `verb` and of the program, as written on the command line.
std::vector<std::string> long_options(const CLI::App& verb, const CLI::App& program) {
  std::vector<std::string> names;
  for (const CLI::App* a : {&verb, &program})
    for (const CLI::Option* o : a->get_options())
      for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
  return names;
}

std::string help_hint(const CLI::App& verb, const CLI::App& program) {
  return &verb == &program ? "singscope --help lists the verbs and options"
                           : "singscope " + verb.get_name() + " --help lists its options";
}

}  // namespace

CLI::Validator one_of(const std::vector<std::string>& names) {
  return CLI::Validator(
      [names](std::string& value) -> std::string {
        for (const std::string& n : names)
          if (value == n) return {};
        return "'" + value + "' is not one of " + alternatives_text(names) +
               did_you_mean(value, names);
      },
      [&names] {
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ",") + n;
        return "{" + list + "}";
      }());
}

int report_parse_error(CLI::App& app, const CLI::ParseError& e, int usage_code) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
  const CLI::App& verb = *parsed_verb(app);
  const std::string where = &verb == &app ? "" : " for " + verb.get_name();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    // One line per unexpected word; a word right after an unknown option is taken as its value.
    const std::vector<std::string> extras = verb.remaining();
    const std::vector<std::string> known = long_options(verb, app);
    bool after_unknown_option = false;
    for (const std::string& word : extras) {
      if (word.size() > 1 && word[0] == '-') {
        const std::string name = word.substr(0, word.find('='));
        std::cerr << "error: unknown option '" << name << "'" << where << did_you_mean(name, known)
                  << " (" << help_hint(verb, app) << ")\n";
        after_unknown_option = word.find('=') == std::string::npos;
      } else if (!after_unknown_option) {
        std::cerr << "error: unexpected argument '" << word << "'" << where << " ("
                  << help_hint(verb, app) << ")\n";
      } else {
        after_unknown_option = false;
      }
    }
    if (!extras.empty()) return usage_code;
  }
  std::cerr << "error: " << e.what() << " (" << help_hint(verb, app) << ")\n";
  return usage_code;
}

}  // namespace singscope::cli
