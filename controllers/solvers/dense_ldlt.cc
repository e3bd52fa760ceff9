#include "controllers/solvers/dense_ldlt.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace wbc::controllers::dense_ldlt {
namespace {

// The full symmetric n x n matrix of a Factor, column-major.
class Dense {
 public:
  Dense(double* s, int n) : s_(s), n_(n) {}
  double& operator()(int i, int j) { return s_[i + static_cast<std::int64_t>(j) * n_]; }

  // Swaps rows and columns p and q (the trailing matrix stays symmetric; the
  // rows of the L columns already computed move with them).
  void SwapSymmetric(int p, int q) {
    std::swap_ranges(&(*this)(0, p), &(*this)(0, p) + n_, &(*this)(0, q));
    for (int j = 0; j < n_; ++j) std::swap((*this)(p, j), (*this)(q, j));
  }

 private:
  double* s_;
  int n_;
};

}  // namespace

void MinimumDegreeOrder(int n, int nnz, const int* rows, const int* cols,
                        int* order) {
  // Adjacency as bitsets: the systems this serves have a few hundred rows.
  const int words = (n + 63) / 64;
  std::vector<std::uint64_t> adjacency(static_cast<size_t>(n) * words, 0);
  auto row = [&](int i) { return adjacency.data() + static_cast<size_t>(i) * words; };
  auto bit = [](int j) { return std::uint64_t{1} << (j % 64); };
  for (int e = 0; e < nnz; ++e) {
    if (rows[e] == cols[e]) continue;
    row(rows[e])[cols[e] / 64] |= bit(cols[e]);
    row(cols[e])[rows[e] / 64] |= bit(rows[e]);
  }
  std::vector<std::uint64_t> alive(words, 0);
  for (int i = 0; i < n; ++i) alive[i / 64] |= bit(i);
  auto degree = [&](int i) {
    int d = 0;
    for (int w = 0; w < words; ++w) d += __builtin_popcountll(row(i)[w] & alive[w]);
    return d;
  };
  std::vector<int> degrees(n);
  for (int i = 0; i < n; ++i) degrees[i] = degree(i);
  // Whether u's remaining neighbours are all joined: eliminating u then
  // adds no fill.
  auto simplicial = [&](int u) {
    for (int w = 0; w < words; ++w) {
      for (std::uint64_t left = row(u)[w] & alive[w]; left != 0; left &= left - 1) {
        const int x = 64 * w + __builtin_ctzll(left);
        for (int y = 0; y < words; ++y) {
          std::uint64_t others = row(u)[y] & alive[y];
          if (y == x / 64) others &= ~bit(x);
          if (others & ~row(x)[y]) return false;
        }
      }
    }
    return true;
  };
  int next = -1;  // the single neighbour of the last node, if simplicial
  for (int k = 0; k < n; ++k) {
    int v = next;
    if (v < 0) {
      for (int i = 0; i < n; ++i) {
        if ((alive[i / 64] & bit(i)) && (v < 0 || degrees[i] < degrees[v])) v = i;
      }
    }
    next = -1;
    order[k] = v;
    alive[v / 64] &= ~bit(v);
    // v's remaining neighbours become a clique.
    const bool one_neighbour = degrees[v] == 1;
    for (int w = 0; w < words; ++w) {
      for (std::uint64_t left = row(v)[w] & alive[w]; left != 0; left &= left - 1) {
        const int u = 64 * w + __builtin_ctzll(left);
        for (int x = 0; x < words; ++x) row(u)[x] |= row(v)[x];
        row(u)[u / 64] &= ~bit(u);
        degrees[u] = degree(u);
        if (one_neighbour) next = u;
      }
    }
    if (next >= 0 && !simplicial(next)) next = -1;
  }
}

namespace {

// y(0 .. count) -= a * x(0 .. count), for distinct columns of the factor.
void SubtractScaled(double* __restrict y, const double* __restrict x, double a, int count) {
  for (int i = 0; i < count; ++i) y[i] -= a * x[i];
}

// y(0 .. count) -= a * x(0 .. count) + b * z(0 .. count).
void SubtractScaled2(double* __restrict y, const double* __restrict x, double a,
                     const double* __restrict z, double b, int count) {
  for (int i = 0; i < count; ++i) y[i] -= a * x[i] + b * z[i];
}

double Dot(const double* __restrict x, const double* __restrict y, int count) {
  double sum = 0.0;
  for (int i = 0; i < count; ++i) sum += x[i] * y[i];
  return sum;
}

// The rows [first, last] of column `col` from row `from` on that hold its
// nonzeros (first > last: none).
void NonzeroRange(Dense& s, int col, int from, int n, int* first, int* last) {
  *first = n;
  *last = -1;
  for (int i = from; i < n; ++i) {
    if (s(i, col) != 0.0) {
      *first = std::min(*first, i);
      *last = i;
    }
  }
}

}  // namespace

Inertia Factorise(const Factor& f, double* column_scale) {
  const int n = f.n;
  Dense s(f.s, n);
  Eigen::Map<Eigen::RowVectorXd>(column_scale, n) =
      Eigen::Map<const Eigen::MatrixXd>(f.s, n, n).cwiseAbs().colwise().maxCoeff();
  int* first = f.range;
  int* last = f.range + n;
  auto swap = [&](int p, int q, int k) {  // p < q, both >= k
    if (p == q) return;
    s.SwapSymmetric(p, q);
    std::swap(f.perm[p], f.perm[q]);
    std::swap(column_scale[p], column_scale[q]);
    // The L columns before k now hold their nonzeros of row p in row q and
    // the other way round.
    for (int j = 0; j < k; ++j) {
      const bool touched = first[j] <= last[j] && first[j] <= q && last[j] >= p;
      if (touched) {
        first[j] = std::min(first[j], p);
        last[j] = std::max(last[j], q);
      }
    }
  };
  // Cancellation to this fraction of what a column held and received is a
  // zero: far above rounding (tens of eps in the tests), far below the
  // pivots of an interior point's KKT system, which always keep an
  // off-diagonal entry of size 1 next to a tiny diagonal.
  const double cancelled = 1e-12;
  Inertia inertia;
  int k = 0;
  while (k < n) {
    double colmax = 0.0;
    int r = k;
    for (int i = k + 1; i < n; ++i) {
      if (std::abs(s(i, k)) > colmax) {
        colmax = std::abs(s(i, k));
        r = i;
      }
    }
    const double diagonal = std::abs(s(k, k));
    if (std::max(diagonal, colmax) <= cancelled * column_scale[k]) {
      // Nothing left in this column: a zero pivot.
      for (int i = k; i < n; ++i) s(i, k) = 0.0;
      f.pivot[k] = -1;
      first[k] = n;
      last[k] = -1;
      ++k;
      continue;
    }
    bool two_by_two = false;
    if (diagonal < kBunchKaufmanAlpha * colmax) {
      double rowmax = 0.0;  // largest off-diagonal entry of row r
      for (int j = k; j < n; ++j) {
        if (j != r) rowmax = std::max(rowmax, std::abs(s(j, r)));
      }
      if (diagonal * rowmax >= kBunchKaufmanAlpha * colmax * colmax) {
        // The 1 x 1 pivot at k after all.
      } else if (std::abs(s(r, r)) >= kBunchKaufmanAlpha * rowmax) {
        swap(k, r, k);
      } else {
        swap(k + 1, r, k);
        two_by_two = true;
      }
    }

    if (!two_by_two) {
      const double d = s(k, k);
      int lo, hi;
      NonzeroRange(s, k, k + 1, n, &lo, &hi);
      const int count = hi - lo + 1;
      const double* column_k = &s(lo, k);
      for (int i = lo; i <= hi; ++i) {
        if (s(i, k) != 0.0) SubtractScaled(&s(lo, i), column_k, s(i, k) / d, count);
      }
      double largest = std::abs(d);
      for (int i = lo; i <= hi; ++i) largest = std::max(largest, std::abs(s(i, k)));
      for (int i = lo; i <= hi; ++i) {
        s(i, k) /= d;
        // The update of column i subtracted entries up to this size.
        column_scale[i] = std::max(column_scale[i], std::abs(s(i, k)) * largest);
      }
      f.pivot[k] = 1;
      first[k] = lo;
      last[k] = hi;
      inertia.rank += 1;
      inertia.negative_eigenvalues += d < 0.0 ? 1 : 0;
      k += 1;
      continue;
    }

    // 2 x 2 block D = [a b; b c] at (k, k + 1).
    const double a = s(k, k), b = s(k + 1, k), c = s(k + 1, k + 1);
    const double det = a * c - b * b;
    int lo_u, hi_u, lo_v, hi_v;
    NonzeroRange(s, k, k + 2, n, &lo_u, &hi_u);
    NonzeroRange(s, k + 1, k + 2, n, &lo_v, &hi_v);
    const int lo = std::min(lo_u, lo_v), hi = std::max(hi_u, hi_v);
    const int count = hi - lo + 1;
    const double* u_column = &s(lo, k);
    const double* v_column = &s(lo, k + 1);
    for (int i = lo; i <= hi; ++i) {
      const double l1 = (c * s(i, k) - b * s(i, k + 1)) / det;
      const double l2 = (a * s(i, k + 1) - b * s(i, k)) / det;
      if (l1 != 0.0 || l2 != 0.0) SubtractScaled2(&s(lo, i), u_column, l1, v_column, l2, count);
    }
    double largest_u = std::max(std::abs(a), std::abs(b));
    double largest_v = std::max(std::abs(b), std::abs(c));
    for (int i = lo; i <= hi; ++i) {
      largest_u = std::max(largest_u, std::abs(s(i, k)));
      largest_v = std::max(largest_v, std::abs(s(i, k + 1)));
    }
    for (int i = lo; i <= hi; ++i) {
      const double u = s(i, k), v = s(i, k + 1);
      s(i, k) = (c * u - b * v) / det;
      s(i, k + 1) = (a * v - b * u) / det;
      column_scale[i] = std::max(column_scale[i], std::abs(s(i, k)) * largest_u +
                                                      std::abs(s(i, k + 1)) * largest_v);
    }
    f.pivot[k] = 2;
    f.pivot[k + 1] = 0;
    first[k] = first[k + 1] = lo;
    last[k] = last[k + 1] = hi;
    // The pivot tests give |a c| < alpha^2 b^2, so det < 0: one negative
    // and one positive eigenvalue.
    inertia.rank += 2;
    inertia.negative_eigenvalues += 1;
    k += 2;
  }
  return inertia;
}

void Solve(const Factor& f, double* rhs, double* work) {
  const int n = f.n;
  Dense s(f.s, n);
  const int* first = f.range;
  const int* last = f.range + n;
  double* w = work;
  for (int k = 0; k < n; ++k) w[k] = rhs[f.perm[k]];
  // L z = P^T b, column by column, over each column's nonzero rows (a 2 x 2
  // block has no L entry inside it).
  for (int k = 0; k < n; ++k) {
    const int count = last[k] - first[k] + 1;
    if (f.pivot[k] == 2) {
      if (count > 0) {
        SubtractScaled2(w + first[k], &s(first[k], k), w[k], &s(first[k], k + 1), w[k + 1],
                        count);
      }
      ++k;
    } else if (count > 0 && w[k] != 0.0) {
      SubtractScaled(w + first[k], &s(first[k], k), w[k], count);
    }
  }
  // D y = z.
  for (int k = 0; k < n; ++k) {
    if (f.pivot[k] == 1) {
      w[k] /= s(k, k);
    } else if (f.pivot[k] == 2) {
      const double a = s(k, k), b = s(k + 1, k), c = s(k + 1, k + 1);
      const double det = a * c - b * b;
      const double y0 = (c * w[k] - b * w[k + 1]) / det;
      const double y1 = (a * w[k + 1] - b * w[k]) / det;
      w[k] = y0;
      w[k + 1] = y1;
      ++k;
    } else {
      w[k] = 0.0;
    }
  }
  // L^T x = y, from the last row up.
  for (int k = n - 1; k >= 0; --k) {
    const int count = last[k] - first[k] + 1;
    if (count > 0) w[k] -= Dot(&s(first[k], k), w + first[k], count);
  }
  for (int k = 0; k < n; ++k) rhs[f.perm[k]] = w[k];
}

}  // namespace wbc::controllers::dense_ldlt
