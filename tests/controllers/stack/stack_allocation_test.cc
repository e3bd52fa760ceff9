// The stack's own per-tick work allocates nothing once sizes are stable.
//
// The back-end is replaced at link time: this file defines MakeQpSolver, so
// the linker does not take wbc_solvers' definition (and Ipopt, which
// allocates inside every solve, never runs here). The fake returns the
// least-norm point of the equalities, x = A_eq^T b_eq (A_eq has orthonormal
// rows), which keeps every level's equalities consistent.

#include <memory>
#include <random>

#include <catch2/catch.hpp>

#include "controllers/stack/stack.h"
#include "tests/controllers/stack/constant_items.h"
#include "tests/support/malloc_counter.h"
#include "tests/support/coman.h"

namespace wbc::controllers {

namespace {
class LeastNormSolver final : public QpSolver {
 public:
  const QpSolution& Solve(const QpProblem& problem) override {
    solution_.x.resize(problem.num_variables());
    solution_.x.noalias() = problem.A_eq.transpose() * problem.b_eq;
    solution_.status = SolverStatus::kSolved;
    solution_.iterations = 1;
    ++solves;
    return solution_;
  }
  const char* name() const override { return "least-norm"; }
  static inline int solves = 0;

 private:
  QpSolution solution_;
};
}  // namespace

std::unique_ptr<QpSolver> MakeQpSolver(const SolverOptions&) {
  return std::make_unique<LeastNormSolver>();
}

namespace {

TEST_CASE("Stack::Solve allocates nothing per tick once sizes are stable") {
  auto robot = test::LoadComan(false);
  const int nv = robot->nv();
  std::mt19937 rng(3);
  robot->Update(test::RandomConfiguration(*robot, rng), test::RandomVector(nv, rng));

  Stack stack(StackOptions(), nv);
  const Eigen::MatrixXd J0 = Eigen::MatrixXd::Random(10, nv);
  const int rows[4] = {10, 12, nv, 3};
  for (int k = 0; k < 4; ++k) {
    TaskConfig config;
    config.name = "t" + std::to_string(k);
    if (k == 1) config.disabled_joints = {robot->joint_names()[2], robot->joint_names()[9]};
    if (k == 3) config.indices = {0, 2};
    Eigen::MatrixXd J = Eigen::MatrixXd::Random(rows[k], nv);
    if (k == 1) J.topRows(4) = J0.topRows(4);  // duplicate rows: rank deficient
    std::vector<std::unique_ptr<Task>> level;
    level.push_back(std::make_unique<test::ConstantTask>(config, J, test::RandomVector(rows[k], rng)));
    stack.AddLevel(std::move(level));
  }
  auto limits = std::make_unique<test::ConstantConstraint>("limits", false, nv);
  limits->SetBounds(Eigen::VectorXd::Constant(nv, -10.0), Eigen::VectorXd::Constant(nv, 10.0));
  limits->SetRows(Eigen::MatrixXd::Random(5, nv), Eigen::VectorXd::Constant(5, -100.0),
                  Eigen::VectorXd::Constant(5, 100.0));
  stack.AddConstraint(std::move(limits));
  auto torque = std::make_unique<test::ConstantConstraint>("torque", true, nv);
  torque->SetRows(Eigen::MatrixXd::Random(7, nv), Eigen::VectorXd::Constant(7, -100.0),
                  Eigen::VectorXd::Constant(7, 100.0));
  stack.AddConstraint(std::move(torque));

  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    ControlContext context;
    context.level = level;
    REQUIRE(stack.Solve(*robot, context).status == StackStatus::kSolved);  // sizes everything
    LeastNormSolver::solves = 0;
    StackStatus status = StackStatus::kError;
    const long n = test::CountAllocations([&] {
      for (int i = 0; i < 20; ++i) status = stack.Solve(*robot, context).status;
    });
    CHECK(n == 0);
    CHECK(status == StackStatus::kSolved);
    // Levels 0-2 call the back-end; level 3 is fully determined (rank nv).
    CHECK(LeastNormSolver::solves == 20 * 3);
    CHECK(stack.Solve(*robot, context).levels[3].equality_rank == nv);
  }
}

}  // namespace
}  // namespace wbc::controllers
