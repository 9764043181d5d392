// The expression language of docs/dh-files.md: exact values, precedence, round trip through GiNaC's
// printing, and every error with its column.
#define BOOST_TEST_MODULE expression
#include <boost/test/unit_test.hpp>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/manipulators/expression.hpp"
#include "singscope/manipulators/symbols.hpp"

using namespace singscope;
using GiNaC::ex;

namespace {

const std::vector<std::string> names{"a", "a2", "a3", "d4", "alpha1"};

ex parse(const std::string& s) { return manipulators::parse_expression(s, names); }

/// The column and message of the error parsing `s` raises.
std::pair<int, std::string> failure(const std::string& s) {
  try {
    parse(s);
  } catch (const manipulators::ExpressionError& e) {
    return {e.column(), e.what()};
  }
  BOOST_FAIL("'" << s << "' parsed without error");
  return {};
}

void check_failure(const std::string& s, int column, const std::string& text) {
  const auto [col, message] = failure(s);
  BOOST_TEST_INFO("expression '" << s << "': " << message);
  BOOST_TEST(col == column);
  BOOST_TEST(message.find(text) != std::string::npos);
}

}  // namespace

BOOST_AUTO_TEST_CASE(decimal_literals_are_exact_rationals) {
  BOOST_TEST(parse("0.4318").is_equal(GiNaC::numeric(2159, 5000)));
  BOOST_TEST(parse("0.15005").is_equal(GiNaC::numeric(3001, 20000)));
  BOOST_TEST(parse("1e-3").is_equal(GiNaC::numeric(1, 1000)));
  BOOST_TEST(parse("2.5E2").is_equal(GiNaC::numeric(250)));
  BOOST_TEST(parse("1.5e+1").is_equal(GiNaC::numeric(15)));
  BOOST_TEST(parse(".5").is_equal(GiNaC::numeric(1, 2)));
  BOOST_TEST(parse("007").is_equal(GiNaC::numeric(7)));
  BOOST_TEST(parse("0.1 + 0.2").is_equal(GiNaC::numeric(3, 10)));
  BOOST_TEST(GiNaC::is_a<GiNaC::numeric>(parse("-0.089159")));
  BOOST_TEST(GiNaC::ex_to<GiNaC::numeric>(parse("-0.089159")).is_rational());
}

BOOST_AUTO_TEST_CASE(degrees_and_pi_are_exact) {
  BOOST_TEST(parse("90deg").is_equal(GiNaC::Pi / 2));
  BOOST_TEST(parse("-45deg").is_equal(-GiNaC::Pi / 4));
  BOOST_TEST(parse("1.5deg").is_equal(GiNaC::Pi / 120));
  BOOST_TEST(parse("180deg").is_equal(parse("pi")));
  BOOST_TEST(parse("Pi").is_equal(GiNaC::Pi));
  BOOST_TEST(parse("-pi/2").is_equal(-GiNaC::Pi / 2));
  BOOST_TEST(parse("cos(90deg)").is_zero());
  BOOST_TEST(parse("sin(-pi/2)").is_equal(ex(-1)));
}

BOOST_AUTO_TEST_CASE(atan_gives_exact_sine_and_cosine) {
  BOOST_TEST(parse("cos(atan(3/4))").is_equal(GiNaC::numeric(4, 5)));
  BOOST_TEST(parse("sin(atan(3/4))").is_equal(GiNaC::numeric(3, 5)));
  BOOST_TEST(parse("atan2(1, 1)").is_equal(GiNaC::Pi / 4));
  BOOST_TEST(parse("atan2(1, 0)").is_equal(GiNaC::Pi / 2));
  BOOST_TEST(parse("sqrt(4)").is_equal(ex(2)));
  BOOST_TEST(parse("tan(pi/4)").is_equal(ex(1)));
}

BOOST_AUTO_TEST_CASE(names_are_the_shared_symbols) {
  BOOST_TEST(parse("a2").is_equal(manipulators::symbol_named("a2")));
  BOOST_TEST(parse("a2*a3 + d4").is_equal(parse("d4 + a3*a2")));
  BOOST_TEST(parse("alpha1").is_equal(manipulators::symbol_named("alpha1")));
}

BOOST_AUTO_TEST_CASE(precedence_and_associativity) {
  const ex a = manipulators::symbol_named("a");
  BOOST_TEST(parse("-a^2").is_equal(-GiNaC::pow(a, 2)));
  BOOST_TEST(parse("2^3^2").is_equal(ex(512)));
  BOOST_TEST(parse("2^-1").is_equal(GiNaC::numeric(1, 2)));
  BOOST_TEST(parse("1 - 2 - 3").is_equal(ex(-4)));
  BOOST_TEST(parse("12 / 2 / 3").is_equal(ex(2)));
  BOOST_TEST(parse("1 + 2*3").is_equal(ex(7)));
  BOOST_TEST(parse("(1 + 2)*3").is_equal(ex(9)));
  BOOST_TEST(parse("--1").is_equal(ex(1)));
  BOOST_TEST(parse("+a").is_equal(a));
  BOOST_TEST(parse(" \t a2 ").is_equal(manipulators::symbol_named("a2")));
}

BOOST_AUTO_TEST_CASE(round_trip_through_ginac_printing) {
  for (const char* text : {"0.4318",
                           "-pi/2",
                           "-1/2*Pi",
                           "atan(3/4)",
                           "sqrt(2)",
                           "a2^2",
                           "1/sqrt(2)",
                           "2^(1/3)",
                           "-a2*a3 + d4/7",
                           "atan2(a, a2)",
                           "sin(alpha1)*cos(alpha1)",
                           "a^(-2)",
                           "(a + a2)^3",
                           "3/2",
                           "1e-12",
                           "-0.39225",
                           "15deg",
                           "atan(a)",
                           "sqrt(a2^2 + a3^2)",
                           "cos(a - 1/3*Pi)"}) {
    const ex e = parse(text);
    const std::string printed = manipulators::to_expression_string(e);
    BOOST_TEST_INFO(text << " printed as " << printed);
    BOOST_TEST(parse(printed).is_equal(e));
  }
  BOOST_TEST(manipulators::to_expression_string(parse("0.4318")) == "2159/5000");
  BOOST_TEST(manipulators::to_expression_string(parse("-90deg")) == "-1/2*Pi");
}

BOOST_AUTO_TEST_CASE(errors_carry_the_column) {
  check_failure("", 1, "empty expression");
  check_failure("a22", 1, "did you mean 'a2'");
  check_failure("1 + a4", 5, "unknown name 'a4'");
  check_failure("1/0", 3, "division by zero");
  check_failure("a/(a2 - a2)", 3, "division by zero");
  check_failure("0^-1", 2, "division by zero");
  check_failure("sin(", 5, "unexpected end");
  check_failure("1 +", 4, "unexpected end");
  check_failure("(1 + 2", 1, "missing ')'");
  check_failure("1 + 2)", 6, "unbalanced ')'");
  check_failure("1 2", 3, "expected an operator");
  check_failure("90rad", 3, "suffix 'deg'");
  check_failure("90 deg", 4, "write 90deg without a space");
  check_failure("-1.5 deg", 6, "write 1.5deg without a space");
  check_failure("foo(1)", 1, "unknown function 'foo'");
  check_failure("sine(1)", 1, "did you mean 'sin'");
  check_failure("sin", 1, "needs an argument");
  check_failure("sin(1, 2)", 6, "takes one argument");
  check_failure("atan2(1)", 8, "two arguments");
  check_failure("atan2(0, 0)", 1, "atan2(0, 0)");
  check_failure("1 $ 2", 3, "unexpected '$'");
  check_failure("a2^a3", 4, "exponent must be a rational number");
}

BOOST_AUTO_TEST_CASE(absurd_and_non_real_numbers_are_rejected) {
  check_failure("1e13", 1, "too large");
  check_failure("1e999", 3, "absurd");
  check_failure("10^20", 1, "too large");
  check_failure("2^65", 3, "exponent too large");
  check_failure(std::string(61, '7'), 1, "more than 60 digits");
  check_failure("1e-80", 1, "too many digits");
  check_failure("1e-100", 4, "absurd");
  check_failure("sqrt(-1)", 1, "not a real number");
  check_failure("1e12*10", 1, "too large");
  BOOST_TEST(parse("1e12").is_equal(GiNaC::numeric(1000000000000L)));
  BOOST_TEST(parse("-1e12").is_equal(GiNaC::numeric(-1000000000000L)));
}

BOOST_AUTO_TEST_CASE(nesting_and_length_are_bounded) {
  check_failure(std::string(100, '(') + "1" + std::string(100, ')'), 65, "nested too deeply");
  check_failure(std::string(100, '-') + "1", 65, "nested too deeply");
  BOOST_TEST(parse(std::string(30, '(') + "1" + std::string(30, ')')).is_equal(ex(1)));
  check_failure(std::string(5000, '1'), 1, "longer than");
}

BOOST_AUTO_TEST_CASE(identifiers) {
  BOOST_TEST(manipulators::is_identifier("a2"));
  BOOST_TEST(manipulators::is_identifier("_x"));
  BOOST_TEST(!manipulators::is_identifier("2a"));
  BOOST_TEST(!manipulators::is_identifier("a-b"));
  BOOST_TEST(!manipulators::is_identifier("pi"));
  BOOST_TEST(!manipulators::is_identifier("sin"));
  BOOST_TEST(!manipulators::is_identifier(""));
  BOOST_TEST(manipulators::is_reserved_name("deg"));
}

BOOST_AUTO_TEST_CASE(angles_print_as_multiples_of_pi_and_read_back) {
  // Limits and snapped angles in messages: k*pi/m as people write it, and parse gives it back.
  for (const auto& [value, text] :
       std::vector<std::pair<ex, std::string>>{{GiNaC::numeric(-8, 9) * GiNaC::Pi, "-8*pi/9"},
                                               {GiNaC::Pi, "pi"},
                                               {-GiNaC::Pi / 2, "-pi/2"},
                                               {GiNaC::numeric(3, 2) * GiNaC::Pi, "3*pi/2"},
                                               {ex(0), "0"},
                                               {GiNaC::numeric(5, 4), "1.25"}}) {
    BOOST_TEST(manipulators::to_angle_string(value) == text);
    BOOST_TEST((parse(text) - value).is_zero(), text);
  }
}
