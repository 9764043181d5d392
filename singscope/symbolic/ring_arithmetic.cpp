#include "singscope/symbolic/ring_arithmetic.hpp"

#include <flint/fmpq.h>
#include <flint/fmpz.h>

#include <limits>
#include <sstream>
#include <string>

#include "singscope/symbolic/detail/flint_numbers.hpp"
#include "singscope/symbolic/detail/ring_polynomials.hpp"
#include "singscope/symbolic/limits.hpp"
#include "singscope/symbolic/trig_ring.hpp"

namespace singscope::symbolic {

using detail::from_fmpq;
using detail::from_fmpz;
using detail::to_fmpq;
using GiNaC::ex;

namespace {

/// Collects the symbols of e; false when e is not a polynomial over Q in symbols.
bool collect_symbols(const ex& e, GiNaC::exset& symbols) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    symbols.insert(e);
    return true;
  }
  if (GiNaC::is_a<GiNaC::numeric>(e)) return e.info(GiNaC::info_flags::rational);
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    for (const ex& op : e)
      if (!collect_symbols(op, symbols)) return false;
    return true;
  }
  if (GiNaC::is_a<GiNaC::power>(e))
    return e.op(1).info(GiNaC::info_flags::nonnegint) && collect_symbols(e.op(0), symbols);
  return false;
}

class Rational {
 public:
  Rational() { fmpq_init(v_); }
  ~Rational() { fmpq_clear(v_); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;
  fmpq* get() { return v_; }

 private:
  fmpq_t v_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Element

RingPolynomials::Element::Element(const RingPolynomials& space) : space_(&space) {
  fmpq_mpoly_init(p_, space_->ctx_);
}
RingPolynomials::Element::Element(const Element& o) : space_(o.space_) {
  fmpq_mpoly_init(p_, space_->ctx_);
  fmpq_mpoly_set(p_, o.p_, space_->ctx_);
}
RingPolynomials::Element::Element(Element&& o) noexcept : space_(o.space_) {
  fmpq_mpoly_init(p_, space_->ctx_);
  fmpq_mpoly_swap(p_, o.p_, space_->ctx_);
}
RingPolynomials::Element& RingPolynomials::Element::operator=(const Element& o) {
  fmpq_mpoly_set(p_, o.p_, space_->ctx_);
  return *this;
}
RingPolynomials::Element& RingPolynomials::Element::operator=(Element&& o) noexcept {
  fmpq_mpoly_swap(p_, o.p_, space_->ctx_);
  return *this;
}
RingPolynomials::Element::~Element() { fmpq_mpoly_clear(p_, space_->ctx_); }
bool RingPolynomials::Element::is_zero() const { return fmpq_mpoly_is_zero(p_, space_->ctx_); }
std::size_t RingPolynomials::Element::terms() const {
  return static_cast<std::size_t>(fmpq_mpoly_length(p_, space_->ctx_));
}

// ---------------------------------------------------------------------------------------------
// RingPolynomials

std::unique_ptr<RingPolynomials> RingPolynomials::over(const TrigRing& ring,
                                                       const std::vector<ex>& inputs) {
  std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>> pairs;
  for (const TrigVariable& t : ring.trig_variables()) pairs.emplace_back(t.cos, t.sin);
  return over(inputs, pairs);
}

std::unique_ptr<RingPolynomials> RingPolynomials::over(
    const std::vector<ex>& inputs,
    const std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>>& pairs) {
  GiNaC::exset found;
  for (const ex& e : inputs)
    if (!collect_symbols(e, found)) return nullptr;
  // A sine brings its cosine: the reduction s^2 -> 1 - c^2 introduces it.
  for (const auto& [c, s] : pairs)
    if (found.count(s)) found.insert(c);
  std::vector<GiNaC::symbol> symbols;
  for (const ex& s : found) symbols.push_back(GiNaC::ex_to<GiNaC::symbol>(s));
  auto position = [&](const GiNaC::symbol& s) {
    for (std::size_t i = 0; i < symbols.size(); ++i)
      if (symbols[i].is_equal(s)) return static_cast<slong>(i);
    return slong{-1};
  };
  std::vector<std::pair<slong, slong>> indices;
  for (const auto& [c, s] : pairs)
    if (const slong i = position(s); i >= 0) indices.emplace_back(position(c), i);
  return std::make_unique<RingPolynomials>(std::move(symbols), std::move(indices));
}

RingPolynomials::RingPolynomials(std::vector<GiNaC::symbol> symbols,
                                 std::vector<std::pair<slong, slong>> pairs)
    : symbols_(std::move(symbols)), pairs_(std::move(pairs)) {
  // FLINT contexts need at least one variable, even for constants.
  fmpq_mpoly_ctx_init(ctx_, static_cast<slong>(std::max<std::size_t>(1, symbols_.size())), ORD_LEX);
  for (std::size_t i = 0; i < symbols_.size(); ++i)
    index_.emplace(symbols_[i], static_cast<slong>(i));
}

RingPolynomials::~RingPolynomials() { fmpq_mpoly_ctx_clear(ctx_); }

RingPolynomials::Element RingPolynomials::from_ex(const ex& e) const {
  Element out(*this);
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    fmpq_mpoly_gen(out.get(), index_.at(e), ctx_);
    return out;
  }
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    Rational c;
    to_fmpq(c.get(), GiNaC::ex_to<GiNaC::numeric>(e));
    fmpq_mpoly_set_fmpq(out.get(), c.get(), ctx_);
    return out;
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    // Monomial terms are pushed and combined in one pass (adding them one by one is quadratic).
    Element sums(*this);
    std::vector<ulong> exps(std::max<std::size_t>(1, symbols_.size()));
    Rational c;
    for (const ex& term : e) {
      std::fill(exps.begin(), exps.end(), 0);
      GiNaC::numeric coefficient = 1;
      bool monomial = true;
      const auto take = [&](const ex& f) {
        if (GiNaC::is_a<GiNaC::numeric>(f))
          coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
        else if (GiNaC::is_a<GiNaC::symbol>(f))
          exps[static_cast<std::size_t>(index_.at(f))] += 1;
        else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::symbol>(f.op(0)))
          exps[static_cast<std::size_t>(index_.at(f.op(0)))] +=
              GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_long();
        else
          monomial = false;
      };
      if (GiNaC::is_a<GiNaC::mul>(term))
        for (const ex& f : term) take(f);
      else
        take(term);
      if (monomial) {
        to_fmpq(c.get(), coefficient);
        fmpq_mpoly_push_term_fmpq_ui(out.get(), c.get(), exps.data(), ctx_);
      } else {
        const Element t = from_ex(term);
        fmpq_mpoly_add(sums.get(), sums.get(), t.get(), ctx_);
      }
    }
    fmpq_mpoly_sort_terms(out.get(), ctx_);
    fmpq_mpoly_combine_like_terms(out.get(), ctx_);
    reduce(out);
    fmpq_mpoly_add(out.get(), out.get(), sums.get(), ctx_);
    check_size(out, "a normal form");
    return out;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    fmpq_mpoly_one(out.get(), ctx_);
    for (const ex& f : e) out = product(out, from_ex(f));
    return out;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    // Square and multiply, reducing after every product.
    Element base = from_ex(e.op(0));
    unsigned long k = static_cast<unsigned long>(GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_long());
    fmpq_mpoly_one(out.get(), ctx_);
    while (k) {
      if (k & 1) out = product(out, base);
      k >>= 1;
      if (k) base = product(base, base);
    }
    return out;
  }
  throw std::logic_error("RingPolynomials::from_ex: not a polynomial (checked by over())");
}

ex RingPolynomials::to_ex(const Element& p) const {
  const slong n = fmpq_mpoly_length(p.get(), ctx_);
  GiNaC::exvector terms;
  terms.reserve(static_cast<std::size_t>(n));
  std::vector<ulong> exps(std::max<std::size_t>(1, symbols_.size()));
  Rational c;
  for (slong i = 0; i < n; ++i) {
    fmpq_mpoly_get_term_coeff_fmpq(c.get(), p.get(), i, ctx_);
    fmpq_mpoly_get_term_exp_ui(exps.data(), p.get(), i, ctx_);
    GiNaC::exvector factors{from_fmpq(c.get())};
    for (std::size_t v = 0; v < symbols_.size(); ++v)
      if (exps[v] == 1)
        factors.push_back(symbols_[v]);
      else if (exps[v] > 1)
        factors.push_back(GiNaC::pow(symbols_[v], static_cast<long>(exps[v])));
    terms.push_back(GiNaC::mul(factors));
  }
  return GiNaC::add(terms);
}

RingPolynomials::Element RingPolynomials::product(const Element& a, const Element& b) const {
  Element out(*this);
  fmpq_mpoly_mul(out.get(), a.get(), b.get(), ctx_);
  reduce(out);
  check_size(out, "a product");
  return out;
}

RingPolynomials::Element RingPolynomials::generator(slong v) const {
  Element out(*this);
  fmpq_mpoly_gen(out.get(), v, ctx_);
  return out;
}

RingPolynomials::Element RingPolynomials::substitute(const Element& p, slong x,
                                                     const Element& value) const {
  // p = sum_k P_k x^k -> sum_k P_k value^k, with the powers of value reduced as they are built.
  std::vector<slong> degrees(variables());
  fmpq_mpoly_degrees_si(degrees.data(), p.get(), ctx_);
  const slong deg = degrees[static_cast<std::size_t>(x)];
  if (deg <= 0) return p;
  Element out(*this), coefficient(*this), step(*this), power(*this);
  fmpq_mpoly_one(power.get(), ctx_);
  for (slong k = 0; k <= deg; ++k) {
    if (k > 0) power = product(power, value);
    const ulong ku = static_cast<ulong>(k);
    fmpq_mpoly_get_coeff_vars_ui(coefficient.get(), p.get(), &x, &ku, 1, ctx_);
    fmpq_mpoly_mul(step.get(), coefficient.get(), power.get(), ctx_);
    fmpq_mpoly_add(out.get(), out.get(), step.get(), ctx_);
  }
  reduce(out);
  check_size(out, "a substitution");
  return out;
}

void RingPolynomials::add_product(Element& out, const Element& a, const Element& b,
                                  int sign) const {
  const Element t = product(a, b);
  if (sign >= 0)
    fmpq_mpoly_add(out.get(), out.get(), t.get(), ctx_);
  else
    fmpq_mpoly_sub(out.get(), out.get(), t.get(), ctx_);
  check_size(out, "a sum of products");
}

void RingPolynomials::reduce(Element& p) const {
  if (pairs_.empty() || p.is_zero()) return;
  std::vector<slong> degrees(std::max<std::size_t>(1, symbols_.size()));
  fmpq_mpoly_degrees_si(degrees.data(), p.get(), ctx_);
  Element top(*this), step(*this);
  std::vector<ulong> exps(degrees.size(), 0);
  for (const auto& [c, s] : pairs_) {
    // p = ... + B s^d with d >= 2: B s^d -> B s^(d-2) (1 - c^2), until deg_s p <= 1.
    for (slong d = degrees[static_cast<std::size_t>(s)]; d >= 2; --d) {
      const ulong du = static_cast<ulong>(d);
      fmpq_mpoly_get_coeff_vars_ui(top.get(), p.get(), &s, &du, 1, ctx_);
      if (top.is_zero()) continue;
      Element m(*this);  // s^(d-2) - s^(d-2) c^2 - s^d
      std::fill(exps.begin(), exps.end(), 0);
      exps[static_cast<std::size_t>(s)] = du - 2;
      fmpq_mpoly_push_term_si_ui(m.get(), 1, exps.data(), ctx_);
      exps[static_cast<std::size_t>(c)] = 2;
      fmpq_mpoly_push_term_si_ui(m.get(), -1, exps.data(), ctx_);
      exps[static_cast<std::size_t>(c)] = 0;
      exps[static_cast<std::size_t>(s)] = du;
      fmpq_mpoly_push_term_si_ui(m.get(), -1, exps.data(), ctx_);
      fmpq_mpoly_sort_terms(m.get(), ctx_);
      fmpq_mpoly_combine_like_terms(m.get(), ctx_);
      fmpq_mpoly_mul(step.get(), top.get(), m.get(), ctx_);
      fmpq_mpoly_add(p.get(), p.get(), step.get(), ctx_);
    }
  }
}

void RingPolynomials::check_size(const Element& p, std::string_view what) const {
  check_term_count(p.terms(), what);
}

bool polynomial_over_q(const ex& e) {
  GiNaC::exset symbols;
  return collect_symbols(e, symbols);
}

std::optional<ex> flint_normal_form(const TrigRing& ring, const ex& e) {
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e)) return e;
  const auto space = RingPolynomials::over(ring, {e});
  if (!space) return std::nullopt;
  return space->to_ex(space->from_ex(e));
}

ex reduce_sine_squares(const ex& expanded, const GiNaC::symbol& cos, const GiNaC::symbol& sin) {
  const int deg = expanded.degree(sin);
  if (deg < 2) return expanded;
  ex reduced = 0;
  const ex one_minus_c2 = 1 - GiNaC::pow(cos, 2);
  for (int k = expanded.ldegree(sin); k <= deg; ++k) {
    const ex coeff = expanded.coeff(sin, k);
    if (coeff.is_zero()) continue;
    reduced += coeff * GiNaC::pow(sin, k % 2) * GiNaC::pow(one_minus_c2, k / 2);
  }
  return reduced.expand();
}

ex circle_normal_form(const ex& e,
                      const std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>>& pairs) {
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e)) return e;
  if (const auto space = RingPolynomials::over({e}, pairs)) return space->to_ex(space->from_ex(e));
  ex out = e.expand();
  for (const auto& [c, s] : pairs) out = reduce_sine_squares(out, c, s);
  return out;
}

}  // namespace singscope::symbolic
