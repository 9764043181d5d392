// Recursive-descent parser for docs/dh-files.md expressions:
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power
//   power   := primary ('^' unary)?
//   primary := number ['deg'] | name | function '(' sum [',' sum] ')' | '(' sum ')'
#include "singscope/manipulators/expression.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <sstream>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/manipulators/suggest.hpp"
#include "singscope/manipulators/symbols.hpp"

namespace singscope::manipulators {

namespace {

constexpr std::array<std::string_view, 6> function_names{"sin",  "cos",  "tan",
                                                         "sqrt", "atan", "atan2"};

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string describe_names(const std::vector<std::string>& names) {
  if (names.empty()) return "a number or pi";
  std::string out = "a number, pi or a parameter (";
  for (std::size_t i = 0; i < names.size() && i < 8; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > 8) out += ", ...";
  return out + ")";
}

/// An exponent the parser reads: rational, |n| and its denominator at most max_power_exponent.
bool exponent_in_range(const GiNaC::numeric& n) {
  return n.is_rational() && GiNaC::abs(n) <= max_power_exponent &&
         GiNaC::denom(n) <= max_power_exponent;
}

/// Checks that every number in `e` is real and of sane size, and every power's exponent one the
/// parser reads (GiNaC combines pi^(1/32)*pi^(1/33) into pi^(65/1056), whose printed form would
/// not read back); returns the offending one, if any.
std::optional<std::string> insane_number(const GiNaC::ex& e) {
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (GiNaC::is_a<GiNaC::power>(*it)) {
      const GiNaC::ex exponent = it->op(1);
      if (GiNaC::is_a<GiNaC::numeric>(exponent) &&
          !exponent_in_range(GiNaC::ex_to<GiNaC::numeric>(exponent))) {
        return "exponent too large in " + to_expression_string(*it) + "; expected at most " +
               std::to_string(max_power_exponent) + " in size, with a denominator of at most " +
               std::to_string(max_power_exponent);
      }
      continue;
    }
    if (!GiNaC::is_a<GiNaC::numeric>(*it)) continue;
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(*it);
    const std::string text = to_expression_string(n);
    if (!n.is_real()) return "the value is not a real number (" + text + ")";
    if (!n.is_rational()) return "the value is not exact (" + text + ")";
    const GiNaC::numeric limit(static_cast<long>(max_magnitude));
    if (GiNaC::abs(n) > limit)
      return "the number " + text + " is too large; expected a magnitude of at most 1e12";
    std::ostringstream num, den;
    num << GiNaC::abs(GiNaC::numer(n));
    den << GiNaC::denom(n);
    if (num.str().size() > static_cast<std::size_t>(max_literal_digits) ||
        den.str().size() > static_cast<std::size_t>(max_literal_digits))
      return "the number " + text + " has too many digits; expected at most " +
             std::to_string(max_literal_digits);
  }
  return std::nullopt;
}

/// Bits of the largest numerator or denominator among the exact numbers in `e`.
long largest_number_bits(const GiNaC::ex& e) {
  long bits = 0;
  const auto add = [&](const GiNaC::numeric& r) {
    bits = std::max<long>({bits, GiNaC::numer(r).int_length(), GiNaC::denom(r).int_length()});
  };
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::numeric>(*it)) continue;
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(*it);
    if (n.is_rational()) {
      add(n);
    } else if (n.is_crational()) {
      add(n.real());
      add(n.imag());
    }
  }
  return bits;
}

class Parser {
 public:
  Parser(std::string_view text, const std::vector<std::string>& names) : s_(text), names_(names) {}

  GiNaC::ex parse() {
    skip_space();
    if (at_end()) fail("empty expression; expected a number, pi or a parameter name", 0);
    GiNaC::ex e = sum();
    skip_space();
    if (!at_end()) {
      if (s_[pos_] == ')') fail("unbalanced ')'; expected an operator or the end", pos_);
      fail("unexpected '" + std::string(1, s_[pos_]) +
               "'; expected an operator (+ - * / ^) or the end",
           pos_);
    }
    if (auto why = insane_number(e)) fail(*why, 0);
    return e;
  }

 private:
  [[noreturn]] void fail(const std::string& message, std::size_t at) const {
    throw ExpressionError(message, static_cast<int>(at) + 1);
  }
  bool at_end() const { return pos_ >= s_.size(); }
  void skip_space() {
    while (!at_end() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (!at_end() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  struct DepthGuard {
    Parser& p;
    explicit DepthGuard(Parser& parser, std::size_t at) : p(parser) {
      if (++p.depth_ > max_nesting_depth)
        p.fail("expression nested too deeply; expected at most " +
                   std::to_string(max_nesting_depth) + " levels of parentheses",
               at);
    }
    ~DepthGuard() { --p.depth_; }
    DepthGuard(const DepthGuard&) = delete;
    DepthGuard& operator=(const DepthGuard&) = delete;
  };

  /// `e`, the result of the operation at `at`, unless one of its numbers is absurdly long.
  GiNaC::ex bounded(GiNaC::ex e, std::size_t at) const {
    if (largest_number_bits(e) > max_intermediate_bits)
      fail("number is too large; expected a magnitude of at most 1e12", at);
    return e;
  }

  GiNaC::ex sum() {
    GiNaC::ex e = product();
    for (;;) {
      skip_space();
      const std::size_t at = pos_;
      if (accept('+'))
        e = bounded(e + product(), at);
      else if (accept('-'))
        e = bounded(e - product(), at);
      else
        return e;
    }
  }

  GiNaC::ex product() {
    GiNaC::ex e = unary();
    for (;;) {
      skip_space();
      const std::size_t op_at = pos_;
      if (accept('*')) {
        e = bounded(e * unary(), op_at);
      } else if (accept('/')) {
        skip_space();
        const std::size_t at = pos_;
        GiNaC::ex d = unary();
        if (d.is_zero()) fail("division by zero", at);
        e = bounded(guarded([&] { return e / d; }, at), op_at);
      } else {
        return e;
      }
    }
  }

  GiNaC::ex unary() {
    skip_space();
    const std::size_t at = pos_;
    if (accept('-')) {
      DepthGuard guard(*this, at);
      return -unary();
    }
    if (accept('+')) {
      DepthGuard guard(*this, at);
      return unary();
    }
    return power();
  }

  GiNaC::ex power() {
    GiNaC::ex base = primary();
    skip_space();
    const std::size_t at = pos_;
    if (!accept('^')) return base;
    DepthGuard guard(*this, at);
    skip_space();
    const std::size_t exponent_at = pos_;
    GiNaC::ex exponent = unary();
    if (!GiNaC::is_a<GiNaC::numeric>(exponent) || !exponent.info(GiNaC::info_flags::rational))
      fail("exponent must be a rational number", exponent_at);
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(exponent);
    if (!exponent_in_range(n))
      fail(
          "exponent too large; expected at most " + std::to_string(max_power_exponent) + " in size",
          exponent_at);
    if (base.is_zero() && n.is_negative()) fail("division by zero (0 to a negative power)", at);
    // A power multiplies the length of the numbers in its base by at most |n|; refuse before
    // computing one that would be absurdly long.
    if (static_cast<double>(largest_number_bits(base)) * GiNaC::abs(n).to_double() >
        max_intermediate_bits)
      fail("number is too large; expected a magnitude of at most 1e12", at);
    return bounded(guarded([&] { return GiNaC::pow(base, exponent); }, at), at);
  }

  GiNaC::ex primary() {
    skip_space();
    if (at_end()) fail("unexpected end of expression; expected a number, a name or '('", pos_);
    const std::size_t at = pos_;
    const char c = s_[pos_];
    if (c == '(') {
      DepthGuard guard(*this, at);
      ++pos_;
      GiNaC::ex e = sum();
      if (!accept(')')) fail("missing ')' for the '(' here", at);
      return e;
    }
    if (is_digit(c) || (c == '.' && pos_ + 1 < s_.size() && is_digit(s_[pos_ + 1])))
      return number();
    if (is_name_start(c)) return name_or_call();
    fail("unexpected '" + std::string(1, c) + "'; expected a number, a name or '('", at);
  }

  GiNaC::ex number() {
    const std::size_t at = pos_;
    std::string digits;  // all significant digits, integer and fraction part
    int scale = 0;       // value = digits * 10^scale
    while (!at_end() && is_digit(s_[pos_])) digits += s_[pos_++];
    if (!at_end() && s_[pos_] == '.') {
      ++pos_;
      while (!at_end() && is_digit(s_[pos_])) {
        digits += s_[pos_++];
        --scale;
      }
    }
    if (!at_end() && (s_[pos_] == 'e' || s_[pos_] == 'E') && pos_ + 1 < s_.size() &&
        (is_digit(s_[pos_ + 1]) || ((s_[pos_ + 1] == '+' || s_[pos_ + 1] == '-') &&
                                    pos_ + 2 < s_.size() && is_digit(s_[pos_ + 2])))) {
      ++pos_;
      int sign = 1;
      if (s_[pos_] == '+' || s_[pos_] == '-') sign = s_[pos_++] == '-' ? -1 : 1;
      const std::size_t exp_at = pos_;
      int exponent = 0;
      while (!at_end() && is_digit(s_[pos_])) {
        exponent = exponent * 10 + (s_[pos_++] - '0');
        if (exponent > 99) fail("exponent of the number is absurd; expected at most e12", exp_at);
      }
      scale += sign * exponent;
    }
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
    if (digits.size() > static_cast<std::size_t>(max_literal_digits))
      fail("number has more than " + std::to_string(max_literal_digits) + " digits", at);
    GiNaC::numeric value = digits.empty() ? GiNaC::numeric(0) : GiNaC::numeric(digits.c_str());
    if (!value.is_zero()) {
      // A literal may be as long as a numerator the printer writes (p/q with p, q of at most
      // max_literal_digits digits, |p/q| <= 1e12); max_magnitude is checked on the numbers of the
      // result (insane_number), so 666666666665910841/1000000 reads back and 1e13 does not.
      if (static_cast<int>(digits.size()) + scale > max_literal_digits)
        fail("number is too large; expected a magnitude of at most 1e12", at);
      if (scale < -2 * max_literal_digits) fail("number is absurdly small", at);
      value *= GiNaC::numeric(10).power(scale);
    }
    if (const std::size_t deg_at = spaced_deg(); deg_at != 0)
      fail("'deg' after a space; write " + std::string(s_.substr(at, pos_ - at)) +
               "deg without a space",
           deg_at);
    if (!at_end() && is_name_start(s_[pos_])) {
      const std::size_t suffix_at = pos_;
      std::string suffix;
      while (!at_end() && is_name_char(s_[pos_])) suffix += s_[pos_++];
      if (suffix != "deg")
        fail("unexpected '" + suffix + "' after a number; expected an operator or the suffix 'deg'",
             suffix_at);
      return GiNaC::ex(value) * GiNaC::Pi / 180;
    }
    return value;
  }

  /// Where `deg` starts when blanks and then the word `deg` follow (as in `90 deg`), else 0.
  std::size_t spaced_deg() const {
    std::size_t j = pos_;
    while (j < s_.size() && (s_[j] == ' ' || s_[j] == '\t')) ++j;
    if (j == pos_ || s_.compare(j, 3, "deg") != 0) return 0;
    return j + 3 < s_.size() && is_name_char(s_[j + 3]) ? 0 : j;
  }

  GiNaC::ex name_or_call() {
    const std::size_t at = pos_;
    std::string name;
    while (!at_end() && is_name_char(s_[pos_])) name += s_[pos_++];
    skip_space();
    const bool call = !at_end() && s_[pos_] == '(';
    const bool is_function =
        std::find(function_names.begin(), function_names.end(), name) != function_names.end();
    if (call) {
      if (!is_function) {
        std::vector<std::string> fs(function_names.begin(), function_names.end());
        fail("unknown function '" + name + "'; expected sin, cos, tan, sqrt, atan or atan2" +
                 did_you_mean(name, fs),
             at);
      }
      return call_function(name, at);
    }
    if (is_function)
      fail("function '" + name + "' needs an argument in parentheses: " + name + "(...)", at);
    if (name == "pi" || name == "Pi") return GiNaC::Pi;
    if (std::find(names_.begin(), names_.end(), name) != names_.end()) return symbol_named(name);
    std::vector<std::string> candidates = names_;
    candidates.push_back("pi");
    throw ExpressionError("unknown name '" + name + "'; expected " + describe_names(names_) +
                              did_you_mean(name, candidates),
                          static_cast<int>(at) + 1, name);
  }

  GiNaC::ex call_function(const std::string& f, std::size_t at) {
    DepthGuard guard(*this, at);
    accept('(');
    GiNaC::ex x = sum();
    std::optional<GiNaC::ex> y;
    if (f == "atan2") {
      if (!accept(',')) fail("atan2 takes two arguments; expected atan2(y, x)", pos_);
      y = sum();
    }
    if (!accept(')')) {
      if (!at_end() && s_[pos_] == ',')
        fail(f + " takes one argument; expected " + f + "(x)", pos_);
      fail("missing ')' to close " + f + "(", pos_);
    }
    return guarded(
        [&]() -> GiNaC::ex {
          if (f == "sin") return GiNaC::sin(x);
          if (f == "cos") return GiNaC::cos(x);
          if (f == "tan") return GiNaC::tan(x);
          if (f == "sqrt") return GiNaC::sqrt(x);
          if (f == "atan") return GiNaC::atan(x);
          if (x.is_zero() && y->is_zero()) throw std::domain_error("atan2(0, 0) is undefined");
          return GiNaC::atan2(x, *y);
        },
        at);
  }

  /// Runs a GiNaC operation; its exceptions (poles, domain errors) become ExpressionErrors.
  template <class F>
  GiNaC::ex guarded(F&& f, std::size_t at) {
    try {
      return f();
    } catch (const std::exception& e) {
      fail(std::string("cannot evaluate: ") + e.what(), at);
    }
  }

  std::string_view s_;
  const std::vector<std::string>& names_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

GiNaC::ex parse_expression(std::string_view text, const std::vector<std::string>& names) {
  if (text.size() > max_expression_length)
    throw ExpressionError(
        "expression longer than " + std::to_string(max_expression_length) + " characters", 1);
  return Parser(text, names).parse();
}

bool is_identifier(std::string_view s) {
  if (s.empty() || !is_name_start(s[0])) return false;
  if (!std::all_of(s.begin(), s.end(), is_name_char)) return false;
  return !is_reserved_name(s);
}

bool is_reserved_name(std::string_view s) {
  if (s == "pi" || s == "Pi" || s == "deg" || s == "I" || s == "E") return true;
  return std::find(function_names.begin(), function_names.end(), s) != function_names.end();
}

}  // namespace singscope::manipulators
