#include "singscope/manipulators/decimal_text.hpp"

#include <algorithm>
#include <sstream>

namespace singscope::manipulators {

std::string to_expression_string(const GiNaC::ex& e) {
  // GiNaC's printing is the expression syntax (parse_expression reads it back).
  std::ostringstream os;
  os << e;
  return os.str();
}

std::string to_decimal_string(const GiNaC::ex& e, int max_digits) {
  if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_rational() ||
      GiNaC::ex_to<GiNaC::numeric>(e).is_integer())
    return to_expression_string(e);
  const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(e);
  // q = 2^a 5^b: then v * 10^k is an integer for k = max(a, b).
  GiNaC::numeric q = v.denom();
  int twos = 0, fives = 0;
  while (GiNaC::irem(q, 2).is_zero()) q = q / 2, ++twos;
  while (GiNaC::irem(q, 5).is_zero()) q = q / 5, ++fives;
  const int k = std::max(twos, fives);
  if (!q.is_equal(1) || k > max_digits) return to_expression_string(e);
  const GiNaC::numeric scaled = GiNaC::abs(v) * GiNaC::numeric(10).power(k);  // an integer
  std::ostringstream os;
  os << scaled;
  std::string digits = os.str();
  if (digits.size() <= static_cast<std::size_t>(k))
    digits.insert(0, static_cast<std::size_t>(k) + 1 - digits.size(), '0');
  digits.insert(digits.size() - static_cast<std::size_t>(k), ".");
  return (v.is_negative() ? "-" : "") + digits;
}

std::string to_angle_string(const GiNaC::ex& e) {
  const GiNaC::ex turns = e / GiNaC::Pi;  // GiNaC folds r*Pi/Pi to r
  if (e.is_zero() || !GiNaC::is_a<GiNaC::numeric>(turns) ||
      !GiNaC::ex_to<GiNaC::numeric>(turns).is_rational())
    return to_decimal_string(e);
  const GiNaC::numeric r = GiNaC::ex_to<GiNaC::numeric>(turns);
  const GiNaC::numeric n = r.numer(), d = r.denom();
  const std::string num = n == 1 ? "pi" : n == -1 ? "-pi" : to_expression_string(n) + "*pi";
  return d == 1 ? num : num + "/" + to_expression_string(d);
}

std::string short_number(double v, int significant) {
  std::ostringstream os;
  os.precision(significant);
  os << v;
  return os.str();
}

}  // namespace singscope::manipulators
