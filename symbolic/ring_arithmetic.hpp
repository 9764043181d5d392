// Exact arithmetic in the trig ring on FLINT polynomials over Q (fmpq_mpoly), with
// s^2 -> 1 - c^2 applied after every product: the engine behind TrigRing::normal_form and the
// Laplace expansion of determinant(). GiNaC's expand() and its term-by-term reduction took
// minutes on the 6x6 minors of a random rational 6R (BENCHMARKS.md); FLINT's packed-monomial
// products do the same work in milliseconds. Only expressions that are polynomials over Q in
// symbols qualify (no sqrt(3), no Pi, no 1/L): for the rest, callers keep the GiNaC path.
#pragma once

#include <ginac/ginac.h>

#include <flint/fmpq_mpoly.h>

#include <map>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

namespace singscope::symbolic {

class TrigRing;

/// A polynomial ring Q[x_1 ... x_k] over the symbols of some expressions, knowing which of them
/// form (cos, sin) pairs of a TrigRing.
class RingPolynomials {
 public:
  /// An element of the ring (RAII over fmpq_mpoly_t), always in normal form.
  class Element {
   public:
    explicit Element(const RingPolynomials& space);
    Element(const Element& o);
    Element(Element&& o) noexcept;
    Element& operator=(const Element& o);
    Element& operator=(Element&& o) noexcept;
    ~Element();
    bool is_zero() const;
    std::size_t terms() const;
    fmpq_mpoly_struct* get() { return p_; }
    const fmpq_mpoly_struct* get() const { return p_; }

   private:
    const RingPolynomials* space_;
    fmpq_mpoly_t p_;
  };

  /// The ring over every symbol occurring in `inputs`; nullopt when some input is not a
  /// polynomial over Q in symbols (the caller falls back to GiNaC).
  static std::unique_ptr<RingPolynomials> over(const TrigRing& ring, const std::vector<GiNaC::ex>& inputs);

  RingPolynomials(std::vector<GiNaC::symbol> symbols, std::vector<std::pair<slong, slong>> pairs);
  RingPolynomials(const RingPolynomials&) = delete;  // elements point to the context
  RingPolynomials& operator=(const RingPolynomials&) = delete;
  ~RingPolynomials();

  /// e (any unexpanded sum/product/power of the ring's symbols) as a normal-form element.
  Element from_ex(const GiNaC::ex& e) const;
  /// The element as an expanded GiNaC sum.
  GiNaC::ex to_ex(const Element& p) const;

  Element product(const Element& a, const Element& b) const;  ///< reduced
  /// out += sign * a * b, reduced (the Laplace step).
  void add_product(Element& out, const Element& a, const Element& b, int sign) const;

  const fmpq_mpoly_ctx_struct* ctx() const { return ctx_; }

 private:
  void reduce(Element& p) const;
  void check_size(const Element& p, std::string_view what) const;

  std::vector<GiNaC::symbol> symbols_;
  std::vector<std::pair<slong, slong>> pairs_;  ///< (cos, sin) variable indices
  std::map<GiNaC::ex, slong, GiNaC::ex_is_less> index_;  ///< symbol -> variable
  fmpq_mpoly_ctx_t ctx_;
};

/// True if e is a polynomial over Q in symbols (what RingPolynomials and the ideal engine take).
bool polynomial_over_q(const GiNaC::ex& e);

/// The normal form of e computed with RingPolynomials, or nullopt when e does not qualify.
std::optional<GiNaC::ex> flint_normal_form(const TrigRing& ring, const GiNaC::ex& e);

/// s^2 -> 1 - c^2 for one pair on an expanded GiNaC expression, term by term: the path for
/// expressions that are not polynomials over Q (sqrt(3), 1/L).
GiNaC::ex reduce_sine_squares(const GiNaC::ex& expanded, const GiNaC::symbol& cos, const GiNaC::symbol& sin);

/// The ring's normal form (TrigRing::normal_form) for pairs given as symbols: the genericity
/// systems add pairs of their own (constant angles kept as parameters). FLINT when e is a
/// polynomial over Q in symbols, else GiNaC with reduce_sine_squares.
GiNaC::ex circle_normal_form(const GiNaC::ex& e, const std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>>& pairs);

}  // namespace singscope::symbolic
