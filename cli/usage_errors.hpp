// Command-line mistakes in the program's own words: "error: ...", a "did you mean" for a misspelt
// option or choice, and where the verb's options are listed, instead of CLI11's bare messages.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace singscope::cli {

/// A validator accepting exactly `names`; a miss says which names are allowed and the closest.
CLI::Validator one_of(const std::vector<std::string>& names);

/// Prints the parse error `e` of `app` (help and version requests as CLI11 prints them) and
/// returns its exit code: 0 for --help and --version, else `usage_code`.
int report_parse_error(CLI::App& app, const CLI::ParseError& e, int usage_code);

}  // namespace singscope::cli
