#include "singscope/symbolic/detail/flint_numbers.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace singscope::symbolic::detail {

namespace {

/// Numbers below this magnitude go through a machine word instead of decimal text.
const GiNaC::numeric small_limit(std::numeric_limits<long>::max() / 2);

std::string to_text(const GiNaC::numeric& n) {
  std::ostringstream text;
  text << n;
  return text.str();
}

void set_from_text(fmpz_t out, const GiNaC::numeric& integer) {
  fmpz_set_str(out, to_text(integer).c_str(), 10);
}

}  // namespace

void to_fmpz(fmpz_t out, const GiNaC::numeric& n) {
  if (!n.is_integer()) throw std::invalid_argument("to_fmpz: " + to_text(n) + " is not an integer");
  if (GiNaC::abs(n) < small_limit)
    fmpz_set_si(out, n.to_long());
  else
    set_from_text(out, n);
}

void to_fmpq(fmpq_t out, const GiNaC::numeric& n) {
  if (!n.is_rational()) throw std::invalid_argument("to_fmpq: " + to_text(n) + " is not rational");
  const GiNaC::numeric p = n.numer(), q = n.denom();
  if (GiNaC::abs(p) < small_limit && q < small_limit) {
    fmpq_set_si(out, p.to_long(), static_cast<ulong>(q.to_long()));
    return;
  }
  set_from_text(fmpq_numref(out), p);
  set_from_text(fmpq_denref(out), q);
}

GiNaC::numeric from_fmpz(const fmpz_t v) {
  if (fmpz_fits_si(v)) return GiNaC::numeric(fmpz_get_si(v));
  char* s = fmpz_get_str(nullptr, 10, v);
  GiNaC::numeric n(s);
  flint_free(s);
  return n;
}

GiNaC::numeric from_fmpq(const fmpq_t v) {
  if (fmpz_is_one(fmpq_denref(v))) return from_fmpz(fmpq_numref(v));
  return from_fmpz(fmpq_numref(v)) / from_fmpz(fmpq_denref(v));
}

}  // namespace singscope::symbolic::detail
