// The trig ring's polynomials over Q as FLINT fmpq_mpoly values (RAII), with s^2 -> 1 - c^2
// after every product: the engine of ring_arithmetic.hpp and determinant()'s Laplace expansion.
// Internal to symbolic/ (FLINT types in its interface; not installed).
#pragma once

#include <flint/fmpq_mpoly.h>
#include <ginac/ginac.h>

#include <map>
#include <memory>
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
  static std::unique_ptr<RingPolynomials> over(const TrigRing& ring,
                                               const std::vector<GiNaC::ex>& inputs);
  /// The same with the (cos, sin) pairs given as symbols, so that pairs which are not the
  /// TrigRing's (compound angles) are reduced too; a pair counts when its sine occurs in `inputs`.
  static std::unique_ptr<RingPolynomials> over(
      const std::vector<GiNaC::ex>& inputs,
      const std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>>& pairs);

  RingPolynomials(std::vector<GiNaC::symbol> symbols, std::vector<std::pair<slong, slong>> pairs);
  RingPolynomials(const RingPolynomials&) = delete;  // elements point to the context
  RingPolynomials& operator=(const RingPolynomials&) = delete;
  ~RingPolynomials();

  /// e (any unexpanded sum/product/power of the ring's symbols) as a normal-form element.
  Element from_ex(const GiNaC::ex& e) const;
  /// The element as an expanded GiNaC sum.
  GiNaC::ex to_ex(const Element& p) const;

  Element product(const Element& a, const Element& b) const;  ///< reduced
  /// The variable of index v as an element.
  Element generator(slong v) const;
  /// p with the variable x replaced by `value`, reduced.
  Element substitute(const Element& p, slong x, const Element& value) const;
  /// out += sign * a * b, reduced (the Laplace step).
  void add_product(Element& out, const Element& a, const Element& b, int sign) const;

  const fmpq_mpoly_ctx_struct* ctx() const { return ctx_; }
  /// (cos, sin) variable indices of the pairs whose sine occurs.
  const std::vector<std::pair<slong, slong>>& pairs() const { return pairs_; }
  std::size_t variables() const { return symbols_.size(); }
  /// Index of the variable `s` (one of the ring's symbols).
  slong variable(const GiNaC::symbol& s) const { return index_.at(s); }

 private:
  void reduce(Element& p) const;
  void check_size(const Element& p, std::string_view what) const;

  std::vector<GiNaC::symbol> symbols_;
  std::vector<std::pair<slong, slong>> pairs_;           ///< (cos, sin) variable indices
  std::map<GiNaC::ex, slong, GiNaC::ex_is_less> index_;  ///< symbol -> variable
  fmpq_mpoly_ctx_t ctx_;
};

}  // namespace singscope::symbolic
