#include "controllers/solvers/qp_problem.h"

#include <cmath>
#include <string>

#include <catch2/catch.hpp>

namespace wbc::controllers {
namespace {

TEST_CASE("QpProblem::Resize sets sizes and neutral values", "[solvers]") {
  QpProblem p;
  p.Resize(4, 2, 3);
  CHECK(p.num_variables() == 4);
  CHECK(p.num_equalities() == 2);
  CHECK(p.num_inequalities() == 3);
  CHECK(p.H.cols() == 4);
  CHECK(p.A_eq.cols() == 4);
  CHECK(p.C.cols() == 4);
  CHECK(p.g.size() == 4);
  CHECK(p.b_eq.size() == 2);
  CHECK(p.l.size() == 3);
  CHECK(p.u.size() == 3);
  CHECK(p.lb.size() == 4);
  CHECK(p.ub.size() == 4);
  CHECK(p.H.isZero(0.0));
  CHECK(p.A_eq.isZero(0.0));
  CHECK(p.C.isZero(0.0));
  for (int i = 0; i < 3; ++i) {
    CHECK(std::isinf(p.l(i)));
    CHECK(p.l(i) < 0);
    CHECK(std::isinf(p.u(i)));
    CHECK(p.u(i) > 0);
  }
  for (int i = 0; i < 4; ++i) {
    CHECK((std::isinf(p.lb(i)) && p.lb(i) < 0));
    CHECK((std::isinf(p.ub(i)) && p.ub(i) > 0));
  }
}

TEST_CASE("QpProblem::Resize resets values and keeps storage of a size",
          "[solvers]") {
  QpProblem p;
  p.Resize(3, 1, 2);
  p.H(0, 0) = 5.0;
  p.l(1) = -1.0;
  p.lb(2) = 0.0;
  const double* h_data = p.H.data();
  p.Resize(3, 1, 2);
  CHECK(p.H.data() == h_data);  // same size: no reallocation
  CHECK(p.H(0, 0) == 0.0);
  CHECK(std::isinf(p.l(1)));
  CHECK(std::isinf(p.lb(2)));
  p.Resize(2, 0, 0);
  CHECK(p.num_variables() == 2);
  CHECK(p.num_equalities() == 0);
  CHECK(p.num_inequalities() == 0);
  CHECK(p.A_eq.cols() == 2);
}

TEST_CASE("QpProblem::ResizeForOverwrite sets the sizes and keeps entries and storage",
          "[solvers]") {
  QpProblem p;
  p.Resize(3, 1, 2);
  p.H(0, 0) = 5.0;
  p.l(1) = -1.0;
  const double* h_data = p.H.data();
  p.ResizeForOverwrite(3, 1, 2);
  CHECK(p.H.data() == h_data);
  CHECK(p.H(0, 0) == 5.0);  // not filled: the caller overwrites
  CHECK(p.l(1) == -1.0);
  p.ResizeForOverwrite(4, 0, 5);
  CHECK(p.num_variables() == 4);
  CHECK(p.g.size() == 4);
  CHECK(p.num_equalities() == 0);
  CHECK(p.A_eq.cols() == 4);
  CHECK(p.b_eq.size() == 0);
  CHECK(p.num_inequalities() == 5);
  CHECK(p.C.cols() == 4);
  CHECK(p.l.size() == 5);
  CHECK(p.u.size() == 5);
  CHECK(p.lb.size() == 4);
  CHECK(p.ub.size() == 4);
}

TEST_CASE("ToString names every status", "[solvers]") {
  CHECK(std::string(ToString(SolverStatus::kSolved)) == "solved");
  CHECK(std::string(ToString(SolverStatus::kInfeasible)) == "infeasible");
  CHECK(std::string(ToString(SolverStatus::kMaxIterations)) ==
        "max_iterations");
  CHECK(std::string(ToString(SolverStatus::kNumericalError)) ==
        "numerical_error");
}

}  // namespace
}  // namespace wbc::controllers
