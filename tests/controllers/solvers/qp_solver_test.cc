#include "controllers/solvers/qp_solver.h"

#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

namespace wbc::controllers {
namespace {

TEST_CASE("MakeQpSolver makes the ipopt back-end", "[solvers]") {
  SolverOptions options;
  options.back_end = "ipopt";
  const std::unique_ptr<QpSolver> solver = MakeQpSolver(options);
  REQUIRE(solver != nullptr);
  CHECK(std::string(solver->name()) == "ipopt");
}

TEST_CASE("MakeQpSolver rejects an unknown back-end with the list",
          "[solvers]") {
  SolverOptions options;
  options.back_end = "qpOASES";
  try {
    MakeQpSolver(options);
    FAIL("expected std::invalid_argument");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()) ==
          "unknown back_end 'qpOASES'; back-ends are: ipopt, active-set");
  }
}

TEST_CASE("MakeQpSolver rejects bad numeric options", "[solvers]") {
  SolverOptions options;
  options.max_iterations = 0;
  CHECK_THROWS_AS(MakeQpSolver(options), std::invalid_argument);
  options.max_iterations = 10;
  options.tolerance = 0.0;
  CHECK_THROWS_AS(MakeQpSolver(options), std::invalid_argument);
}

}  // namespace
}  // namespace wbc::controllers
