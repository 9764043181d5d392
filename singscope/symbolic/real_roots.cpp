// Exact Sturm-sequence real-root counting and isolation over Q with FLINT (real_roots.hpp).
#include "singscope/symbolic/real_roots.hpp"

#include <flint/flint.h>
#include <flint/fmpq.h>
#include <flint/fmpq_poly.h>
#include <flint/fmpz.h>
#include <flint/fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/symbolic/detail/flint_numbers.hpp"

namespace singscope::symbolic {
namespace {

/// Owning wrappers of FLINT values.
struct ZPoly {
  fmpz_poly_t v;
  ZPoly() { fmpz_poly_init(v); }
  ~ZPoly() { fmpz_poly_clear(v); }
  ZPoly(const ZPoly&) = delete;
  ZPoly& operator=(const ZPoly&) = delete;
};
struct QPoly {
  fmpq_poly_t v;
  QPoly() { fmpq_poly_init(v); }
  ~QPoly() { fmpq_poly_clear(v); }
  QPoly(QPoly&& other) noexcept {
    fmpq_poly_init(v);
    fmpq_poly_swap(v, other.v);
  }
  QPoly(const QPoly&) = delete;
  QPoly& operator=(const QPoly&) = delete;
};
struct Q {
  fmpq_t v;
  Q() { fmpq_init(v); }
  explicit Q(const GiNaC::numeric& n) {
    fmpq_init(v);
    detail::to_fmpq(v, n);  // GiNaC's rationals are canonical: coprime, positive denominator
  }
  ~Q() { fmpq_clear(v); }
  Q(const Q&) = delete;
  Q& operator=(const Q&) = delete;
};

/// p (nonzero, rational coefficients, only x) as a primitive integer polynomial.
void to_fmpz_poly(fmpz_poly_t out, const GiNaC::ex& p, const GiNaC::symbol& x) {
  const GiNaC::ex e = p.expand();
  if (!e.is_polynomial(x))
    throw std::invalid_argument("real_roots: " + manipulators::to_expression_string(p) +
                                " is not a polynomial in " + manipulators::to_expression_string(x));
  const int degree = e.degree(x);
  if (e.ldegree(x) < 0)
    throw std::invalid_argument("real_roots: " + manipulators::to_expression_string(p) +
                                " has negative powers");
  std::vector<GiNaC::numeric> coefficients;
  GiNaC::numeric denominator_lcm = 1;
  for (int k = 0; k <= degree; ++k) {
    const GiNaC::ex c = e.coeff(x, k);
    if (!GiNaC::is_a<GiNaC::numeric>(c) || !GiNaC::ex_to<GiNaC::numeric>(c).is_rational()) {
      throw std::invalid_argument("real_roots: coefficient " +
                                  manipulators::to_expression_string(c) + " of " +
                                  manipulators::to_expression_string(p) +
                                  " is not rational; expected a univariate polynomial over Q in " +
                                  manipulators::to_expression_string(x));
    }
    coefficients.push_back(GiNaC::ex_to<GiNaC::numeric>(c));
    denominator_lcm = GiNaC::lcm(denominator_lcm, coefficients.back().denom());
  }
  fmpz_poly_zero(out);
  fmpz_t z;
  fmpz_init(z);
  for (int k = 0; k <= degree; ++k) {
    detail::to_fmpz(z, coefficients[static_cast<std::size_t>(k)] * denominator_lcm);
    fmpz_poly_set_coeff_fmpz(out, k, z);
  }
  fmpz_clear(z);
  if (fmpz_poly_is_zero(out))
    throw std::invalid_argument("real_roots: the zero polynomial has no finite root set");
  fmpz_poly_primitive_part(out, out);
}

/// The square-free part p / gcd(p, p') of p.
void square_free_part(fmpz_poly_t out, const fmpz_poly_t p) {
  ZPoly derivative, g;
  fmpz_poly_derivative(derivative.v, p);
  if (fmpz_poly_is_zero(derivative.v)) {
    fmpz_poly_set(out, p);
    return;
  }
  fmpz_poly_gcd(g.v, p, derivative.v);
  fmpz_poly_div(out, p, g.v);
  fmpz_poly_primitive_part(out, out);
}

/// The Sturm sequence p0 = p, p1 = p', p_{k+1} = -rem(p_{k-1}, p_k) over Q.
std::vector<QPoly> sturm_sequence(const fmpz_poly_t p) {
  std::vector<QPoly> sequence;
  sequence.emplace_back();
  fmpq_poly_set_fmpz_poly(sequence.back().v, p);
  sequence.emplace_back();
  fmpq_poly_derivative(sequence.back().v, sequence[0].v);
  while (!fmpq_poly_is_zero(sequence.back().v) && fmpq_poly_degree(sequence.back().v) > 0) {
    QPoly next;
    const std::size_t k = sequence.size();
    fmpq_poly_rem(next.v, sequence[k - 2].v, sequence[k - 1].v);
    if (fmpq_poly_is_zero(next.v)) break;
    fmpq_poly_neg(next.v, next.v);
    sequence.push_back(std::move(next));
  }
  if (fmpq_poly_is_zero(sequence.back().v)) sequence.pop_back();
  return sequence;
}

/// Sign variations of the sequence at a (zeros dropped).
int variations(const std::vector<QPoly>& sequence, const fmpq_t a) {
  Q value;
  int count = 0, previous = 0;
  for (const auto& s : sequence) {
    fmpq_poly_evaluate_fmpq(value.v, s.v, a);
    const int sign = fmpq_sgn(value.v);
    if (sign == 0) continue;
    if (previous != 0 && sign != previous) ++count;
    previous = sign;
  }
  return count;
}

int sign_at(const fmpz_poly_t p, const fmpq_t a) {
  Q value;
  fmpz_poly_evaluate_fmpq(value.v, p, a);
  return fmpq_sgn(value.v);
}

/// A strict bound B on the absolute values of the complex roots: FLINT's bound plus one.
GiNaC::numeric root_bound(const fmpz_poly_t p) {
  fmpz_t bound;
  fmpz_init(bound);
  fmpz_poly_bound_roots(bound, p);
  GiNaC::numeric result = detail::from_fmpz(bound) + 1;
  fmpz_clear(bound);
  return result;
}

/// An interval (L / 2^k, U / 2^k) with integer L < U, the form of every interval that
/// isolate_real_roots returns (bisections of (-B, B], B an integer). Bisecting it keeps the
/// integer gap U - L and raises k, and p's sign at M / 2^k is the sign of the integer
/// 2^(k deg p) p(M / 2^k): the same midpoints as bisection in Q, with neither gcds nor
/// denominators.
struct Dyadic {
  fmpz_t low, high;
  ulong k = 0;
  Dyadic() {
    fmpz_init(low);
    fmpz_init(high);
  }
  ~Dyadic() {
    fmpz_clear(low);
    fmpz_clear(high);
  }
  Dyadic(const Dyadic&) = delete;
  Dyadic& operator=(const Dyadic&) = delete;

  /// False unless both denominators are powers of two.
  bool set(const fmpq_t lower, const fmpq_t upper) {
    const fmpz* dl = fmpq_denref(lower);
    const fmpz* du = fmpq_denref(upper);
    const flint_bitcnt_t vl = fmpz_val2(dl), vu = fmpz_val2(du);
    if (fmpz_bits(dl) != vl + 1 || fmpz_bits(du) != vu + 1) return false;
    k = std::max(vl, vu);
    fmpz_mul_2exp(low, fmpq_numref(lower), k - vl);
    fmpz_mul_2exp(high, fmpq_numref(upper), k - vu);
    return true;
  }

  /// The sign of p at m / 2^k.
  int sign_at(const fmpz_poly_t p, const fmpz_t m) const {
    const slong d = fmpz_poly_degree(p);
    fmpz_t acc, term;
    fmpz_init(acc);
    fmpz_init(term);
    fmpz_poly_get_coeff_fmpz(acc, p, d);
    for (slong i = d - 1; i >= 0; --i) {
      fmpz_mul(acc, acc, m);
      fmpz_poly_get_coeff_fmpz(term, p, i);
      fmpz_mul_2exp(term, term, k * static_cast<ulong>(d - i));
      fmpz_add(acc, acc, term);
    }
    const int sign = fmpz_sgn(acc);
    fmpz_clear(acc);
    fmpz_clear(term);
    return sign;
  }

  GiNaC::numeric value(const fmpz_t numerator) const {
    Q q;
    fmpz_set(fmpq_numref(q.v), numerator);  // q was 0/1: now numerator / 1, canonical
    fmpq_div_2exp(q.v, q.v, k);
    return detail::from_fmpq(q.v);
  }

  /// Bisects until the width is at most `width` (s_low: p's sign at the lower end).
  RealRoot bisect(const fmpz_poly_t p, int s_low, const GiNaC::numeric& width) {
    // Stop when (U - L) / 2^k <= a / b, i.e. (U - L) b <= a 2^k.
    Q w(width);
    fmpz_t gap_b, a_scaled, middle;
    fmpz_init(gap_b);
    fmpz_init(a_scaled);
    fmpz_init(middle);
    fmpz_sub(gap_b, high, low);
    fmpz_mul(gap_b, gap_b, fmpq_denref(w.v));
    fmpz_mul_2exp(a_scaled, fmpq_numref(w.v), k);
    std::optional<RealRoot> exact;
    while (fmpz_cmp(gap_b, a_scaled) > 0) {
      fmpz_add(middle, low, high);  // the midpoint at scale k + 1
      fmpz_mul_2exp(low, low, 1);
      fmpz_mul_2exp(high, high, 1);
      fmpz_mul_2exp(a_scaled, a_scaled, 1);
      ++k;
      const int sm = sign_at(p, middle);
      if (sm == 0) {
        const GiNaC::numeric m = value(middle);
        exact = RealRoot{m, m};
        break;
      }
      fmpz_swap(sm == s_low ? low : high, middle);
    }
    fmpz_clear(gap_b);
    fmpz_clear(a_scaled);
    fmpz_clear(middle);
    return exact ? *exact : RealRoot{value(low), value(high)};
  }
};

}  // namespace

long count_real_roots(const GiNaC::ex& p, const GiNaC::symbol& x) {
  ZPoly poly, free;
  to_fmpz_poly(poly.v, p, x);
  if (fmpz_poly_degree(poly.v) == 0) return 0;
  square_free_part(free.v, poly.v);
  return static_cast<long>(fmpz_poly_num_real_roots_sturm(free.v));
}

std::vector<RealRoot> isolate_real_roots(const GiNaC::ex& p, const GiNaC::symbol& x) {
  ZPoly poly, free;
  to_fmpz_poly(poly.v, p, x);
  std::vector<RealRoot> roots;
  if (fmpz_poly_degree(poly.v) == 0) return roots;
  square_free_part(free.v, poly.v);
  const auto sequence = sturm_sequence(free.v);
  const GiNaC::numeric bound = root_bound(free.v);
  auto v_at = [&](const GiNaC::numeric& a) {
    Q q(a);
    return variations(sequence, q.v);
  };
  // Work list of half-open intervals (a, b] with their counts V(a) - V(b).
  struct Pending {
    GiNaC::numeric a, b;
    int va, vb;
  };
  std::vector<Pending> work{{-bound, bound, v_at(-bound), v_at(bound)}};
  while (!work.empty()) {
    const Pending piece = work.back();
    work.pop_back();
    const int count = piece.va - piece.vb;
    if (count <= 0) continue;
    Q b(piece.b);
    if (count == 1) {
      if (sign_at(free.v, b.v) == 0) {
        roots.push_back(RealRoot{piece.b, piece.b});
        continue;
      }
      // The root lies in (a, b); a may be another (exact) root: move a right until it is not.
      RealRoot r{piece.a, piece.b};
      for (;;) {
        Q a(r.lower);
        if (sign_at(free.v, a.v) != 0) break;
        const GiNaC::numeric m = (r.lower + r.upper) / 2;
        Q qm(m);
        if (sign_at(free.v, qm.v) == 0) {
          r = RealRoot{m, m};
          break;
        }
        if (v_at(m) - piece.vb == 1) {
          r.lower = m;
        } else {
          r.upper = m;
        }
      }
      roots.push_back(r);
      continue;
    }
    const GiNaC::numeric m = (piece.a + piece.b) / 2;
    const int vm = v_at(m);
    work.push_back(Pending{piece.a, m, piece.va, vm});
    work.push_back(Pending{m, piece.b, vm, piece.vb});
  }
  std::sort(roots.begin(), roots.end(),
            [](const RealRoot& l, const RealRoot& r) { return l.lower < r.lower; });
  return roots;
}

std::vector<GiNaC::numeric> rational_roots(const GiNaC::ex& p, const GiNaC::symbol& x) {
  ZPoly poly;
  to_fmpz_poly(poly.v, p, x);
  std::vector<GiNaC::numeric> roots;
  if (fmpz_poly_degree(poly.v) == 0) return roots;
  fmpz_poly_factor_t factors;
  fmpz_poly_factor_init(factors);
  fmpz_poly_factor(factors, poly.v);
  for (slong i = 0; i < factors->num; ++i) {
    const fmpz_poly_struct* f = factors->p + i;
    if (fmpz_poly_degree(f) != 1) continue;
    fmpz_t c0, c1;
    fmpz_init(c0);
    fmpz_init(c1);
    fmpz_poly_get_coeff_fmpz(c0, f, 0);
    fmpz_poly_get_coeff_fmpz(c1, f, 1);
    roots.push_back(-detail::from_fmpz(c0) / detail::from_fmpz(c1));
    fmpz_clear(c0);
    fmpz_clear(c1);
  }
  fmpz_poly_factor_clear(factors);
  std::sort(roots.begin(), roots.end(),
            [](const GiNaC::numeric& l, const GiNaC::numeric& r) { return l < r; });
  return roots;
}

RealRoot refine_real_root(const GiNaC::ex& p, const GiNaC::symbol& x, RealRoot root,
                          const GiNaC::numeric& width) {
  if (root.exact()) return root;
  ZPoly poly, free;
  to_fmpz_poly(poly.v, p, x);
  square_free_part(free.v, poly.v);
  Q lower(root.lower), upper(root.upper);
  const int s_lower = sign_at(free.v, lower.v);
  if (s_lower == 0) return RealRoot{root.lower, root.lower};
  if (sign_at(free.v, upper.v) == 0) return RealRoot{root.upper, root.upper};
  if (Dyadic interval; interval.set(lower.v, upper.v))
    return interval.bisect(free.v, s_lower, width);
  // Other endpoints: bisection in FLINT's rationals.
  Q limit(width), gap, middle;
  for (;;) {
    fmpq_sub(gap.v, upper.v, lower.v);
    if (fmpq_cmp(gap.v, limit.v) <= 0) break;
    fmpq_add(middle.v, lower.v, upper.v);
    fmpq_div_2exp(middle.v, middle.v, 1);
    const int sm = sign_at(free.v, middle.v);
    if (sm == 0) {
      const GiNaC::numeric m = detail::from_fmpq(middle.v);
      return RealRoot{m, m};
    }
    fmpq_swap(sm == s_lower ? lower.v : upper.v, middle.v);
  }
  return RealRoot{detail::from_fmpq(lower.v), detail::from_fmpq(upper.v)};
}

std::string to_decimal(const GiNaC::numeric& value, int digits) {
  if (value.is_integer()) return manipulators::to_expression_string(value);
  const bool negative = value.is_negative();
  const GiNaC::numeric magnitude = GiNaC::abs(value);
  // Find e with 10^(e-1) <= |value| < 10^e, then round |value| * 10^(digits - e) to an integer.
  int e = 0;
  GiNaC::numeric scale = 1;
  while (magnitude >= scale) {
    scale *= 10;
    ++e;
  }
  while (magnitude * 10 < scale) {
    scale /= 10;
    --e;
  }
  const GiNaC::numeric shifted =
      magnitude * GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(digits - e));
  GiNaC::numeric rounded = GiNaC::iquo(shifted.numer() * 2 + shifted.denom(), shifted.denom() * 2);
  std::string mantissa = manipulators::to_expression_string(rounded);
  int point = e;                                            // digits before the decimal point
  if (static_cast<int>(mantissa.size()) > digits) ++point;  // rounding carried into a new digit
  std::string text;
  if (point <= 0) {
    text = "0." + std::string(static_cast<std::size_t>(-point), '0') + mantissa;
  } else if (point >= static_cast<int>(mantissa.size())) {
    text = mantissa + std::string(static_cast<std::size_t>(point) - mantissa.size(), '0');
  } else {
    text = mantissa.substr(0, static_cast<std::size_t>(point)) + "." +
           mantissa.substr(static_cast<std::size_t>(point));
  }
  if (text.find('.') != std::string::npos) {
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
  }
  return negative ? "-" + text : text;
}

}  // namespace singscope::symbolic
