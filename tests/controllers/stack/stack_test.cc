// The strict-priority stack on tasks and constraints with constant matrices,
// solved by the ipopt back-end.

#include "controllers/stack/stack.h"

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>

#include "tests/controllers/stack/constant_items.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

using test::ConstantConstraint;
using test::ConstantTask;

constexpr int kNv = 35;
constexpr double kInf = std::numeric_limits<double>::infinity();

// With lambda = 1 and dT = 1 a velocity task's target is its error e.
ControlContext UnitContext() {
  ControlContext context;
  context.dt_s = 1.0;
  context.level = ControlLevel::kVelocity;
  return context;
}

// What the test knows about one task, to compute residuals independently.
struct TaskData {
  Eigen::MatrixXd J;
  Eigen::VectorXd e;
  double weight = 1.0;
  bool active = true;
};
using LevelData = std::vector<TaskData>;

double LevelResidual(const LevelData& level, const Eigen::VectorXd& x) {
  double r = 0.0;
  for (const TaskData& t : level) {
    if (t.active) r += t.weight * (t.J * x - t.e).squaredNorm();
  }
  return r;
}

std::unique_ptr<Task> MakeTask(const std::string& name, const TaskData& data) {
  TaskConfig config;
  config.name = name;
  config.lambda = 1.0;
  config.weight = data.weight;
  config.active = data.active;
  return std::make_unique<ConstantTask>(config, data.J, data.e);
}

void AddLevels(Stack& stack, const std::vector<LevelData>& levels) {
  for (int k = 0; k < static_cast<int>(levels.size()); ++k) {
    std::vector<std::unique_ptr<Task>> tasks;
    for (int t = 0; t < static_cast<int>(levels[k].size()); ++t) {
      tasks.push_back(MakeTask("L" + std::to_string(k) + "T" + std::to_string(t), levels[k][t]));
    }
    stack.AddLevel(std::move(tasks));
  }
}

double Uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
int UniformInt(std::mt19937& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
Eigen::MatrixXd RandomMatrix(std::mt19937& rng, int rows, int cols) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return d(rng); });
}

// The constraints of a random problem, kept by the test for checking.
struct ConstraintData {
  Eigen::MatrixXd C;
  Eigen::VectorXd l, u, lb, ub;  // lb, ub: the intersection over constraints
};

// Every level's own solution keeps its residual at the final x: a lower
// level never worsens a higher one.
void CheckHierarchy(const StackResult& result, const std::vector<LevelData>& levels) {
  REQUIRE(result.levels.size() == levels.size());
  for (int j = 0; j < static_cast<int>(levels.size()); ++j) {
    INFO("level " << j);
    REQUIRE_FALSE(result.levels[j].skipped);
    const double at_own = LevelResidual(levels[j], result.levels[j].x);
    const double at_final = LevelResidual(levels[j], result.x);
    CHECK(at_final <= at_own + 1e-6 * std::max(1.0, at_own));
    CHECK(result.levels[j].residual == Approx(at_final).epsilon(1e-9).margin(1e-12));
  }
}

void CheckFeasible(const Eigen::VectorXd& x, const ConstraintData& c, double tol = 1e-6) {
  for (int i = 0; i < kNv; ++i) {
    INFO("variable " << i << ": " << c.lb(i) << " <= " << x(i) << " <= " << c.ub(i));
    CHECK(x(i) >= c.lb(i) - tol);
    CHECK(x(i) <= c.ub(i) + tol);
  }
  const Eigen::VectorXd Cx = c.C * x;
  for (int i = 0; i < Cx.size(); ++i) {
    INFO("row " << i << ": " << c.l(i) << " <= " << Cx(i) << " <= " << c.u(i));
    CHECK(Cx(i) >= c.l(i) - tol);
    CHECK(Cx(i) <= c.u(i) + tol);
  }
}

TEST_CASE("a lower level never worsens a higher one (50 random constrained stacks, both back-ends)") {
  std::mt19937 rng(20261213);
  for (int trial = 0; trial < 50; ++trial) {
    INFO("trial " << trial);
    const int num_levels = UniformInt(rng, 2, 4);
    std::vector<LevelData> levels(num_levels);
    for (int k = 0; k < num_levels; ++k) {
      const int num_tasks = UniformInt(rng, 1, 2);
      for (int t = 0; t < num_tasks; ++t) {
        TaskData d;
        const int m = UniformInt(rng, 1, 12);
        const int kind = UniformInt(rng, 0, 3);
        if (kind == 1 && m > 1) {
          // Rank deficient: rank r < m.
          const int r = UniformInt(rng, 1, m - 1);
          d.J = RandomMatrix(rng, m, r) * RandomMatrix(rng, r, kNv);
        } else if (kind == 2 && k > 0) {
          // Rows combined from a higher level's task (target in conflict).
          const TaskData& higher = levels[UniformInt(rng, 0, k - 1)][0];
          d.J = RandomMatrix(rng, m, static_cast<int>(higher.J.rows())) * higher.J;
        } else if (kind == 3 && k > 0) {
          // A selection of dofs (as a postural task): one nonzero per row.
          d.J = Eigen::MatrixXd::Zero(m, kNv);
          for (int i = 0; i < m; ++i) d.J(i, UniformInt(rng, 0, kNv - 1)) = Uniform(rng, 0.5, 2.0);
        } else {
          d.J = RandomMatrix(rng, m, kNv);
        }
        if (k == 0 && trial % 2 == 0) {
          // Columns no row of the level touches (as the feet contacts leave
          // the arms): the stack keeps them as unit vectors of the basis.
          for (int c = 0; c < kNv; ++c) {
            if (UniformInt(rng, 0, 2) == 0) d.J.col(c).setZero();
          }
        }
        d.e = test::RandomVector(m, rng, 3.0);
        d.weight = Uniform(rng, 0.5, 3.0);
        levels[k].push_back(d);
      }
    }
    // Bounds containing 0 from two constraints (intersected), and two-sided
    // (some one-sided) rows feasible at a known x0.
    ConstraintData cd;
    Eigen::VectorXd lb1(kNv), ub1(kNv), lb2(kNv), ub2(kNv);
    for (int i = 0; i < kNv; ++i) {
      lb1(i) = -Uniform(rng, 0.3, 1.5);
      ub1(i) = Uniform(rng, 0.3, 1.5);
      lb2(i) = -Uniform(rng, 0.3, 1.5);
      ub2(i) = Uniform(rng, 0.3, 1.5);
    }
    cd.lb = lb1.cwiseMax(lb2);
    cd.ub = ub1.cwiseMin(ub2);
    Eigen::VectorXd x0(kNv);
    for (int i = 0; i < kNv; ++i) x0(i) = Uniform(rng, 0.5 * cd.lb(i), 0.5 * cd.ub(i));
    const int m_in = UniformInt(rng, 2, 8);
    cd.C = RandomMatrix(rng, m_in, kNv);
    cd.l = cd.C * x0;
    cd.u = cd.C * x0;
    for (int i = 0; i < m_in; ++i) {
      cd.l(i) -= Uniform(rng, 0.05, 0.5);
      cd.u(i) += Uniform(rng, 0.05, 0.5);
    }
    cd.l(0) = -kInf;
    if (m_in > 2) cd.u(1) = kInf;

    Eigen::VectorXd x_ipopt;
    for (const char* back_end : {"ipopt", "active-set"}) {
      INFO(back_end);
      StackOptions options;
      options.solver.back_end = back_end;
      Stack stack(options, kNv);
      AddLevels(stack, levels);
      auto bounds = std::make_unique<ConstantConstraint>("bounds", false, kNv);
      bounds->SetBounds(lb1, ub1);
      auto rows = std::make_unique<ConstantConstraint>("rows", false, kNv);
      rows->SetRows(cd.C, cd.l, cd.u);
      rows->SetBounds(lb2, ub2);
      stack.AddConstraint(std::move(bounds));
      stack.AddConstraint(std::move(rows));

      const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
      REQUIRE(result.status == StackStatus::kSolved);
      REQUIRE(result.x.allFinite());
      CheckFeasible(result.x, cd);
      CheckHierarchy(result, levels);
      // Both back-ends reach the same optimum of every level (x itself may
      // differ along directions that only eps ||x||^2 weighs).
      if (x_ipopt.size() == 0) {
        x_ipopt = result.x;
      } else {
        for (int j = 0; j < num_levels; ++j) {
          INFO("level " << j);
          const double r_ipopt = LevelResidual(levels[j], x_ipopt);
          CHECK(LevelResidual(levels[j], result.x) ==
                Approx(r_ipopt).epsilon(1e-6).margin(1e-6));
        }
      }
    }
  }
}

TEST_CASE("rank-deficient stacks solve: duplicate and combined rows across levels") {
  std::mt19937 rng(7);
  std::vector<LevelData> levels(5);
  TaskData t0{RandomMatrix(rng, 6, kNv), test::RandomVector(6, rng, 2.0)};
  levels[0].push_back(t0);
  // Level 1: three rows of level 0 again, with a conflicting target, plus new rows.
  TaskData dup{t0.J.topRows(3), test::RandomVector(3, rng, 2.0)};
  TaskData t1{RandomMatrix(rng, 4, kNv), test::RandomVector(4, rng, 2.0)};
  levels[1] = {dup, t1};
  // Level 2: combinations of the rows above, and a rank-deficient task.
  Eigen::MatrixXd above(10, kNv);
  above << t0.J, t1.J;
  TaskData combo{RandomMatrix(rng, 5, 10) * above, test::RandomVector(5, rng, 2.0)};
  TaskData lowrank{RandomMatrix(rng, 6, 2) * RandomMatrix(rng, 2, kNv),
                   test::RandomVector(6, rng, 2.0)};
  levels[2] = {combo, lowrank};
  // Level 3: a full-rank task fills the remaining freedom ...
  levels[3].push_back({RandomMatrix(rng, kNv, kNv), test::RandomVector(kNv, rng, 2.0)});
  // ... so level 4 has no freedom left (rank of the rows above = nv).
  levels[4].push_back({RandomMatrix(rng, 3, kNv), test::RandomVector(3, rng, 2.0)});

  for (bool constrained : {false, true}) {
    INFO("constrained " << constrained);
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, levels);
    if (constrained) {
      auto bounds = std::make_unique<ConstantConstraint>("bounds", false, kNv);
      bounds->SetBounds(Eigen::VectorXd::Constant(kNv, -0.5), Eigen::VectorXd::Constant(kNv, 0.5));
      stack.AddConstraint(std::move(bounds));
    }
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kSolved);
    REQUIRE(result.x.allFinite());
    CheckHierarchy(result, levels);
    CHECK(result.levels[1].equality_rank == 6);
    CHECK(result.levels[2].equality_rank == 10);
    CHECK(result.levels[3].equality_rank == 12);
    CHECK(result.levels[4].equality_rank == kNv);
    CHECK((result.levels[4].x - result.levels[3].x).norm() == 0.0);
    if (constrained) CHECK(result.x.cwiseAbs().maxCoeff() <= 0.5 + 1e-6);
    // Level 1's duplicate rows cannot move away from level 0's values.
    CHECK((t0.J.topRows(3) * (result.x - result.levels[0].x)).norm() < 1e-6);
  }
}

TEST_CASE("one level with one task is the regularised least-squares solution") {
  std::mt19937 rng(8);
  TaskData d{RandomMatrix(rng, 12, kNv), test::RandomVector(12, rng, 2.0), 3.0};
  StackOptions options;
  options.regularisation = 1e-3;
  Stack stack(options, kNv);
  AddLevels(stack, {{d}});
  const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
  REQUIRE(result.status == StackStatus::kSolved);
  // Normal equations of w ||J x - e||^2 + eps ||x||^2.
  const Eigen::MatrixXd N =
      d.weight * d.J.transpose() * d.J + 1e-3 * Eigen::MatrixXd::Identity(kNv, kNv);
  const Eigen::VectorXd x_ref = N.ldlt().solve(d.weight * d.J.transpose() * d.e);
  CHECK((result.x - x_ref).norm() <= 1e-6 * (1.0 + x_ref.norm()));
  CHECK(result.levels[0].residual == Approx(LevelResidual({d}, x_ref)).epsilon(1e-6));
  // The timers enclose each other (a consistency check, not a speed limit).
  CHECK(result.levels[0].time_us > 0.0);
  CHECK(result.time_us >= result.levels[0].time_us);
}

TEST_CASE("a relaxable constraint in conflict with the bounds is relaxed") {
  std::mt19937 rng(9);
  LevelData level{{RandomMatrix(rng, 4, kNv), test::RandomVector(4, rng, 0.1)}};
  ConstraintData bounds_data;
  bounds_data.lb = Eigen::VectorXd::Constant(kNv, -1.0);
  bounds_data.ub = Eigen::VectorXd::Constant(kNv, 1.0);
  bounds_data.C.resize(0, kNv);

  SECTION("rows beyond reach: x0 + x1 >= 10 with |x| <= 1") {
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, {level, level});
    auto bounds = std::make_unique<ConstantConstraint>("bounds", false, kNv);
    bounds->SetBounds(bounds_data.lb, bounds_data.ub);
    auto torque = std::make_unique<ConstantConstraint>("torque", true, kNv);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, kNv);
    C(0, 0) = 1.0;
    C(0, 1) = 1.0;
    torque->SetRows(C, Eigen::VectorXd::Constant(1, 10.0), Eigen::VectorXd::Constant(1, kInf));
    stack.AddConstraint(std::move(bounds));
    stack.AddConstraint(std::move(torque));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kRelaxed);
    REQUIRE(result.relaxed_constraints == std::vector<std::string>{"torque"});
    CHECK(result.relaxation_tried);
    REQUIRE(result.x.allFinite());
    CheckFeasible(result.x, bounds_data);
    // The soft task comes first: the violation is as small as the bounds allow.
    CHECK(result.x(0) + result.x(1) == Approx(2.0).margin(1e-6));
    CheckHierarchy(result, {level, level});
  }

  SECTION("bounds in conflict: relaxable lb 2 on x3 against hard ub 1") {
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, {level});
    auto bounds = std::make_unique<ConstantConstraint>("bounds", false, kNv);
    bounds->SetBounds(bounds_data.lb, bounds_data.ub);
    auto torque = std::make_unique<ConstantConstraint>("torque", true, kNv);
    Eigen::VectorXd lb = Eigen::VectorXd::Constant(kNv, -kInf);
    lb(3) = 2.0;
    torque->SetBounds(lb, Eigen::VectorXd::Constant(kNv, kInf));
    stack.AddConstraint(std::move(bounds));
    stack.AddConstraint(std::move(torque));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kRelaxed);
    REQUIRE(result.relaxed_constraints == std::vector<std::string>{"torque"});
    REQUIRE(result.x.allFinite());
    CheckFeasible(result.x, bounds_data);
    CHECK(result.x(3) == Approx(1.0).margin(1e-6));
  }
}

TEST_CASE("relaxation goes by stages: the first stage whose relaxation is feasible is relaxed") {
  std::mt19937 rng(11);
  LevelData level{{RandomMatrix(rng, 4, kNv), test::RandomVector(4, rng, 0.1)}};
  // x3 <= 1 (stage 1, "velocity") against x3 >= 2 (stage 2, "torque").
  auto bound_x3 = [](const std::string& name, int stage, double lb3, double ub3) {
    auto c = std::make_unique<ConstantConstraint>(name, true, kNv);
    c->set_relaxation_stage(stage);
    Eigen::VectorXd lb = Eigen::VectorXd::Constant(kNv, -kInf);
    Eigen::VectorXd ub = Eigen::VectorXd::Constant(kNv, kInf);
    lb(3) = lb3;
    ub(3) = ub3;
    c->SetBounds(lb, ub);
    return c;
  };

  SECTION("stage 1 gives way, stage 2 holds exactly") {
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, {level});
    stack.AddConstraint(bound_x3("velocity", 1, -kInf, 1.0));
    stack.AddConstraint(bound_x3("torque", 2, 2.0, kInf));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kRelaxed);
    CHECK(result.relaxed_constraints == std::vector<std::string>{"velocity"});
    CHECK(result.x(3) >= 2.0 - 1e-9);
  }

  SECTION("the order added does not matter, the stage does") {
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, {level});
    stack.AddConstraint(bound_x3("torque", 2, 2.0, kInf));
    stack.AddConstraint(bound_x3("velocity", 1, -kInf, 1.0));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kRelaxed);
    CHECK(result.relaxed_constraints == std::vector<std::string>{"velocity"});
    CHECK(result.x(3) >= 2.0 - 1e-9);
  }

  SECTION("when stage 1 is not enough, stage 2 alone is relaxed") {
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, {level});
    auto hard = std::make_unique<ConstantConstraint>("hard", false, kNv);
    Eigen::VectorXd ub = Eigen::VectorXd::Constant(kNv, kInf);
    ub(3) = 0.5;
    hard->SetBounds(Eigen::VectorXd::Constant(kNv, -kInf), ub);
    stack.AddConstraint(std::move(hard));
    stack.AddConstraint(bound_x3("velocity", 1, -kInf, 1.0));
    stack.AddConstraint(bound_x3("torque", 2, 2.0, kInf));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kRelaxed);
    CHECK(result.relaxed_constraints == std::vector<std::string>{"torque"});
    CHECK(result.x(3) == Approx(0.5).margin(1e-6));  // the hard bound holds
  }

  SECTION("a stage relaxes its rows by at most their relaxation limit") {
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, {level});
    auto velocity = bound_x3("velocity", 1, -kInf, 1.0);
    velocity->set_relaxation_limit(0.5);  // 1.5 at most: not enough for 2
    stack.AddConstraint(std::move(velocity));
    stack.AddConstraint(bound_x3("torque", 2, 2.0, kInf));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kRelaxed);
    CHECK(result.relaxed_constraints == std::vector<std::string>{"torque"});
    CHECK(result.x(3) == Approx(1.0).margin(1e-6));  // the velocity limit holds
  }
}

TEST_CASE("non-relaxable constraints in conflict give kInfeasible and a finite x") {
  std::mt19937 rng(10);
  LevelData level{{RandomMatrix(rng, 4, kNv), test::RandomVector(4, rng, 1.0)}};

  SECTION("a row beyond the bounds") {
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, {level, level});
    auto bounds = std::make_unique<ConstantConstraint>("bounds", false, kNv);
    bounds->SetBounds(Eigen::VectorXd::Constant(kNv, -1.0), Eigen::VectorXd::Constant(kNv, 1.0));
    auto row = std::make_unique<ConstantConstraint>("row", false, kNv);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, kNv);
    C(0, 0) = 1.0;
    row->SetRows(C, Eigen::VectorXd::Constant(1, 5.0), Eigen::VectorXd::Constant(1, kInf));
    stack.AddConstraint(std::move(bounds));
    stack.AddConstraint(std::move(row));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    CHECK(result.status == StackStatus::kInfeasible);
    CHECK(result.relaxed_constraints.empty());
    CHECK(result.x.allFinite());
    CHECK(result.levels[0].status == SolverStatus::kInfeasible);
    CHECK(result.levels[1].skipped);
  }

  SECTION("two bounds that disagree; a relaxable constraint elsewhere does not help") {
    Stack stack(StackOptions(), kNv);
    AddLevels(stack, {level});
    auto a = std::make_unique<ConstantConstraint>("a", false, kNv);
    Eigen::VectorXd lb = Eigen::VectorXd::Constant(kNv, -kInf);
    lb(5) = 1.0;
    a->SetBounds(lb, Eigen::VectorXd::Constant(kNv, kInf));
    auto b = std::make_unique<ConstantConstraint>("b", false, kNv);
    Eigen::VectorXd ub = Eigen::VectorXd::Constant(kNv, kInf);
    ub(5) = 0.0;
    b->SetBounds(Eigen::VectorXd::Constant(kNv, -kInf), ub);
    auto torque = std::make_unique<ConstantConstraint>("torque", true, kNv);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, kNv);
    C(0, 0) = 1.0;
    torque->SetRows(C, Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0));
    stack.AddConstraint(std::move(a));
    stack.AddConstraint(std::move(b));
    stack.AddConstraint(std::move(torque));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    CHECK(result.status == StackStatus::kInfeasible);
    CHECK(result.x.allFinite());
    CHECK(result.x.norm() == 0.0);  // nothing solved: the zero fallback
    // The normal pass names the variable's bounds: row m_in + 5 with m_in = 1.
    CHECK(result.relaxation_tried);
    CHECK(result.relaxation.status == SolverStatus::kInfeasible);
  }

  SECTION("an iteration limit gives kMaxIter and the finite last iterate") {
    StackOptions options;
    options.solver.max_iterations = 1;
    Stack stack(options, kNv);
    AddLevels(stack, {level});
    auto row = std::make_unique<ConstantConstraint>("row", false, kNv);
    Eigen::MatrixXd C = RandomMatrix(rng, 3, kNv);
    row->SetRows(C, Eigen::VectorXd::Constant(3, 0.5), Eigen::VectorXd::Constant(3, 0.6));
    stack.AddConstraint(std::move(row));
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    CHECK(result.status == StackStatus::kMaxIter);
    CHECK(result.levels[0].status == SolverStatus::kMaxIterations);
    CHECK(result.x.allFinite());
  }
}

TEST_CASE("inactive tasks and constraints are ignored") {
  std::mt19937 rng(11);
  TaskData main{RandomMatrix(rng, 8, kNv), test::RandomVector(8, rng, 1.0)};
  TaskData other{RandomMatrix(rng, 8, kNv), test::RandomVector(8, rng, 1.0)};
  other.active = false;
  TaskData lower{RandomMatrix(rng, kNv, kNv), test::RandomVector(kNv, rng, 1.0)};
  lower.active = false;

  StackOptions options;
  options.regularisation = 1e-3;
  Stack stack(options, kNv);
  AddLevels(stack, {{main, other}, {lower}});
  // An inactive, infeasible constraint.
  auto off = std::make_unique<ConstantConstraint>("off", false, kNv);
  off->SetBounds(Eigen::VectorXd::Constant(kNv, 1.0), Eigen::VectorXd::Constant(kNv, -1.0));
  off->set_active(false);
  stack.AddConstraint(std::move(off));

  const Eigen::MatrixXd N =
      main.J.transpose() * main.J + 1e-3 * Eigen::MatrixXd::Identity(kNv, kNv);
  const Eigen::VectorXd x_ref = N.ldlt().solve(main.J.transpose() * main.e);
  {
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kSolved);
    CHECK((result.x - x_ref).norm() <= 1e-6 * (1.0 + x_ref.norm()));
    CHECK(result.levels[1].residual == 0.0);
  }
  // Switching them on changes the answer, so the check above can fail.
  stack.FindTask("L0T1")->mutable_config().active = true;
  {
    const StackResult& result = stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext());
    REQUIRE(result.status == StackStatus::kSolved);
    CHECK((result.x - x_ref).norm() > 1e-3);
  }
  stack.FindConstraint("off")->set_active(true);
  CHECK(stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext()).status ==
        StackStatus::kInfeasible);
  CHECK(stack.FindTask("nope") == nullptr);
  CHECK(stack.FindConstraint("nope") == nullptr);
}

TEST_CASE("bad input throws with a message") {
  CHECK_THROWS_AS(Stack(StackOptions(), 0), std::invalid_argument);
  StackOptions bad;
  bad.rank_tolerance = 0.0;
  CHECK_THROWS_AS(Stack(bad, kNv), std::invalid_argument);
  Stack stack(StackOptions(), kNv);
  CHECK_THROWS_AS(stack.AddLevel({}), std::invalid_argument);
  // A task of the wrong width.
  std::mt19937 rng(12);
  AddLevels(stack, {{{RandomMatrix(rng, 2, kNv + 1), test::RandomVector(2, rng)}}});
  CHECK_THROWS_AS(stack.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext()),
                  std::invalid_argument);
  // Disabled joints need a robot to be mapped.
  Stack masked(StackOptions(), kNv);
  TaskConfig config;
  config.name = "masked";
  config.disabled_joints = {"x"};
  std::vector<std::unique_ptr<Task>> tasks;
  tasks.push_back(std::make_unique<ConstantTask>(config, RandomMatrix(rng, 2, kNv),
                                                 test::RandomVector(2, rng)));
  masked.AddLevel(std::move(tasks));
  CHECK_THROWS_AS(masked.SolveUpdated(Eigen::VectorXd::Zero(kNv), UnitContext()),
                  std::logic_error);
}

TEST_CASE("Solve(robot) maps disabled joints: a masked joint does not move") {
  auto robot = test::LoadComan(false);
  REQUIRE(robot->nv() == kNv);
  std::mt19937 rng(13);
  robot->Update(test::RandomConfiguration(*robot, rng), Eigen::VectorXd::Zero(kNv));
  const std::string joint = robot->joint_names()[4];
  const int dof = robot->dof_address(4);
  TaskConfig config;
  config.name = "all";
  config.disabled_joints = {joint};
  Stack stack(StackOptions(), kNv);
  std::vector<std::unique_ptr<Task>> tasks;
  // One row per dof: every dof has a target of 1, except that the masked
  // joint cannot serve it.
  tasks.push_back(std::make_unique<ConstantTask>(config, Eigen::MatrixXd::Identity(kNv, kNv),
                                                 Eigen::VectorXd::Ones(kNv)));
  stack.AddLevel(std::move(tasks));
  ControlContext context = UnitContext();
  const StackResult& result = stack.Solve(*robot, context);
  REQUIRE(result.status == StackStatus::kSolved);
  CHECK(std::abs(result.x(dof)) < 1e-6);
  CHECK(result.x(dof == 0 ? 1 : 0) == Approx(1.0).epsilon(1e-4));
}

// Their predictions are reported either way (the torques of a motion
// without the torque limits): an inactive constraint is updated each tick,
// and still adds no rows.
TEST_CASE("Solve(robot) updates inactive constraints too") {
  auto robot = test::LoadComan(false);
  std::mt19937 rng(17);
  robot->Update(test::RandomConfiguration(*robot, rng), Eigen::VectorXd::Zero(kNv));
  Stack stack(StackOptions(), kNv);
  std::vector<std::unique_ptr<Task>> tasks;
  tasks.push_back(MakeTask("t", {Eigen::MatrixXd::Identity(kNv, kNv), Eigen::VectorXd::Ones(kNv)}));
  stack.AddLevel(std::move(tasks));
  auto off = std::make_unique<ConstantConstraint>("off", false, kNv);
  off->SetBounds(Eigen::VectorXd::Constant(kNv, 2.0), Eigen::VectorXd::Constant(kNv, 3.0));
  off->set_active(false);
  const ConstantConstraint* observed = off.get();
  stack.AddConstraint(std::move(off));
  for (int tick = 1; tick <= 3; ++tick) {
    const StackResult& result = stack.Solve(*robot, UnitContext());
    REQUIRE(result.status == StackStatus::kSolved);
    CHECK(observed->updates() == tick);
    CHECK(result.x.isApprox(Eigen::VectorXd::Ones(kNv), 1e-4));
  }
}

}  // namespace
}  // namespace wbc::controllers
