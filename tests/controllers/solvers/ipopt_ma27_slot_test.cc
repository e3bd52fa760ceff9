#include "controllers/solvers/ipopt_ma27_slot.h"

#include <algorithm>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

namespace wbc::controllers::ma27_slot {
namespace {

// The calls Ipopt's Ma27TSolverInterface makes, in its order: ID, AD, then
// arrays of the sizes AD asks for, BD, CD per right-hand side.
struct Ma27Calls {
  Ma27Calls(int n, std::vector<int> irn, std::vector<int> icn)
      : n(n), irn(std::move(irn)), icn(std::move(icn)), ikeep(3 * n) {
    Ma27id(icntl, cntl);
    int nz = static_cast<int>(this->irn.size());
    std::vector<int> iw(2 * (2 * nz + 3 * n + 1)), iw1(2 * n);
    int liw = static_cast<int>(iw.size()), iflag = 0;
    double ops = 0.0;
    Ma27ad(&n, &nz, this->irn.data(), this->icn.data(), iw.data(), &liw, ikeep.data(),
           iw1.data(), &nsteps, &iflag, icntl, cntl, info, &ops);
    analysis_flag = info[0];
    a.resize(std::max(nz, info[4]));
    this->iw.resize(info[5]);
  }
  // Factorises the values (one per pattern entry); returns INFO(1).
  int Factorise(const std::vector<double>& values) {
    std::copy(values.begin(), values.end(), a.begin());
    int nz = static_cast<int>(irn.size());
    int la = static_cast<int>(a.size()), liw = static_cast<int>(iw.size());
    std::vector<int> iw1(2 * n);
    Ma27bd(&n, &nz, irn.data(), icn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(),
           &nsteps, &maxfrt, iw1.data(), icntl, cntl, info);
    return info[0];
  }
  Eigen::VectorXd Solve(Eigen::VectorXd rhs) {
    int la = static_cast<int>(a.size()), liw = static_cast<int>(iw.size());
    std::vector<double> w(maxfrt);
    std::vector<int> iw1(nsteps);
    Ma27cd(&n, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, rhs.data(), iw1.data(),
           &nsteps, icntl, cntl);
    return rhs;
  }
  int n;
  std::vector<int> irn, icn, ikeep, iw;
  std::vector<double> a;
  int icntl[30];
  double cntl[5];
  int info[20];
  int nsteps = 0, maxfrt = 0, analysis_flag = 0;
};

TEST_CASE("ma27_slot: triplets of either triangle with duplicates are summed",
          "[solvers][ma27_slot]") {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  const int n = 30;
  Eigen::MatrixXd r(n, n);
  for (int i = 0; i < r.size(); ++i) r.data()[i] = normal(rng);
  Eigen::MatrixXd a = r + r.transpose();
  a.topRightCorner(10, 10).setZero();  // some structure
  a.bottomLeftCorner(10, 10).setZero();
  // Every nonzero of the lower triangle, as 1-based triplets: odd columns
  // given in the upper triangle, the diagonal split into two halves.
  std::vector<int> irn, icn;
  std::vector<double> values;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      if (a(i, j) == 0.0) continue;
      const bool upper = j % 2 == 1;
      irn.push_back((upper ? j : i) + 1);
      icn.push_back((upper ? i : j) + 1);
      values.push_back(i == j ? 0.5 * a(i, j) : a(i, j));
      if (i == j) {
        irn.push_back(i + 1);
        icn.push_back(i + 1);
        values.push_back(0.5 * a(i, j));
      }
    }
  }
  Ma27Calls calls(n, irn, icn);
  REQUIRE(calls.analysis_flag == 0);
  REQUIRE(calls.Factorise(values) == 0);
  const int negative =
      static_cast<int>((Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().array() < 0)
                           .count());
  CHECK(calls.info[14] == negative);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const Eigen::VectorXd x = calls.Solve(b);
  CHECK((a * x - b).norm() < 1e-10 * b.norm());
  // Refactorising new values of the same pattern, as Ipopt does every
  // iteration, uses them.
  for (double& v : values) v *= 2.0;
  REQUIRE(calls.Factorise(values) == 0);
  CHECK((2.0 * a * calls.Solve(b) - b).norm() < 1e-10 * b.norm());
}

TEST_CASE("ma27_slot: a rank-deficient matrix gives IFLAG 3 and its rank",
          "[solvers][ma27_slot]") {
  // [1 1; 1 1] has rank 1.
  Ma27Calls calls(2, {1, 2, 2}, {1, 1, 2});
  REQUIRE(calls.Factorise({1.0, 1.0, 1.0}) == 3);
  CHECK(calls.info[1] == 1);
}

TEST_CASE("ma27_slot: bad sizes and indices are reported as MA27 reports them",
          "[solvers][ma27_slot]") {
  CHECK(Ma27Calls(0, {}, {}).analysis_flag == -1);
  CHECK(Ma27Calls(kMaxDimension + 1, {1}, {1}).analysis_flag == -1);
  Ma27Calls out_of_range(2, {1, 3}, {1, 1});
  CHECK(out_of_range.analysis_flag == 1);
  CHECK(out_of_range.info[1] == 1);
  // Too small a workspace: -4 (LA) or -3 (LIW) with the size needed.
  Ma27Calls small(2, {1, 2}, {1, 2});
  small.a.resize(3);
  CHECK(small.Factorise({1.0, 2.0}) == -4);
  CHECK(small.info[1] == 2 + 4 + 4);
  small.a.resize(10);
  small.iw.resize(2);
  CHECK(small.Factorise({1.0, 2.0}) == -3);
  CHECK(small.info[1] == 9);
}

}  // namespace
}  // namespace wbc::controllers::ma27_slot
