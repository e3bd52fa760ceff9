#include "controllers/stack/null_space_basis.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace wbc::controllers {
namespace {

// Y <- (I - tau v v^T) Y for the len x cols block Y (column-major, leading
// dimension ld), one column at a time: a dot product and an axpy over the
// column, contiguous. The blocks here are a few tens of rows, where this
// beats Eigen's general matrix-vector and rank-1 kernels (their dispatch
// costs as much as the arithmetic).
void ApplyReflector(const double* __restrict v, int len, double tau, double* __restrict Y,
                    int ld, int cols) {
  for (int c = 0; c < cols; ++c) {
    double* __restrict y = Y + static_cast<std::ptrdiff_t>(c) * ld;
    // Four partial sums: independent chains the CPU can overlap (a single
    // running sum serialises on the add latency).
    double d0 = 0.0, d1 = 0.0, d2 = 0.0, d3 = 0.0;
    int i = 0;
    for (; i + 4 <= len; i += 4) {
      d0 += v[i] * y[i];
      d1 += v[i + 1] * y[i + 1];
      d2 += v[i + 2] * y[i + 2];
      d3 += v[i + 3] * y[i + 3];
    }
    for (; i < len; ++i) d0 += v[i] * y[i];
    const double s = tau * ((d0 + d1) + (d2 + d3));
    for (int i = 0; i < len; ++i) y[i] -= s * v[i];
  }
}

}  // namespace

void NullSpaceBasis::Compute(const Eigen::Ref<const Eigen::MatrixXd>& B, double threshold) {
  const int m = static_cast<int>(B.rows());
  const int n_all = static_cast<int>(B.cols());
  nonzero_.reserve(n_all);
  zero_.reserve(n_all);
  nonzero_.clear();
  zero_.clear();
  for (int c = 0; c < n_all; ++c) {
    bool zero = true;
    for (int i = 0; i < m && zero; ++i) zero = B(i, c) == 0.0;
    (zero ? zero_ : nonzero_).push_back(c);
  }
  const int n = static_cast<int>(nonzero_.size());
  const int p = std::min(m, n);
  W_.resize(n, m);
  for (int c = 0; c < m; ++c) {
    for (int i = 0; i < n; ++i) W_(i, c) = B(c, nonzero_[i]);
  }
  tau_.resize(p);
  norms_.resize(m);
  for (int c = 0; c < m; ++c) norms_(c) = W_.col(c).squaredNorm();
  const double threshold2 = threshold * threshold;
  int r = 0;
  for (; r < p; ++r) {
    int pivot = r;
    for (int c = r + 1; c < m; ++c) {
      if (norms_(c) > norms_(pivot)) pivot = c;
    }
    if (!(norms_(pivot) > threshold2)) break;
    if (pivot != r) {
      W_.col(r).swap(W_.col(pivot));
      std::swap(norms_(r), norms_(pivot));
    }
    // Reflector of x = W(r:, r): H x = beta e_1, v = [1; x(1:) / (x_0 - beta)].
    double* x = W_.col(r).data() + r;
    const int len = n - r;
    double tail2 = 0.0;
    for (int i = 1; i < len; ++i) tail2 += x[i] * x[i];
    const double x0 = x[0];
    const double norm = std::sqrt(x0 * x0 + tail2);
    double beta = x0;  // H = I when x is already beta e_1 with beta >= 0
    double tau = 0.0;
    if (tail2 > 0.0 || x0 < 0.0) {
      beta = x0 >= 0.0 ? -norm : norm;
      tau = (beta - x0) / beta;
      const double scale = 1.0 / (x0 - beta);
      for (int i = 1; i < len; ++i) x[i] *= scale;
    }
    x[0] = beta;
    tau_(r) = tau;
    // Apply H to the remaining columns; update their remaining norms.
    const int rest = m - r - 1;
    if (rest > 0 && tau != 0.0) {
      x[0] = 1.0;
      ApplyReflector(x, len, tau, &W_(r, r + 1), static_cast<int>(W_.outerStride()), rest);
      x[0] = beta;
    }
    for (int c = r + 1; c < m; ++c) norms_(c) = W_.col(c).tail(len - 1).squaredNorm();
  }
  rank_ = r;
  // N_d = H_0 ... H_{r-1} [0; I], applied from the last reflector back.
  const int k = n - r;
  auto& N = Nd_;
  N.setZero(n, k);
  for (int c = 0; c < k; ++c) N(r + c, c) = 1.0;
  for (int j = r - 1; j >= 0; --j) {
    const double tau = tau_(j);
    if (tau == 0.0) continue;
    const int len = n - j;
    const double beta = W_(j, j);
    W_(j, j) = 1.0;  // v = [1; W(j+1:, j)]
    if (k > 0) ApplyReflector(&W_(j, j), len, tau, &N(j, 0), static_cast<int>(N.outerStride()), k);
    W_(j, j) = beta;
  }
  // Scatter: N = [N_d E] over all n_all rows.
  dense_ = k;
  const int z = static_cast<int>(zero_.size());
  N_.setZero(n_all, k + z);
  for (int i = 0; i < n; ++i) N_.row(nonzero_[i]).head(k) = N.row(i);
  for (int j = 0; j < z; ++j) N_(zero_[j], k + j) = 1.0;
}

}  // namespace wbc::controllers
