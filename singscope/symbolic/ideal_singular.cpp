// The only translation unit that sees libSingular (ideal.hpp explains why): converts GiNaC
// polynomials to Singular polynomials exactly, runs kStd under a mutex and an optional deadline,
// and converts the basis back; and runs primdec.lib's minAssGTZ (minimal_primes.hpp) through the
// interpreter under a count of its protocol.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "singscope/manipulators/decimal_text.hpp"
#include "singscope/symbolic/ideal.hpp"
#include "singscope/symbolic/minimal_primes.hpp"
#include "singscope/vocabulary/errors.hpp"

// Singular's headers define many short macros: include them last, and nowhere else. Their order
// matters, so the formatter must not sort them.
// clang-format off
#include <Singular/libsingular.h>
#include <kernel/GBEngine/kstd1.h>
#include <kernel/GBEngine/kstdfac.h>
#include <kernel/combinatorics/stairc.h>
#include <Singular/feOpt.h>  // after libsingular.h, which defines the macros it uses
#include <Singular/ipshell.h>
#include <Singular/lists.h>
#include <Singular/cntrlc.h>  // siRandomStart
#include <factory/factory.h>
#include <misc/sirandom.h>
// clang-format on

#ifndef SINGSCOPE_SINGULAR_LIBRARY
#error "SINGSCOPE_SINGULAR_LIBRARY (path of libsingular-Singular.so) must be defined by CMake"
#endif

namespace singscope::symbolic {
namespace {

/// One term of a polynomial: exponent per variable and an integer coefficient in decimal.
struct Term {
  std::vector<int> exponents;
  std::string coefficient;
};

/// Expanded `e` times the lcm of its coefficients' denominators, as integer terms over `index`.
std::vector<Term> to_terms(const GiNaC::ex& e,
                           const std::map<GiNaC::ex, int, GiNaC::ex_is_less>& index) {
  const GiNaC::ex expanded = e.expand();
  std::vector<GiNaC::ex> summands;
  if (GiNaC::is_a<GiNaC::add>(expanded)) {
    for (const auto& op : expanded) summands.push_back(op);
  } else if (!expanded.is_zero()) {
    summands.push_back(expanded);
  }
  std::vector<std::pair<std::vector<int>, GiNaC::numeric>> raw;
  GiNaC::numeric denominator_lcm = 1;
  for (const auto& summand : summands) {
    std::vector<int> exponents(index.size(), 0);
    GiNaC::numeric coefficient = 1;
    auto absorb = [&](const GiNaC::ex& factor) {
      if (GiNaC::is_a<GiNaC::numeric>(factor)) {
        const auto& n = GiNaC::ex_to<GiNaC::numeric>(factor);
        if (!n.is_rational()) {
          throw std::invalid_argument("ideal: coefficient " +
                                      manipulators::to_expression_string(factor) + " of " +
                                      manipulators::to_expression_string(e) +
                                      " is not rational; expected a polynomial over Q");
        }
        coefficient *= n;
        return;
      }
      GiNaC::ex base = factor;
      int power = 1;
      if (GiNaC::is_a<GiNaC::power>(factor)) {
        base = factor.op(0);
        const GiNaC::ex exponent = factor.op(1);
        if (!exponent.info(GiNaC::info_flags::posint)) {
          throw std::invalid_argument("ideal: " + manipulators::to_expression_string(factor) +
                                      " in " + manipulators::to_expression_string(e) +
                                      " is not a monomial with a positive integer exponent");
        }
        power = GiNaC::ex_to<GiNaC::numeric>(exponent).to_int();
      }
      const auto found = index.find(base);
      if (found == index.end()) {
        throw std::invalid_argument("ideal: " + manipulators::to_expression_string(base) + " in " +
                                    manipulators::to_expression_string(e) +
                                    " is not one of the ring variables");
      }
      exponents[static_cast<std::size_t>(found->second)] += power;
    };
    if (GiNaC::is_a<GiNaC::mul>(summand)) {
      for (const auto& factor : summand) absorb(factor);
    } else {
      absorb(summand);
    }
    denominator_lcm = GiNaC::lcm(denominator_lcm, coefficient.denom());
    raw.emplace_back(std::move(exponents), coefficient);
  }
  std::vector<Term> terms;
  terms.reserve(raw.size());
  for (auto& [exponents, coefficient] : raw) {
    terms.push_back(Term{std::move(exponents),
                         manipulators::to_expression_string(coefficient * denominator_lcm)});
  }
  return terms;
}

/// The nonzero generators as integer terms over `variables` (each listed once).
std::vector<std::vector<Term>> integer_terms(const std::vector<GiNaC::ex>& generators,
                                             const std::vector<GiNaC::symbol>& variables) {
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> index;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    if (!index.emplace(variables[i], static_cast<int>(i)).second) {
      throw std::invalid_argument("ideal: variable " +
                                  manipulators::to_expression_string(variables[i]) +
                                  " is listed twice");
    }
  }
  std::vector<std::vector<Term>> polynomials;
  for (const auto& g : generators) {
    auto terms = to_terms(g, index);
    if (!terms.empty()) polynomials.push_back(std::move(terms));
  }
  return polynomials;
}

/// libSingular's process state: initialised once, used under `mutex` only.
std::mutex singular_mutex;
bool singular_ready = false;

/// The innermost GroebnerWorkLimit of this thread, counted by the GMP allocator below.
thread_local GroebnerWorkLimit* current_limit = nullptr;
/// Set while kStd runs under a limit: where it is told to stop (degree bound -1, as the
/// Watchdog does) once the limit is passed.
thread_local bool stop_requested = false;
/// Set while an interpreted procedure runs: a stop then also raises Singular's error flag, which
/// makes the interpreter leave the procedure after the current kernel call.
thread_local bool interpreting = false;

void* (*gmp_allocate)(size_t) = nullptr;
void* (*gmp_reallocate)(void*, size_t, size_t) = nullptr;
void (*gmp_free)(void*, size_t) = nullptr;

void count_bytes(size_t bytes) {
  GroebnerWorkLimit* limit = current_limit;
  if (limit == nullptr) return;
  limit->count(bytes);
  if (limit->exhausted() && !stop_requested) {
    stop_requested = true;
    Kstd1_deg = -1;
    if (interpreting) errorreported = 1;
  }
}
void* counting_allocate(size_t bytes) {
  count_bytes(bytes);
  return gmp_allocate(bytes);
}
void* counting_reallocate(void* p, size_t old_bytes, size_t new_bytes) {
  if (new_bytes > old_bytes) count_bytes(new_bytes - old_bytes);
  return gmp_reallocate(p, old_bytes, new_bytes);
}

void ensure_singular() {
  if (singular_ready) return;
  std::string path = SINGSCOPE_SINGULAR_LIBRARY;
  // Only kernel functions (kStd) are called, never the interpreter: skip parsing standard.lib,
  // which was nearly all of siInit's cost (about 11 M instructions, 4 % of a PUMA 560 analysis).
  feSetOptValue(FE_OPT_NO_STDLIB, 1);
  siInit(path.data());
  // siInit seeds Singular's and factory's random generators from the clock; minAssGTZ and the
  // factorising algorithms may draw from them, so fix the seed: the same input, the same work.
  siSeed = 1;
  siRandomStart = 1;
  factoryseed(1);
  // GMP's own allocator, wrapped so that GroebnerWorkLimit can count (blocks allocated before
  // this point are freed by the same free function).
  mp_get_memory_functions(&gmp_allocate, &gmp_reallocate, &gmp_free);
  mp_set_memory_functions(counting_allocate, counting_reallocate, gmp_free);
  singular_ready = true;
}

/// A ring Q[x1..xN] with the order asked for; deleted on scope exit, leaving currRing null.
class ScopedRing {
 public:
  ScopedRing(std::size_t variables, MonomialOrder order, std::size_t eliminated) {
    const int n = static_cast<int>(variables);
    std::vector<std::string> names;
    std::vector<char*> name_pointers;
    for (int i = 0; i < n; ++i) {
      std::string name = std::to_string(i + 1);
      name.insert(name.begin(), 'x');
      names.push_back(std::move(name));
    }
    for (auto& name : names) name_pointers.push_back(name.data());
    const int blocks = order == MonomialOrder::elimination ? 4 : 3;  // incl. C and terminator
    auto* ord =
        static_cast<rRingOrder_t*>(omAlloc0(static_cast<size_t>(blocks) * sizeof(rRingOrder_t)));
    auto* block0 = static_cast<int*>(omAlloc0(static_cast<size_t>(blocks) * sizeof(int)));
    auto* block1 = static_cast<int*>(omAlloc0(static_cast<size_t>(blocks) * sizeof(int)));
    if (order == MonomialOrder::elimination) {
      const int k = static_cast<int>(eliminated);
      ord[0] = ringorder_dp;
      block0[0] = 1;
      block1[0] = k;
      ord[1] = ringorder_dp;
      block0[1] = k + 1;
      block1[1] = n;
      ord[2] = ringorder_C;
    } else {
      ord[0] = order == MonomialOrder::lex ? ringorder_lp : ringorder_dp;
      block0[0] = 1;
      block1[0] = n;
      ord[1] = ringorder_C;
    }
    // rDelete releases one reference to the coefficient domain: take one for this ring.
    ring_ = rDefault(nInitChar(n_Q, nullptr), n, name_pointers.data(), blocks, ord, block0, block1);
    if (ring_ == nullptr) throw std::runtime_error("ideal: libSingular could not create the ring");
    rChangeCurrRing(ring_);
  }
  ~ScopedRing() {
    rChangeCurrRing(nullptr);
    rDelete(ring_);
  }
  ScopedRing(const ScopedRing&) = delete;
  ScopedRing& operator=(const ScopedRing&) = delete;
  ring get() const { return ring_; }

 private:
  ring ring_ = nullptr;
};

poly to_singular(const std::vector<Term>& terms, ring r) {
  poly result = nullptr;
  mpz_t value;
  mpz_init(value);
  for (const auto& term : terms) {
    poly monomial = p_Init(r);
    for (std::size_t i = 0; i < term.exponents.size(); ++i) {
      if (term.exponents[i] != 0) p_SetExp(monomial, static_cast<int>(i + 1), term.exponents[i], r);
    }
    p_Setm(monomial, r);
    mpz_set_str(value, term.coefficient.c_str(), 10);
    p_SetCoeff(monomial, n_InitMPZ(value, r->cf), r);
    result = p_Add_q(result, monomial, r);
  }
  mpz_clear(value);
  return result;
}

GiNaC::numeric to_numeric(number n, coeffs cf) {
  mpz_t value;
  mpz_init(value);
  number numerator = n_GetNumerator(n, cf);
  number denominator = n_GetDenom(n, cf);
  void (*free_function)(void*, size_t);
  mp_get_memory_functions(nullptr, nullptr, &free_function);
  auto decimal = [&](number part) {  // GMP allocates the digits; they go back through GMP
    n_MPZ(value, part, cf);
    char* digits = mpz_get_str(nullptr, 10, value);
    std::string out = digits;
    free_function(digits, std::char_traits<char>::length(digits) + 1);
    return out;
  };
  const std::string text = decimal(numerator) + "/" + decimal(denominator);
  n_Delete(&numerator, cf);
  n_Delete(&denominator, cf);
  mpz_clear(value);
  return GiNaC::numeric(text.c_str());
}

/// Back to GiNaC, scaled to coprime integer coefficients with a positive leading coefficient
/// (Singular keeps terms sorted by the ring's order, leading term first).
GiNaC::ex to_ginac(poly p, ring r, const std::vector<GiNaC::symbol>& variables) {
  std::vector<std::pair<GiNaC::numeric, GiNaC::ex>> terms;
  for (poly t = p; t != nullptr; t = pNext(t)) {
    GiNaC::ex monomial = 1;
    for (std::size_t i = 0; i < variables.size(); ++i) {
      const long e = p_GetExp(t, static_cast<int>(i + 1), r);
      if (e != 0) monomial *= GiNaC::pow(variables[i], static_cast<int>(e));
    }
    terms.emplace_back(to_numeric(pGetCoeff(t), r->cf), monomial);
  }
  if (terms.empty()) return 0;
  GiNaC::numeric numerator_gcd = 0;
  GiNaC::numeric denominator_lcm = 1;
  for (const auto& term : terms) {
    numerator_gcd = GiNaC::gcd(numerator_gcd, term.first.numer());
    denominator_lcm = GiNaC::lcm(denominator_lcm, term.first.denom());
  }
  GiNaC::numeric scale = denominator_lcm / numerator_gcd;
  if (terms.front().first.is_negative()) scale = -scale;
  GiNaC::ex result = 0;
  for (const auto& term : terms) result += (term.first * scale) * term.second;
  return result;
}

/// Whether some term of p has a positive exponent in one of the first k ring variables.
bool has_eliminated(poly p, std::size_t k, ring r) {
  for (poly t = p; t != nullptr; t = pNext(t))
    for (std::size_t i = 1; i <= k; ++i)
      if (p_GetExp(t, static_cast<int>(i), r) != 0) return true;
  return false;
}

/// Stops Singular's Buchberger loop when the deadline passes, until destroyed. The loop in bba()
/// honours a degree bound (option degBound, variable Kstd1_deg) by dropping every pending
/// S-pair above it and leaving the loop; the watchdog lowers the bound from "never reached" to -1.
/// (Singular's interrupt flag siCntrlc is not usable here: in 4.3.1 bba() reads L[-1] after it.)
class Watchdog {
 public:
  /// `interpreted`: an interpreted procedure runs; it is also stopped by Singular's error flag.
  explicit Watchdog(Deadline deadline, bool interpreted = false) : saved_bound_(Kstd1_deg) {
    if (!deadline) return;
    si_opt_1 |= Sy_bit(OPT_DEGBOUND);
    Kstd1_deg = never_reached;
    thread_ = std::thread([this, interpreted, when = *deadline] {
      std::unique_lock lock(mutex_);
      if (!cv_.wait_until(lock, when, [this] { return done_; })) {
        fired_.store(true);
        std::atomic_ref<int>(Kstd1_deg).store(-1);
        if (interpreted) std::atomic_ref<short>(errorreported).store(1);
      }
    });
  }
  ~Watchdog() {
    if (thread_.joinable()) {
      {
        std::lock_guard lock(mutex_);
        done_ = true;
      }
      cv_.notify_one();
      thread_.join();
    }
    Kstd1_deg = saved_bound_;
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  bool fired() const { return fired_.load(); }

 private:
  static constexpr int never_reached = 1 << 28;
  int saved_bound_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::atomic<bool> fired_{false};
};

[[noreturn]] void throw_work_limit() {
  throw WorkLimitError(
      "work limit reached during a Groebner basis computation: its big-integer coefficients "
      "needed more than " +
      std::to_string(current_limit->limit() / 1000000) +
      " MB of allocations in all (a count of work, the same on every machine)");
}

/// What compute_pieces returns besides the basis.
struct Wanted {
  bool dimension = false;    ///< the Krull dimension of each piece
  bool factorising = false;  ///< kStdfac: one reduced basis per piece, unit pieces left out
  /// Only the basis elements free of the first `eliminated` variables (the elimination ideal's
  /// generators): the others are never converted to GiNaC.
  bool free_of_eliminated = false;
};

/// The reduced basis in the ring's order, as GiNaC expressions, plus what else is `wanted`.
std::vector<IdealSummary> compute_pieces(const std::vector<GiNaC::ex>& generators,
                                         const std::vector<GiNaC::symbol>& variables,
                                         MonomialOrder order, std::size_t eliminated,
                                         Deadline deadline, Wanted wanted) {
  const bool want_dimension = wanted.dimension, factorising = wanted.factorising;
  if (variables.empty()) throw std::invalid_argument("ideal: the ring needs at least one variable");
  if (order == MonomialOrder::elimination && (eliminated == 0 || eliminated >= variables.size())) {
    throw std::invalid_argument(
        "ideal: an elimination order needs 0 < eliminated < number of variables");
  }
  const std::vector<std::vector<Term>> polynomials = integer_terms(generators, variables);
  if (deadline && std::chrono::steady_clock::now() >= *deadline) {
    throw LimitError("time limit reached before a Groebner basis computation");
  }

  if (current_limit != nullptr && current_limit->exhausted()) throw_work_limit();
  std::lock_guard lock(singular_mutex);
  ensure_singular();
  if (polynomials.empty()) {
    IdealSummary summary;
    summary.dimension = static_cast<int>(variables.size());
    return {summary};
  }
  ScopedRing scoped(variables.size(), order, eliminated);
  const ring r = scoped.get();
  ideal input = idInit(static_cast<int>(polynomials.size()), 1);
  for (std::size_t i = 0; i < polynomials.size(); ++i) input->m[i] = to_singular(polynomials[i], r);

  unsigned saved_1 = 0, saved_2 = 0;
  SI_SAVE_OPT(saved_1, saved_2);
  si_opt_1 |= Sy_bit(OPT_REDSB) | Sy_bit(OPT_REDTAIL);
  errorreported = 0;
  std::vector<ideal> bases;
  bool interrupted = false;
  const bool limited = current_limit != nullptr;
  const int saved_bound = Kstd1_deg;
  if (limited) {
    si_opt_1 |= Sy_bit(OPT_DEGBOUND);
    Kstd1_deg = 1 << 28;  // never reached by a degree; count_bytes lowers it to -1
    stop_requested = false;
  }
  {
    Watchdog watchdog(deadline);
    if (factorising) {
      ideal_list list = kStdfac(input, nullptr, testHomog, nullptr, nullptr);
      while (list != nullptr) {
        bases.push_back(list->d);
        ideal_list next = list->next;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wold-style-cast"
        omFreeSize(list, sizeof(*list));  // the node kStdfac allocated (Singular's macro casts)
#pragma GCC diagnostic pop
        list = next;
      }
    } else {
      bases.push_back(kStd(input, nullptr, testHomog, nullptr));
    }
    interrupted = watchdog.fired();
  }
  const bool out_of_work = limited && stop_requested;
  if (limited) {
    Kstd1_deg = saved_bound;
    stop_requested = false;
  }
  SI_RESTORE_OPT(saved_1, saved_2);
  id_Delete(&input, r);
  const bool failed = errorreported != 0;
  errorreported = 0;
  const bool missing = std::any_of(bases.begin(), bases.end(), [](ideal b) { return !b; }) ||
                       (!factorising && bases.empty());
  if (interrupted || out_of_work || failed || missing) {
    for (ideal& b : bases)
      if (b != nullptr) id_Delete(&b, r);
    if (interrupted) throw LimitError("time limit reached during a Groebner basis computation");
    if (out_of_work) throw_work_limit();
    throw std::runtime_error("ideal: libSingular reported an error during kStd");
  }
  std::vector<IdealSummary> pieces;
  for (ideal& basis : bases) {
    idSkipZeroes(basis);
    IdealSummary summary;
    bool unit = false;
    for (int i = 0; i < IDELEMS(basis); ++i) {
      poly p = basis->m[i];
      if (p != nullptr && p_IsConstant(p, r)) unit = true;
    }
    if (unit) {
      summary.basis = {GiNaC::ex(1)};
      summary.dimension = -1;
    } else {
      for (int i = 0; i < IDELEMS(basis); ++i) {
        if (basis->m[i] == nullptr) continue;
        if (wanted.free_of_eliminated && has_eliminated(basis->m[i], eliminated, r)) continue;
        summary.basis.push_back(to_ginac(basis->m[i], r, variables));
      }
      if (want_dimension) summary.dimension = scDimInt(basis, nullptr);
    }
    id_Delete(&basis, r);
    if (!factorising || !unit) pieces.push_back(std::move(summary));
  }
  return pieces;
}

IdealSummary compute(const std::vector<GiNaC::ex>& generators,
                     const std::vector<GiNaC::symbol>& variables, MonomialOrder order,
                     std::size_t eliminated, Deadline deadline, Wanted wanted = {}) {
  return compute_pieces(generators, variables, order, eliminated, deadline, wanted).front();
}

}  // namespace

GroebnerWorkLimit::GroebnerWorkLimit(std::uint64_t coefficient_bytes)
    : limit_(coefficient_bytes), outer_(current_limit) {
  current_limit = this;
}
GroebnerWorkLimit::~GroebnerWorkLimit() { current_limit = outer_; }
void GroebnerWorkLimit::count(std::uint64_t bytes) {
  used_ += bytes;
  if (outer_ != nullptr) outer_->count(bytes);
}

std::vector<GiNaC::ex> groebner_basis(const std::vector<GiNaC::ex>& generators,
                                      const std::vector<GiNaC::symbol>& variables,
                                      MonomialOrder order, std::size_t eliminated,
                                      Deadline deadline) {
  return compute(generators, variables, order, eliminated, deadline).basis;
}

std::vector<GiNaC::ex> eliminate(const std::vector<GiNaC::ex>& generators,
                                 const std::vector<GiNaC::symbol>& eliminate,
                                 const std::vector<GiNaC::symbol>& keep, Deadline deadline) {
  if (keep.empty()) {
    return is_unit_ideal(generators, eliminate, deadline) ? std::vector<GiNaC::ex>{1}
                                                          : std::vector<GiNaC::ex>{};
  }
  if (eliminate.empty())
    return groebner_basis(generators, keep, MonomialOrder::degrevlex, 0, deadline);
  std::vector<GiNaC::symbol> variables = eliminate;
  variables.insert(variables.end(), keep.begin(), keep.end());
  Wanted wanted;
  wanted.free_of_eliminated = true;
  return compute(generators, variables, MonomialOrder::elimination, eliminate.size(), deadline,
                 wanted)
      .basis;
}

std::vector<std::vector<GiNaC::ex>> factorising_bases(const std::vector<GiNaC::ex>& generators,
                                                      const std::vector<GiNaC::symbol>& variables,
                                                      Deadline deadline) {
  std::vector<std::vector<GiNaC::ex>> out;
  Wanted wanted;
  wanted.factorising = true;
  for (IdealSummary& piece :
       compute_pieces(generators, variables, MonomialOrder::degrevlex, 0, deadline, wanted))
    out.push_back(std::move(piece.basis));
  return out;
}

IdealSummary summarize_ideal(const std::vector<GiNaC::ex>& generators,
                             const std::vector<GiNaC::symbol>& variables, Deadline deadline) {
  Wanted wanted;
  wanted.dimension = true;
  return compute(generators, variables, MonomialOrder::degrevlex, 0, deadline, wanted);
}

int dimension(const std::vector<GiNaC::ex>& generators, const std::vector<GiNaC::symbol>& variables,
              Deadline deadline) {
  return summarize_ideal(generators, variables, deadline).dimension;
}

bool is_unit_ideal(const std::vector<GiNaC::ex>& generators,
                   const std::vector<GiNaC::symbol>& variables, Deadline deadline) {
  const auto basis = groebner_basis(generators, variables, MonomialOrder::degrevlex, 0, deadline);
  return basis.size() == 1 && basis.front().is_equal(1);
}

bool in_radical(const GiNaC::ex& f, const std::vector<GiNaC::ex>& generators,
                const std::vector<GiNaC::symbol>& variables, Deadline deadline) {
  const GiNaC::symbol z("rabinowitsch_z");
  std::vector<GiNaC::ex> test = generators;
  test.push_back(1 - z * f);
  std::vector<GiNaC::symbol> with_z = variables;
  with_z.push_back(z);
  return is_unit_ideal(test, with_z, deadline);
}

namespace {

/// primdec.lib and standard.lib (whose create_ring it calls) are read on the first use only.
bool primdec_loaded = false;
/// The interpreter's name for the ring of a minimal_primes call (`basering` inside procedures).
idhdl basering_handle = nullptr;

/// Protocol reports of the running interpreted call, and where they stop it.
thread_local std::uint64_t protocol_steps = 0;
thread_local std::uint64_t protocol_limit = 0;
thread_local bool protocol_stopped = false;
thread_local std::string interpreter_error;

/// Singular's output while a procedure runs: nothing is printed; each call is one report of the
/// protocol (option prot prints one mark per S-polynomial reduction), counted.
void count_protocol(const char*) {
  ++protocol_steps;
  if (protocol_steps > protocol_limit && !protocol_stopped) {
    protocol_stopped = true;
    Kstd1_deg = -1;
    errorreported = 1;
  }
}
void keep_error(const char* text) {
  if (interpreter_error.empty()) interpreter_error = text;
}

void ensure_primdec() {
  if (primdec_loaded) return;
  const unsigned saved_2 = si_opt_2;
  si_opt_2 &= ~(Sy_bit(V_LOAD_LIB) | Sy_bit(V_REDEFINE));
  void (*saved_error)(const char*) = WerrorS_callback;
  WerrorS_callback = keep_error;
  interpreter_error.clear();
  errorreported = 0;
  const bool failed = iiLibCmd("standard.lib", TRUE, TRUE, FALSE) ||
                      iiLibCmd("primdec.lib", TRUE, TRUE, FALSE) || ggetid("minAssGTZ") == nullptr;
  WerrorS_callback = saved_error;
  si_opt_2 = saved_2;
  errorreported = 0;
  if (failed) {
    throw std::runtime_error(
        "ideal: libSingular could not load primdec.lib (Debian package "
        "singular-data): " +
        interpreter_error);
  }
  basering_handle = enterid("singscope_basering", 0, RING_CMD, &IDROOT, FALSE);
  primdec_loaded = true;
}

}  // namespace

MinimalPrimes minimal_primes(const std::vector<GiNaC::ex>& generators,
                             const std::vector<GiNaC::symbol>& variables, std::uint64_t max_steps,
                             Deadline deadline) {
  if (variables.empty()) throw std::invalid_argument("ideal: the ring needs at least one variable");
  const std::vector<std::vector<Term>> polynomials = integer_terms(generators, variables);
  MinimalPrimes out;
  if (polynomials.empty()) {
    out.primes.emplace_back();
    return out;
  }
  if (deadline && std::chrono::steady_clock::now() >= *deadline) {
    throw LimitError("time limit reached before a prime decomposition");
  }
  if (current_limit != nullptr && current_limit->exhausted()) throw_work_limit();
  std::lock_guard lock(singular_mutex);
  ensure_singular();
  ensure_primdec();
  ScopedRing scoped(variables.size(), MonomialOrder::degrevlex, 0);
  const ring r = scoped.get();
  ideal input = idInit(static_cast<int>(polynomials.size()), 1);
  for (std::size_t i = 0; i < polynomials.size(); ++i) input->m[i] = to_singular(polynomials[i], r);
  IDRING(basering_handle) = r;
  r->ref++;
  rSetHdl(basering_handle);
  leftv argument = static_cast<leftv>(omAlloc0Bin(sleftv_bin));
  argument->rtyp = IDEAL_CMD;
  argument->data = input;  // consumed by the procedure call

  unsigned saved_1 = 0, saved_2 = 0;
  SI_SAVE_OPT(saved_1, saved_2);
  si_opt_1 |= Sy_bit(OPT_PROT) | Sy_bit(OPT_DEGBOUND);
  const int saved_bound = Kstd1_deg;
  Kstd1_deg = 1 << 28;  // never reached by a degree; a stop lowers it to -1
  void (*saved_print)(const char*) = PrintS_callback;
  void (*saved_error)(const char*) = WerrorS_callback;
  const BOOLEAN saved_warn = feWarn;
  PrintS_callback = count_protocol;
  WerrorS_callback = keep_error;
  feWarn = FALSE;
  protocol_steps = 0;
  protocol_limit = max_steps;
  protocol_stopped = false;
  interpreter_error.clear();
  const bool limited = current_limit != nullptr;
  stop_requested = false;
  interpreting = true;
  errorreported = 0;
  BOOLEAN failed = FALSE;
  bool interrupted = false;
  {
    Watchdog watchdog(deadline, true);
    failed = iiMake_proc(ggetid("minAssGTZ"), nullptr, argument);
    interrupted = watchdog.fired();
  }
  interpreting = false;
  const bool out_of_work = limited && stop_requested;
  stop_requested = false;
  failed = failed || errorreported != 0;
  errorreported = 0;
  PrintS_callback = saved_print;
  WerrorS_callback = saved_error;
  feWarn = saved_warn;
  Kstd1_deg = saved_bound;
  SI_RESTORE_OPT(saved_1, saved_2);
  out.steps = protocol_steps;
  rChangeCurrRing(r);
  const bool stopped = interrupted || out_of_work || protocol_stopped;
  bool malformed = false;
  if (!stopped && !failed) {
    if (iiRETURNEXPR.Typ() != LIST_CMD) {
      malformed = true;
    } else {
      const auto* list = static_cast<lists>(iiRETURNEXPR.Data());
      for (int i = 0; i <= list->nr && !malformed; ++i) {
        if (list->m[i].Typ() != IDEAL_CMD) {
          malformed = true;
          break;
        }
        const auto prime = static_cast<ideal>(list->m[i].Data());
        std::vector<GiNaC::ex> elements;
        bool unit = false;
        for (int k = 0; k < IDELEMS(prime); ++k) {
          if (prime->m[k] == nullptr) continue;
          unit = unit || p_IsConstant(prime->m[k], r);
          elements.push_back(to_ginac(prime->m[k], r, variables));
        }
        if (!unit) out.primes.push_back(std::move(elements));  // <1> is returned as one "prime"
      }
    }
  }
  iiRETURNEXPR.CleanUp(r);
  currRingHdl = nullptr;
  IDRING(basering_handle) = nullptr;
  r->ref--;
  if (interrupted) throw LimitError("time limit reached during a prime decomposition");
  if (out_of_work) throw_work_limit();
  if (protocol_stopped) {
    throw WorkLimitError(
        "work limit reached during a prime decomposition: its Groebner bases needed "
        "more than " +
        std::to_string(max_steps) +
        " S-polynomial reductions (a count of work, the same on every machine)");
  }
  if (failed || malformed) {
    throw std::runtime_error(
        "ideal: minAssGTZ failed in libSingular" +
        (interpreter_error.empty() ? std::string() : ": " + interpreter_error));
  }
  return out;
}

namespace {

/// True iff all variables of `e` belong to one group of `keep_whole`.
bool kept_whole(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& variables,
                const std::vector<std::vector<GiNaC::symbol>>& keep_whole) {
  for (const auto& group : keep_whole) {
    bool inside = true;
    for (const auto& v : variables) {
      if (!e.has(v)) continue;
      bool member = false;
      for (const auto& g : group) member = member || g.is_equal(v);
      inside = inside && member;
    }
    if (inside) return true;
  }
  return false;
}

/// The non-constant irreducible factors of e over Q (GiNaC factor), each expanded once.
std::vector<GiNaC::ex> irreducible_factors(const GiNaC::ex& e) {
  const GiNaC::ex f = GiNaC::factor(e.expand());
  std::vector<GiNaC::ex> operands;
  if (GiNaC::is_a<GiNaC::mul>(f)) {
    for (const auto& op : f) operands.push_back(op);
  } else {
    operands.push_back(f);
  }
  std::vector<GiNaC::ex> out;
  for (auto op : operands) {
    if (GiNaC::is_a<GiNaC::power>(op)) op = op.op(0);
    if (GiNaC::is_a<GiNaC::numeric>(op)) continue;
    out.push_back(op.expand());
  }
  return out;
}

void split_pieces(const std::vector<GiNaC::ex>& generators,
                  const std::vector<GiNaC::symbol>& variables,
                  const std::vector<std::vector<GiNaC::symbol>>& keep_whole, Deadline deadline,
                  int depth, std::vector<std::vector<GiNaC::ex>>& out) {
  const auto basis = groebner_basis(generators, variables, MonomialOrder::degrevlex, 0, deadline);
  if (basis.size() == 1 && basis.front().is_equal(1)) return;
  if (depth < 24) {
    for (const auto& b : basis) {
      if (kept_whole(b, variables, keep_whole)) continue;
      const auto factors = irreducible_factors(b);
      // Irreducible already (a constant multiple of its only factor): nothing to split.
      if (factors.size() == 1 && GiNaC::is_a<GiNaC::numeric>(GiNaC::normal(b / factors.front())))
        continue;
      for (const auto& g : factors) {
        std::vector<GiNaC::ex> next = basis;
        next.push_back(g);
        split_pieces(next, variables, keep_whole, deadline, depth + 1, out);
      }
      return;
    }
  }
  out.push_back(basis);
}

}  // namespace

std::vector<std::vector<GiNaC::ex>> zero_set_pieces(
    const std::vector<GiNaC::ex>& generators, const std::vector<GiNaC::symbol>& variables,
    const std::vector<std::vector<GiNaC::symbol>>& keep_whole, Deadline deadline) {
  std::vector<std::vector<GiNaC::ex>> raw;
  split_pieces(generators, variables, keep_whole, deadline, 0, raw);
  // Drop duplicates and pieces whose zero set lies inside another's: V(P) ⊆ V(Q) iff every
  // element of Q is in rad P.
  auto contained = [&](const std::vector<GiNaC::ex>& p, const std::vector<GiNaC::ex>& q) {
    for (const auto& g : q) {
      if (!in_radical(g, p, variables, deadline)) return false;
    }
    return true;
  };
  std::vector<bool> dropped(raw.size(), false);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    for (std::size_t k = 0; k < raw.size() && !dropped[i]; ++k) {
      if (k == i || dropped[k]) continue;
      // Mutual containment (equal sets): keep the first.
      if (contained(raw[i], raw[k]) && (k < i || !contained(raw[k], raw[i]))) dropped[i] = true;
    }
  }
  std::vector<std::vector<GiNaC::ex>> out;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!dropped[i]) out.push_back(raw[i]);
  }
  return out;
}

}  // namespace singscope::symbolic
