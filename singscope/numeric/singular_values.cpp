// Scalar singular values and vectors via the one-sided Jacobi kernel of kernels.hpp.
#include "singscope/numeric/singular_values.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

#include "singscope/numeric/kernels.hpp"

namespace singscope::numeric {

namespace {

/// A = j (rows >= cols) or j^T, column-major, orthogonalised in place; v accumulates rotations.
struct Orthogonalised {
  int length = 0, count = 0;
  bool transposed = false;
  std::vector<double> a, v, norms;
};

Orthogonalised orthogonalise(const Eigen::Ref<const Eigen::MatrixXd>& j, bool with_vectors) {
  Orthogonalised o;
  o.transposed = j.rows() < j.cols();
  o.length = static_cast<int>(o.transposed ? j.cols() : j.rows());
  o.count = static_cast<int>(o.transposed ? j.rows() : j.cols());
  o.a.resize(static_cast<std::size_t>(o.length) * o.count);
  for (int c = 0; c < o.count; ++c)
    for (int r = 0; r < o.length; ++r)
      o.a[static_cast<std::size_t>(c) * o.length + r] = o.transposed ? j(c, r) : j(r, c);
  if (with_vectors) {
    o.v.assign(static_cast<std::size_t>(o.count) * o.count, 0.0);
    for (int c = 0; c < o.count; ++c) o.v[static_cast<std::size_t>(c) * o.count + c] = 1.0;
  }
  o.norms.resize(o.count);
  if (o.count == 0) return o;
  detail::hestenes_kernel(o.a.data(), o.length, o.count, with_vectors ? o.v.data() : nullptr,
                          o.norms.data());
  for (double& x : o.norms) x = std::sqrt(x);
  return o;
}

}  // namespace

Eigen::VectorXd singular_values(const Eigen::Ref<const Eigen::MatrixXd>& j) {
  Orthogonalised o = orthogonalise(j, false);
  std::sort(o.norms.begin(), o.norms.end(), std::greater<>());
  return Eigen::Map<Eigen::VectorXd>(o.norms.data(), o.count);
}

double normalised_sigma_min(const Eigen::Ref<const Eigen::MatrixXd>& j) {
  Orthogonalised o = orthogonalise(j, false);
  if (o.count == 0) return 0;
  const auto [lo, hi] = std::minmax_element(o.norms.begin(), o.norms.end());
  return *hi > 0 ? *lo / *hi : 0.0;
}

SmallestSingular smallest_singular(const Eigen::Ref<const Eigen::MatrixXd>& j) {
  Orthogonalised o = orthogonalise(j, true);
  SmallestSingular s;
  if (o.count == 0) return s;
  const int p =
      static_cast<int>(std::min_element(o.norms.begin(), o.norms.end()) - o.norms.begin());
  s.sigma = o.norms[p];
  s.sigma_max = *std::max_element(o.norms.begin(), o.norms.end());
  // Columns of A V are sigma_i times the singular vectors of A on the long side.
  Eigen::Map<const Eigen::MatrixXd> av(o.a.data(), o.length, o.count);
  Eigen::Map<const Eigen::MatrixXd> vmat(o.v.data(), o.count, o.count);
  Eigen::VectorXd long_side;
  if (s.sigma > 0) {
    long_side = av.col(p) / s.sigma;
  } else {
    // sigma = 0: any unit vector orthogonal to the other columns' directions.
    Eigen::MatrixXd others(o.length, std::max(o.count - 1, 0));
    for (int c = 0, k = 0; c < o.count; ++c)
      if (c != p)
        others.col(k++) = o.norms[c] > 0 ? Eigen::VectorXd(av.col(c) / o.norms[c])
                                         : Eigen::VectorXd::Zero(o.length);
    Eigen::MatrixXd q = others.householderQr().householderQ();
    long_side = q.col(o.length - 1);
  }
  const Eigen::VectorXd short_side = vmat.col(p);
  s.left = o.transposed ? short_side : long_side;
  s.right = o.transposed ? long_side : short_side;
  Eigen::Index at = 0;
  for (Eigen::Index i = 1; i < s.right.size(); ++i)
    if (std::fabs(s.right(i)) > std::fabs(s.right(at))) at = i;
  if (s.right(at) < 0) {
    s.right = -s.right;
    s.left = -s.left;
  }
  return s;
}

}  // namespace singscope::numeric
