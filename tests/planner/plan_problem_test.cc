// The planner's rows and objectives against finite differences away from
// the chart's centre (where the chart's own Jacobian matters), and their
// meaning against MuJoCo.

#include <random>

#include <catch2/catch.hpp>

#include "tests/planner/coman_plan.h"

#include "planner/plan_problem.h"

namespace {

using namespace wbc::planner;

using Fixture = wbc::test::ComanSquatPlan;

// A point away from the start: every coordinate moved, the base rotated
// by about 0.2 rad, the wrenches the balanced ones plus noise.
Eigen::VectorXd Perturbed(PlanProblem& p, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int nv = p.robot().nv();
  Eigen::VectorXd x(p.num_variables());
  const Eigen::VectorXd w = p.BalancedWrenches(p.start());
  for (int i = 0; i < nv; ++i) x(i) = 0.05 * noise(rng);
  x.segment<3>(3) = Eigen::Vector3d(0.12, -0.1, 0.15);
  for (int i = 0; i < w.size(); ++i) x(nv + i) = w(i) + 5.0 * noise(rng);
  return x;
}

}  // namespace

TEST_CASE("The plan's hard rows and objectives have the derivatives their finite differences give") {
  Fixture f;
  PlanProblem& p = f.problem;
  for (unsigned seed : {1u, 2u}) {
    const Eigen::VectorXd x = Perturbed(p, seed);
    p.Evaluate(x);
    const Eigen::MatrixXd J = p.hard_jacobian();
    std::vector<Eigen::VectorXd> gradients(p.plan().levels.size());
    for (size_t k = 0; k < gradients.size(); ++k) p.Objective(static_cast<int>(k), &gradients[k]);
    const double h = 1e-6;
    for (int i = 0; i < p.num_variables(); ++i) {
      Eigen::VectorXd xp = x, xm = x;
      xp(i) += h;
      xm(i) -= h;
      p.Evaluate(xp);
      const Eigen::VectorXd gp = p.hard();
      std::vector<double> fp;
      Eigen::VectorXd unused;
      for (size_t k = 0; k < gradients.size(); ++k) fp.push_back(p.Objective(static_cast<int>(k), &unused));
      p.Evaluate(xm);
      const Eigen::VectorXd fd = (gp - p.hard()) / (2 * h);
      for (int r = 0; r < p.num_hard_rows(); ++r) {
        INFO("row " << p.hard_row_names()[r] << ", variable " << i << ", seed " << seed);
        CHECK(J(r, i) == Approx(fd(r)).margin(1e-5 * (1.0 + std::abs(fd(r)))));
      }
      for (size_t k = 0; k < gradients.size(); ++k) {
        INFO("level " << k << ", variable " << i);
        CHECK(gradients[k](i) == Approx((fp[k] - p.Objective(static_cast<int>(k), &unused)) / (2 * h)).margin(1e-6));
      }
    }
  }
}
