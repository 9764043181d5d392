// Exact numbers as people write them: a rational whose decimal expansion ends (every URDF number)
// as that decimal, "6.28318530718" rather than 314159265359/50000000000; anything else in the
// expression syntax. Both read back to the identical value (docs/dh-files.md).
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace singscope {

/// Most digits after the decimal point to_decimal_string writes by default.
inline constexpr int max_decimal_digits = 30;

/// The finite decimal of `e` if it is a rational p/q with q = 2^a 5^b and at most `max_digits`
/// digits after the point, else to_expression_string(e).
std::string to_decimal_string(const GiNaC::ex& e, int max_digits = max_decimal_digits);

/// A double in messages ("a residual of 3.2e-07"): `significant` digits, shortest form.
std::string short_number(double v, int significant);

}  // namespace singscope
