#include "controllers/solvers/dense_ldlt.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

namespace wbc::controllers::dense_ldlt {
namespace {

// A factorisation of A in the identity order, with its own buffers.
struct Factored {
  explicit Factored(const Eigen::MatrixXd& a)
      : s(a), perm(a.rows()), pivot(a.rows()), range(2 * a.rows()), scale(a.rows()) {
    std::iota(perm.begin(), perm.end(), 0);
    inertia = Factorise(factor(), scale.data());
  }
  Factor factor() {
    return {static_cast<int>(s.rows()), s.data(), perm.data(), pivot.data(), range.data()};
  }
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) {
    Eigen::VectorXd x = b, work(b.size());
    dense_ldlt::Solve(factor(), x.data(), work.data());
    return x;
  }
  Eigen::MatrixXd s;
  std::vector<int> perm, pivot, range;
  std::vector<double> scale;
  Inertia inertia;
};

int NegativeEigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((ev.array() < 0.0).count());
}

double RelativeResidual(const Eigen::MatrixXd& a, const Eigen::VectorXd& x,
                        const Eigen::VectorXd& b) {
  return (a * x - b).norm() / (a.norm() * x.norm() + b.norm());
}

// An interior point's KKT matrix for min 1/2 x'Hx s.t. l <= C x <= u with
// slacks: [H + Sx, 0, C'; 0, Ss, -I; C, -I, 0] (x, s, y), Ss spread over
// twelve orders of magnitude as near the end of a solve.
Eigen::MatrixXd InteriorPointKkt(int n, int m, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> exponent(-6.0, 6.0);
  Eigen::MatrixXd j(n, n), c(m, n);
  for (int i = 0; i < j.size(); ++i) j.data()[i] = normal(rng);
  for (int i = 0; i < c.size(); ++i) c.data()[i] = normal(rng);
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  k.topLeftCorner(n, n) = j.transpose() * j;
  for (int i = 0; i < m; ++i) k(n + i, n + i) = std::pow(10.0, exponent(rng));
  k.block(n + m, 0, m, n) = c;
  k.block(0, n + m, n, m) = c.transpose();
  k.block(n + m, n, m, m) = -Eigen::MatrixXd::Identity(m, m);
  k.block(n, n + m, m, m) = -Eigen::MatrixXd::Identity(m, m);
  return k;
}

TEST_CASE("dense_ldlt solves random symmetric indefinite systems and counts their inertia",
          "[solvers][dense_ldlt]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 40;
    Eigen::MatrixXd r(n, n);
    for (int i = 0; i < r.size(); ++i) r.data()[i] = normal(rng);
    const Eigen::MatrixXd a = r + r.transpose();
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    Factored f(a);
    INFO("trial " << trial << ", n = " << n);
    CHECK(f.inertia.rank == n);
    CHECK(f.inertia.negative_eigenvalues == NegativeEigenvalues(a));
    CHECK(RelativeResidual(a, f.Solve(b), b) < 1e-12);
  }
}

TEST_CASE("dense_ldlt takes 2 x 2 pivots where the diagonal is zero",
          "[solvers][dense_ldlt]") {
  // The leading [0 1; 1 0] has no usable 1 x 1 pivot.
  Eigen::MatrixXd a(3, 3);
  a << 0, 1, 0,  //
      1, 0, 2,   //
      0, 2, 1;
  Factored f(a);
  CHECK(std::count(f.pivot.begin(), f.pivot.end(), 2) == 1);
  CHECK(f.inertia.rank == 3);
  CHECK(f.inertia.negative_eigenvalues == NegativeEigenvalues(a));
  const Eigen::Vector3d b(1, -2, 3);
  CHECK(RelativeResidual(a, f.Solve(b), b) < 1e-15);
}

TEST_CASE("dense_ldlt solves interior-point KKT systems in minimum-degree order",
          "[solvers][dense_ldlt]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 5 + trial % 30, m = 2 * n;
    const Eigen::MatrixXd k = InteriorPointKkt(n, m, rng);
    const int dim = static_cast<int>(k.rows());
    std::vector<int> rows, cols;
    for (int j = 0; j < dim; ++j) {
      for (int i = j; i < dim; ++i) {
        if (k(i, j) != 0.0) {
          rows.push_back(i);
          cols.push_back(j);
        }
      }
    }
    std::vector<int> order(dim);
    MinimumDegreeOrder(dim, static_cast<int>(rows.size()), rows.data(), cols.data(),
                       order.data());
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> identity(dim);
    std::iota(identity.begin(), identity.end(), 0);
    REQUIRE(sorted == identity);
    // Each slack (one neighbour), then its constraint row; the x block last.
    for (int p = 0; p < 2 * m; p += 2) {
      CHECK((order[p] >= n && order[p] < n + m));
      CHECK(order[p + 1] == order[p] + m);
    }

    Eigen::MatrixXd permuted(dim, dim);
    for (int q = 0; q < dim; ++q) {
      for (int p = 0; p < dim; ++p) permuted(p, q) = k(order[p], order[q]);
    }
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(dim, [&] { return normal(rng); });
    Factored f(permuted);
    std::vector<int> perm(dim);
    for (int p = 0; p < dim; ++p) perm[p] = order[f.perm[p]];
    f.perm = perm;  // now relative to k's own order
    INFO("trial " << trial << ", n = " << n);
    CHECK(f.inertia.rank == dim);
    // n + m positive (H + Sx and Ss), m negative.
    CHECK(f.inertia.negative_eigenvalues == m);
    CHECK(RelativeResidual(k, f.Solve(b), b) < 1e-10);
  }
}

TEST_CASE("dense_ldlt reports a singular matrix's rank", "[solvers][dense_ldlt]") {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  // Rank 4 of 7: B D B^T with a 4 x 4 indefinite D. (With seed 3 the first
  // cancelled pivot is 1.8e-13, 2e-14 of its column: about 90 eps of
  // rounding, which the zero test must allow for.)
  Eigen::MatrixXd b(7, 4);
  for (int i = 0; i < b.size(); ++i) b.data()[i] = normal(rng);
  const Eigen::Vector4d d(2.0, -1.0, 3.0, -0.5);
  const Eigen::MatrixXd a = b * d.asDiagonal() * b.transpose();
  Factored f(a);
  CHECK(f.inertia.rank == 4);
  CHECK(f.inertia.negative_eigenvalues == 2);
  // A consistent right-hand side is still solved.
  const Eigen::VectorXd rhs = a * Eigen::VectorXd::Ones(7);
  CHECK((a * f.Solve(rhs) - rhs).norm() < 1e-10 * rhs.norm());

  Factored zero(Eigen::MatrixXd::Zero(3, 3));
  CHECK(zero.inertia.rank == 0);
  CHECK(zero.Solve(Eigen::Vector3d(1, 2, 3)).isZero(0.0));
}

TEST_CASE("dense_ldlt's minimum-degree order eliminates an arrow's leaves first",
          "[solvers][dense_ldlt]") {
  // Node 0 is joined to every other node: it goes when one neighbour is
  // left (a tie with that neighbour, the lower index first), not right after
  // the first leaf (that would join all other leaves).
  const int n = 6;
  std::vector<int> rows, cols;
  for (int i = 0; i < n; ++i) {
    rows.push_back(i);
    cols.push_back(i);
    if (i > 0) {
      rows.push_back(0);  // upper triangle and a duplicate: both allowed
      cols.push_back(i);
      rows.push_back(i);
      cols.push_back(0);
    }
  }
  std::vector<int> order(n);
  MinimumDegreeOrder(n, static_cast<int>(rows.size()), rows.data(), cols.data(), order.data());
  CHECK(order[n - 2] == 0);
}

}  // namespace
}  // namespace wbc::controllers::dense_ldlt
