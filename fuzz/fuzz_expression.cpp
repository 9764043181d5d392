// libFuzzer target: parse_expression() on arbitrary text. Bad input must end in an
// ExpressionError; an expression that parses must print (to_expression_string) to text that parses
// back to the identical expression.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "manipulators/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> names{"a2", "d4", "L", "alpha1", "q1", "theta"};
  const std::string text(reinterpret_cast<const char*>(data), size);
  GiNaC::ex e;
  try {
    e = singscope::parse_expression(text, names);
  } catch (const singscope::ExpressionError&) {
    return 0;
  }
  const std::string printed = singscope::to_expression_string(e);
  try {
    const GiNaC::ex again = singscope::parse_expression(printed, names);
    if (!(again - e).is_zero()) {
      std::fprintf(stderr, "round trip changed '%s': printed '%s'\n", text.c_str(), printed.c_str());
      std::abort();
    }
  } catch (const singscope::ExpressionError& err) {
    std::fprintf(stderr, "printed form '%s' of '%s' does not parse: %s\n", printed.c_str(), text.c_str(), err.what());
    std::abort();
  }
  return 0;
}
