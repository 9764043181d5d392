// What the fuzz targets demand of one input, shared with the regression test that replays their
// reproducers (tests/manipulators/test_regressions.cpp). Each returns why the input fails, or
// nothing when it is handled: rejected with the parser's own error, or parsed and read back from
// its printed form to the same value. Any other exception escapes (a bug as well).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "manipulators/chain.hpp"
#include "manipulators/dh_file.hpp"
#include "manipulators/errors.hpp"
#include "manipulators/expression.hpp"

namespace singscope::fuzz {

/// parse_dh(): an InputError with a message, or a chain that to_dh_file() prints as a file that
/// parses to the same model.
inline std::optional<std::string> dh_file_failure(std::string_view text) {
  Chain chain;
  try {
    chain = parse_dh(text, "fuzz.yaml");
  } catch (const InputError& e) {
    if (e.diagnostics().empty() || std::string_view(e.what()).empty()) return "an InputError without a message";
    return std::nullopt;
  }
  const std::string printed = to_dh_file(chain);
  try {
    if (!same_model(chain, parse_dh(printed, "printed.yaml")))
      return "round trip changed the model; printed file:\n" + printed;
  } catch (const InputError& e) {
    return std::string("printed file does not parse (") + e.what() + "):\n" + printed;
  }
  return std::nullopt;
}

/// The names the expression target parses with.
inline const std::vector<std::string>& expression_names() {
  static const std::vector<std::string> names{"a2", "d4", "L", "alpha1", "q1", "theta"};
  return names;
}

/// parse_expression(): an ExpressionError, or an expression whose printed form parses back to it.
inline std::optional<std::string> expression_failure(std::string_view text) {
  GiNaC::ex e;
  try {
    e = parse_expression(text, expression_names());
  } catch (const ExpressionError&) {
    return std::nullopt;
  }
  const std::string printed = to_expression_string(e);
  try {
    if (!(parse_expression(printed, expression_names()) - e).is_zero())
      return "round trip changed '" + std::string(text) + "': printed '" + printed + "'";
  } catch (const ExpressionError& err) {
    return "printed form '" + printed + "' of '" + std::string(text) + "' does not parse: " + err.what();
  }
  return std::nullopt;
}

}  // namespace singscope::fuzz
