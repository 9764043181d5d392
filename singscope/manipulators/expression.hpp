// The expression language of DH files (docs/dh-files.md) parsed into exact GiNaC expressions.
// Decimal literals are exact rationals. The printers whose output it reads back are in
// decimal_text.hpp.
#pragma once

#include <ginac/ginac.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace singscope::manipulators {

/// Limits on what the parser accepts as a sane number (anything beyond is an input error).
inline constexpr int max_literal_digits = 60;  ///< significant digits of one literal
inline constexpr double max_magnitude = 1e12;  ///< |number| anywhere in the parsed result
inline constexpr int max_power_exponent = 64;  ///< |n| in x^n
inline constexpr std::size_t max_expression_length = 4096;  ///< characters
inline constexpr int max_nesting_depth = 64;                ///< parentheses and function calls
/// Bits of a numerator or denominator on the way to the result (9^64^2 has 12 984): nested powers
/// of numbers (((9^64)^64)^64 ...) would otherwise exhaust time and memory before the result's
/// magnitude is checked.
inline constexpr int max_intermediate_bits = 1 << 15;

/// A malformed expression. column() is 1-based, counted in the text given to parse_expression.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(std::string message, int column, std::string unknown_name = {})
      : std::runtime_error(std::move(message)),
        column_(column),
        unknown_name_(std::move(unknown_name)) {}
  int column() const { return column_; }
  /// The name the error is about when it is an unknown name (else empty).
  const std::string& unknown_name() const { return unknown_name_; }

 private:
  int column_;
  std::string unknown_name_;
};

/// Parses `text` (docs/dh-files.md): numbers (`0.4318` = 2159/5000, `1e-3` = 1/1000), a degree
/// suffix
/// (`90deg` = Pi/2), `pi`/`Pi`, the names in `names` (as symbol_named() symbols), `+ - * / ^`
/// (`^` binds tighter than unary minus and to the right), parentheses, sin, cos, tan, sqrt, atan,
/// atan2(y, x). The result is exact and evaluated by GiNaC (`cos(atan(3/4))` is 4/5).
/// Throws ExpressionError for syntax errors, unknown names (with a "did you mean"), division by
/// zero, non-real or absurd numbers (see the limits above).
GiNaC::ex parse_expression(std::string_view text, const std::vector<std::string>& names);

/// True for a valid name of a parameter or joint variable: [A-Za-z_][A-Za-z0-9_]*, not reserved.
bool is_identifier(std::string_view s);
/// Names the expression language keeps for itself (pi, Pi, deg, the functions).
bool is_reserved_name(std::string_view s);

}  // namespace singscope::manipulators
