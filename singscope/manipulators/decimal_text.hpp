// The printed forms of exact values in this stage, which cannot see symbolic/ (whose sorted,
// reproducible printer is symbolic/expression_text.hpp). By what each guarantees:
//   to_expression_string  the expression syntax of docs/dh-files.md, which parse_expression reads
//                         back to the identical expression; GiNaC's own term order, which may
//                         change from one process to the next (not for reports)
//   to_decimal_string     the same guarantee, with a rational whose decimal expansion ends (every
//                         URDF number) as that decimal, "6.28318530718" rather than
//                         314159265359/50000000000: what files this stage writes hold
//   short_number          a double for people ("a residual of 3.2e-07"), rounded: never exact
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace singscope::manipulators {

/// Most digits after the decimal point to_decimal_string writes by default.
inline constexpr int max_decimal_digits = 30;

/// `e` in the expression syntax; reads back to the identical expression.
std::string to_expression_string(const GiNaC::ex& e);

/// The finite decimal of `e` if it is a rational p/q with q = 2^a 5^b and at most `max_digits`
/// digits after the point, else to_expression_string(e); reads back to the identical value.
std::string to_decimal_string(const GiNaC::ex& e, int max_digits = max_decimal_digits);

/// A rational multiple of pi as people write it ("pi/4", "-2*pi/3", "pi"), else
/// to_decimal_string(e); reads back to the identical value.
std::string to_angle_string(const GiNaC::ex& e);

/// A double in messages: `significant` digits, shortest form.
std::string short_number(double v, int significant);

}  // namespace singscope::manipulators
