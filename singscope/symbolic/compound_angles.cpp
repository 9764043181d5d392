// compact_angles() picks the display form of a singularity function: for every run
// first..last of consecutive revolute joints, e is rewritten over the cumulative angles
// phi_j = q_first + ... + q_j (q_j = phi_j - phi_{j-1}) and reduced by S^2 -> 1 - C^2; the run
// giving the fewest terms wins (the first one on ties), e itself when none is shorter.
// The reduced form is the canonical normal form (degree <= 1 in every sine), so it can be
// computed in any order. That is done in FLINT polynomials (RingPolynomials): the candidate of
// first..last is the one of first..last-1 with the single pair of q_last substituted, since the
// substitution maps c^2 + s^2 - 1 into the ideal of the pairs; terms are counted on the FLINT
// polynomial, and only a winner is converted to GiNaC. GiNaC's subs + expand + reduction per
// run took half the analysis of a random 6R (BENCHMARKS.md). Inputs that are not polynomials
// over Q (sqrt(3), 1/L) keep the GiNaC path.
#include "singscope/symbolic/compound_angles.hpp"

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "singscope/manipulators/symbols.hpp"
#include "singscope/symbolic/detail/ring_polynomials.hpp"
#include "singscope/symbolic/ring_arithmetic.hpp"

namespace singscope::symbolic {

using GiNaC::ex;

int term_count(const ex& e) {
  return GiNaC::is_a<GiNaC::add>(e) ? static_cast<int>(e.nops()) : (e.is_zero() ? 0 : 1);
}

namespace {

struct Pair {
  ex c, s;
};

/// The pair of the cumulative angle q_first + ... + q_last.
Pair cumulative_pair(const TrigRing& ring, int first, int last) {
  if (first == last) return {ring.joint_pair(first)->cos, ring.joint_pair(first)->sin};
  std::string name, digits;
  bool short_names = true;
  for (int j = first; j <= last; ++j) {
    const std::string v = GiNaC::ex_to<GiNaC::symbol>(ring.joint_pair(j)->angle).get_name();
    name += (j == first ? "" : "+") + v;
    if (v.size() == 2 && v[0] == 'q' && std::isdigit(static_cast<unsigned char>(v[1])))
      digits += v[1];
    else
      short_names = false;
  }
  const std::string ct = short_names ? "c_{" + digits + "}" : "\\cos(" + name + ")";
  const std::string st = short_names ? "s_{" + digits + "}" : "\\sin(" + name + ")";
  return {manipulators::symbol_named("cos(" + name + ")", ct),
          manipulators::symbol_named("sin(" + name + ")", st)};
}

/// e over cumulative pairs of the run first..last: q_j = phi_j - phi_{j-1}.
ex rewrite_run(const ex& e, const TrigRing& ring, int first, int last) {
  GiNaC::exmap m;
  for (int j = first + 1; j <= last; ++j) {
    const Pair now = cumulative_pair(ring, first, j), before = cumulative_pair(ring, first, j - 1);
    const TrigVariable* p = ring.joint_pair(j);
    m[p->cos] = now.c * before.c + now.s * before.s;
    m[p->sin] = now.s * before.c - now.c * before.s;
  }
  ex out = e.subs(m).expand();
  // Reduce sin^2 of the new pairs too.
  for (int j = first + 1; j <= last; ++j) {
    const Pair p = cumulative_pair(ring, first, j);
    for (int iter = 0; iter < 8 && out.degree(p.s) >= 2; ++iter) {
      ex reduced = 0;
      for (int k = out.ldegree(p.s); k <= out.degree(p.s); ++k)
        reduced +=
            out.coeff(p.s, k) * GiNaC::pow(p.s, k % 2) * GiNaC::pow(1 - GiNaC::pow(p.c, 2), k / 2);
      out = reduced.expand();
    }
  }
  return ring.normal_form(out);
}

}  // namespace

ex expand_compound_angles(const ex& e, const TrigRing& ring) {
  GiNaC::exmap m;
  const int n = ring.joints();
  for (int first = 0; first < n; ++first) {
    if (!ring.joint_pair(first)) continue;
    ex c = ring.joint_pair(first)->cos, s = ring.joint_pair(first)->sin;
    for (int last = first + 1; last < n && ring.joint_pair(last); ++last) {
      const TrigVariable* p = ring.joint_pair(last);
      const ex c2 = c * p->cos - s * p->sin, s2 = s * p->cos + c * p->sin;
      c = c2;
      s = s2;
      const Pair compound = cumulative_pair(ring, first, last);
      if (e.has(compound.c)) m[compound.c] = c;
      if (e.has(compound.s)) m[compound.s] = s;
    }
  }
  return ring.normal_form(m.empty() ? e : e.subs(m));
}

namespace {

/// compact_angles() in FLINT; nullopt when e is not a polynomial over Q.
std::optional<ex> compact_with_flint(const ex& e, const TrigRing& ring) {
  if (!polynomial_over_q(e)) return std::nullopt;
  const int n = ring.joints();
  // One space for all runs: e's symbols, every joint pair, every cumulative pair.
  std::vector<ex> inputs{e};
  std::vector<std::pair<GiNaC::symbol, GiNaC::symbol>> pairs;
  for (const TrigVariable& t : ring.trig_variables()) {
    pairs.emplace_back(t.cos, t.sin);
    if (t.joint >= 0) inputs.insert(inputs.end(), {t.cos, t.sin});
  }
  std::vector<std::vector<Pair>> cumulative(static_cast<std::size_t>(n));  // [first][j - first]
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  for (int first = 0; first < n; ++first) {
    const TrigVariable* p = ring.joint_pair(first);
    if (!p) continue;
    used[first] = e.has(p->cos) || e.has(p->sin);
    for (int j = first; j < n && ring.joint_pair(j); ++j) {
      const Pair c = cumulative_pair(ring, first, j);
      cumulative[first].push_back(c);
      if (j == first) continue;
      inputs.insert(inputs.end(), {c.c, c.s});
      pairs.emplace_back(GiNaC::ex_to<GiNaC::symbol>(c.c), GiNaC::ex_to<GiNaC::symbol>(c.s));
    }
  }
  const auto space = RingPolynomials::over(inputs, pairs);
  const RingPolynomials::Element input = space->from_ex(e);

  ex best = e;
  int best_terms = term_count(e.expand());
  for (int first = 0; first < n; ++first) {
    if (!ring.joint_pair(first)) continue;
    RingPolynomials::Element candidate = input;
    bool uses = used[first];
    for (int last = first + 1; last < n && ring.joint_pair(last); ++last) {
      // c_last = C_last C_before + S_last S_before, s_last = S_last C_before - C_last S_before.
      const TrigVariable* p = ring.joint_pair(last);
      const Pair& now = cumulative[first][last - first];
      const Pair& before = cumulative[first][last - first - 1];
      if (used[last]) {
        uses = true;
        candidate = space->substitute(candidate, space->variable(p->cos),
                                      space->from_ex(now.c * before.c + now.s * before.s));
        candidate = space->substitute(candidate, space->variable(p->sin),
                                      space->from_ex(now.s * before.c - now.c * before.s));
      }
      if (!uses) continue;
      const int t = static_cast<int>(candidate.terms());
      if (t < best_terms) {
        best = space->to_ex(candidate);
        best_terms = t;
      }
    }
  }
  return best;
}

}  // namespace

ex compact_angles(const ex& e, const TrigRing& ring) {
  if (std::optional<ex> fast = compact_with_flint(e, ring)) return *fast;
  ex best = e;
  int best_terms = term_count(e.expand());
  const int n = ring.joints();
  for (int first = 0; first < n; ++first) {
    if (!ring.joint_pair(first)) continue;
    for (int last = first + 1; last < n && ring.joint_pair(last); ++last) {
      bool uses = false;
      for (int j = first; j <= last; ++j)
        uses = uses || e.has(ring.joint_pair(j)->cos) || e.has(ring.joint_pair(j)->sin);
      if (!uses) continue;
      const ex candidate = rewrite_run(e, ring, first, last);
      const int t = term_count(candidate);
      if (t < best_terms) {
        best = candidate;
        best_terms = t;
      }
    }
  }
  return best;
}

}  // namespace singscope::symbolic
