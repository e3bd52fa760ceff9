// The planner's answers on the squat's plan, checked independently of its
// own numbers: the torques and the balance against MuJoCo's inverse
// dynamics, the bounds, the sweep of the leg limit, the multipliers, Ipopt's
// derivative checker.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "tests/planner/coman_plan.h"
#include <mujoco/mujoco.h>

#include "planner/plan_report.h"
#include "planner/planner.h"

namespace {

using namespace wbc::planner;

using Fixture = wbc::test::ComanSquatPlan;

// The waist's height: the Lowest task's value at the answer.
double WaistHeight(const PlanResult& r) { return r.levels[1].final_objective; }

void SetLegLimits(PlanProblem* p, double nm) {
  for (int j : p->limited_joints()) p->SetTorqueLimit(j, nm);
}

}  // namespace

TEST_CASE("The squat plan's answer holds in MuJoCo's own inverse dynamics: torques, bounds, balance") {
  Fixture f;
  Planner planner(&f.problem);
  const PlanResult r = planner.Solve();
  REQUIRE(r.solved);
  REQUIRE(r.max_hard_violation < 1e-5);
  // Independently: mj_inverse at q with zero velocity and acceleration is
  // the generalised force that holds the robot, S^T tau - sum J_c^T w = -
  // qfrc_inverse... that is qfrc_inverse = S^T tau + sum_c J_c^T w_c.
  const mjModel* m = f.robot.mj_model();
  mjData* d = mj_makeData(m);
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = r.q(i);
  mj_inverse(m, d);
  Eigen::VectorXd generalised = Eigen::Map<Eigen::VectorXd>(d->qfrc_inverse, m->nv);
  std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
  for (int c = 0; c < f.problem.num_contacts(); ++c) {
    const int site = mj_name2id(m, mjOBJ_SITE, f.problem.plan().contacts.frames[c].c_str());
    REQUIRE(site >= 0);
    mj_jacSite(m, d, jacp.data(), jacr.data(), site);
    const Eigen::Map<Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>> Jp(jacp.data(), 3, m->nv),
        Jr(jacr.data(), 3, m->nv);
    generalised -= Jp.transpose() * r.w.segment<3>(6 * c) + Jr.transpose() * r.w.segment<3>(6 * c + 3);
  }
  // The base rows balance: no force is left for the free joint.
  CHECK(generalised.head<6>().cwiseAbs().maxCoeff() < 1e-3);
  for (int j = 0; j < f.robot.num_joints(); ++j) {
    INFO(f.robot.joint_names()[j]);
    CHECK(r.tau(j) == Approx(generalised(f.robot.dof_address(j))).margin(1e-4));
    if (f.problem.torque_row(j) >= 0) CHECK(std::abs(generalised(f.robot.dof_address(j))) <= f.problem.torque_bound(j) + 1e-4);
  }
  mj_deleteData(d);
  // The plan's own answer: some leg bound binds (the squat is torque limited).
  CHECK_FALSE(BindingJoints(f.problem, r).empty());
}

TEST_CASE("A lower leg limit never lets the waist go lower, and the multipliers name the binding joints") {
  Fixture f;
  Planner planner(&f.problem);
  double previous_height = -1.0;
  // From the lowest limit up, each warm from the last answer (a local
  // solver started at a point the looser limit also allows can only go
  // lower): the waist heights, read back from 20 to 50, never go up as
  // the limit goes down.
  for (double nm : {20.0, 30.0, 40.0, 50.0}) {
    SetLegLimits(&f.problem, nm);
    const PlanResult r = planner.Solve(/*warm=*/true);
    INFO(nm << " N m");
    REQUIRE(r.solved);
    const double height = WaistHeight(r);
    if (previous_height > 0.0) CHECK(height <= previous_height + kRowTolerance);
    previous_height = height;
    // Binding (|tau| at sigma L) if and only if the Lowest level's
    // multiplier says the bound costs height.
    const std::vector<Binding> binding = BindingJoints(f.problem, r);
    for (int j : f.problem.limited_joints()) {
      const bool binds = std::any_of(binding.begin(), binding.end(), [&](const Binding& b) { return b.joint == j; });
      const double multiplier = std::abs(r.levels[1].row_multipliers(f.problem.torque_row(j)));
      INFO(f.robot.joint_names()[j] << " tau " << r.tau(j) << " multiplier " << multiplier);
      if (!binds) CHECK(multiplier < 1e-6);
    }
    if (nm == 20.0) {
      // The squat is torque limited: a binding bound costs the Lowest level
      // height (a joint merely at its bound may have none, weakly active).
      REQUIRE_FALSE(binding.empty());
      double largest = 0.0;
      for (const Binding& b : binding)
        largest = std::max(largest, std::abs(r.levels[1].row_multipliers(f.problem.torque_row(b.joint))));
      CHECK(largest > 1e-6);
    }
  }
}

TEST_CASE("With distribution: minimum_norm the wrenches are the least-norm ones that balance the answer") {
  Fixture f;
  REQUIRE(f.problem.plan().contacts.minimum_norm);
  Planner planner(&f.problem);
  const PlanResult r = planner.Solve();
  REQUIRE(r.solved);
  // Independently of the distribution rows: StaticTorque::Balance's
  // distribution at the answer (the projection onto balance from zero
  // wrenches, in the same weighted norm) is the plan's.
  const Eigen::VectorXd balanced = f.problem.BalancedWrenches(r.q);
  INFO("plan " << r.w.transpose() << "\nbalanced " << balanced.transpose());
  CHECK((r.w - balanced).cwiseAbs().maxCoeff() < 1e-3);
  // Both feet carry weight: the squat is not done on one leg.
  for (int c = 0; c < f.problem.num_contacts(); ++c) CHECK(r.w(6 * c + 2) > 100.0);
}

TEST_CASE("A warm solve of an unchanged plan stops at its answer, one whose start breaks a new limit still solves") {
  Fixture f;
  Planner planner(&f.problem);
  SetLegLimits(&f.problem, 20.0);
  const PlanResult cold = planner.Solve();
  REQUIRE(cold.met);
  const PlanResult warm = planner.Solve(/*warm=*/true);
  REQUIRE(warm.met);
  // Each level starts from its own previous answer with its multipliers:
  // a primal-dual point of the same rows, which Ipopt accepts at once.
  for (size_t k = 0; k < warm.levels.size(); ++k) {
    INFO("level " << k + 1 << ": " << warm.levels[k].iterations << " iterations warm, " << cold.levels[k].iterations
                  << " cold");
    CHECK(warm.levels[k].iterations <= 2);
    CHECK(warm.levels[k].final_objective == Approx(cold.levels[k].final_objective).margin(kRowTolerance));
  }
  CHECK((warm.q - cold.q).cwiseAbs().maxCoeff() < 1e-3);
  // From the answers at a looser limit the torques exceed the tighter one's
  // bound: the warm starts are infeasible (a level whose warm solve fails
  // is solved again as cold); the answer keeps the new bound.
  SetLegLimits(&f.problem, 30.0);
  REQUIRE(planner.Solve(/*warm=*/true).solved);
  SetLegLimits(&f.problem, 20.0);
  const PlanResult tighter = planner.Solve(/*warm=*/true);
  REQUIRE(tighter.solved);
  CHECK(tighter.max_hard_violation < 1e-5);
  for (int j : f.problem.limited_joints()) CHECK(std::abs(tighter.tau(j)) <= f.problem.torque_bound(j) + 1e-5);
}

TEST_CASE("Ipopt's derivative checker finds no error in the plan's first level") {
  Fixture f;
  PlannerOptions options;
  options.derivative_test = "first-order";
  options.derivative_test_file = (std::filesystem::temp_directory_path() /
                                  ("wbc_planner_derivatives_" + std::to_string(getpid()) + ".txt")).string();
  Planner planner(&f.problem, options);
  planner.Solve();
  std::ifstream in(options.derivative_test_file);
  std::stringstream text;
  text << in.rdbuf();
  INFO(text.str().substr(0, 4000));
  CHECK(text.str().find("Starting derivative checker for first derivatives") != std::string::npos);
  CHECK(text.str().find("No errors detected by derivative checker") != std::string::npos);
  std::filesystem::remove(options.derivative_test_file);
}

TEST_CASE("From the deepest squat found, a waist 10 % deeper is not met and one 5 mm higher is") {
  Fixture f;
  Planner deepest(&f.problem);
  const PlanResult squat = deepest.Solve();
  REQUIRE(squat.met);
  const double z_home = f.problem.start()(2), z_deepest = WaistHeight(squat);
  // The same plan with the waist at a target height instead of as low as
  // possible, started from the deepest answer.
  std::ifstream in(std::string(WBC_SOURCE_DIR) + "/controllers/config/coman_squat_plan.yaml");
  std::stringstream text;
  text << in.rdbuf();
  auto plan_at = [&](double z) {
    std::string yaml = text.str();
    const std::string lowest = "waist_height: {type: Lowest, distal_link: Waist}";
    yaml.replace(yaml.find(lowest), lowest.size(),
                 "waist_height: {type: Position, distal_link: Waist, target: [0, 0, " + std::to_string(z) +
                     "], indices: [2]}");
    return ParsePlan(yaml, "target.yaml", f.robot.description());
  };
  for (const auto& [z, met] : {std::pair<double, bool>{z_deepest - 0.1 * (z_home - z_deepest), false},
                               std::pair<double, bool>{z_deepest + 0.005, true}}) {
    PlanProblem problem(&f.robot, plan_at(z));
    Planner planner(&problem);
    planner.SetStart(squat.q, squat.w);
    const PlanResult r = planner.Solve();
    INFO("waist target " << z << " m (deepest " << z_deepest << " m): level 2 residual " << r.levels[1].max_residual);
    REQUIRE(r.solved);
    CHECK(r.levels[0].met);
    CHECK(r.levels[1].met == met);
    CHECK(r.met == met);
  }
}
