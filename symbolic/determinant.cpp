#include "symbolic/determinant.hpp"

#include <bit>
#include <stdexcept>

namespace singscope::symbolic {

using GiNaC::ex;

GiNaC::ex determinant(const ExMatrix& m, const TrigRing& ring) {
  const std::size_t n = m.size();
  if (n == 0) return 1;
  if (n > 16) throw std::invalid_argument("determinant: more than 16 rows");
  for (const auto& row : m)
    if (row.size() != n) throw std::invalid_argument("determinant: matrix is not square");
  // minor[S] = det of the rows in bitmask S and the first |S| columns.
  std::vector<ex> minor(std::size_t{1} << n, ex(0));
  minor[0] = 1;
  for (unsigned S = 1; S < (1u << n); ++S) {
    const std::size_t col = static_cast<std::size_t>(std::popcount(S)) - 1;
    ex sum = 0;
    int position = 0;  // rank of row r within S: sign (-1)^(position + col)
    bool any = false;
    for (std::size_t r = 0; r < n; ++r) {
      if (!(S & (1u << r))) continue;
      const ex& entry = m[r][col];
      const ex& sub = minor[S & ~(1u << r)];
      if (!entry.is_zero() && !sub.is_zero()) {
        sum += ((position + static_cast<int>(col)) % 2 == 0 ? entry : -entry) * sub;
        any = true;
      }
      ++position;
    }
    if (any) minor[S] = ring.normal_form(sum);
  }
  return minor[(1u << n) - 1];
}

std::vector<ex> maximal_minors(const ExMatrix& m, const TrigRing& ring) {
  const std::size_t rows = m.size(), cols = rows ? m[0].size() : 0;
  const bool wide = cols > rows;
  const std::size_t k = wide ? rows : cols, total = wide ? cols : rows;
  std::vector<ex> out;
  // Enumerate k-subsets of the longer side in lexicographic order.
  std::vector<std::size_t> pick(k);
  for (std::size_t i = 0; i < k; ++i) pick[i] = i;
  while (true) {
    ExMatrix sub(k, std::vector<ex>(k));
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = 0; j < k; ++j) sub[i][j] = wide ? m[i][pick[j]] : m[pick[i]][j];
    out.push_back(determinant(sub, ring));
    std::size_t i = k;
    while (i > 0 && pick[i - 1] == total - k + (i - 1)) --i;
    if (i == 0) break;
    ++pick[i - 1];
    for (std::size_t j = i; j < k; ++j) pick[j] = pick[j - 1] + 1;
  }
  return out;
}

}  // namespace singscope::symbolic
