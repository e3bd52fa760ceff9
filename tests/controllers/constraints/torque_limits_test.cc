// The robot dynamics constraint (TorqueLimits) against MuJoCo's inverse
// dynamics, and the torques implied by QP solutions under it.

#include "controllers/constraints/torque_limits.h"

#include <memory>
#include <random>

#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "controllers/solvers/qp_solver.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

using model::RobotModel;
using model::Vector6d;

const std::vector<std::string> kFeet = {"l_leg_ft", "r_leg_ft"};

// A random state near home: joints within +-0.2 rad of it, the base within
// a few cm and degrees, random velocities.
struct State {
  Eigen::VectorXd q, qd;
  std::vector<Eigen::Vector3d> force_S, torque_S;  // per foot sensor
};

State RandomState(const RobotModel& robot, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.q = robot.Keyframe("home");
  for (int i = 0; i < 3; ++i) s.q[i] += 0.03 * u(rng);
  Eigen::Quaterniond quat(s.q[3], s.q[4], s.q[5], s.q[6]);
  quat = quat * Eigen::AngleAxisd(0.1 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
  s.q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  for (int j = 0; j < robot.num_joints(); ++j) {
    const auto& lim = robot.description().joints[j].limits;
    double& qj = s.q[robot.qpos_address(j)];
    qj = std::clamp(qj + 0.2 * u(rng), lim.lower, lim.upper);
  }
  s.qd = test::RandomVector(robot.nv(), rng, 0.5);
  for (size_t c = 0; c < kFeet.size(); ++c) {
    // Roughly half the weight each, plus disturbances.
    s.force_S.emplace_back(30 * u(rng), 30 * u(rng), 150 + 50 * u(rng));
    s.torque_S.emplace_back(5 * u(rng), 5 * u(rng), 2 * u(rng));
  }
  return s;
}

// Independent reference: tau = (qfrc_inverse - sum J^T w)_actuated with
// MuJoCo's mj_inverse (contacts and limits disabled) and mj_applyFT for the
// wrenches, rotated to world with MuJoCo's own site frames.
class InverseDynamics {
 public:
  explicit InverseDynamics(const RobotModel& robot) : robot_(robot) {
    m_ = mj_copyModel(nullptr, robot.mj_model());
    m_->opt.disableflags |= mjDSBL_CONSTRAINT;
    d_ = mj_makeData(m_);
  }
  ~InverseDynamics() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  Eigen::VectorXd Torques(const State& s, const Eigen::VectorXd& qdd) {
    const int nv = m_->nv;
    Eigen::Map<Eigen::VectorXd>(d_->qpos, m_->nq) = s.q;
    Eigen::Map<Eigen::VectorXd>(d_->qvel, nv) = s.qd;
    Eigen::Map<Eigen::VectorXd>(d_->qacc, nv) = qdd;
    mj_inverse(m_, d_);
    Eigen::VectorXd qfrc = Eigen::Map<Eigen::VectorXd>(d_->qfrc_inverse, nv);
    Eigen::VectorXd ext = Eigen::VectorXd::Zero(nv);
    for (size_t c = 0; c < kFeet.size(); ++c) {
      const int site = mj_name2id(m_, mjOBJ_SITE, kFeet[c].c_str());
      REQUIRE(site >= 0);
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d_->site_xmat + 9 * site);
      Eigen::Vector3d f = R * s.force_S[c], t = R * s.torque_S[c];
      mj_applyFT(m_, d_, f.data(), t.data(), d_->site_xpos + 3 * site, m_->site_bodyid[site],
                 ext.data());
    }
    qfrc -= ext;  // tau = M qdd + h - sum J^T w
    Eigen::VectorXd tau(robot_.num_joints());
    for (int j = 0; j < robot_.num_joints(); ++j) tau[j] = qfrc[robot_.dof_address(j)];
    return tau;
  }

 private:
  const RobotModel& robot_;
  mjModel* m_;
  mjData* d_;
};

TorqueLimits::Config FeetConfig(double sigma, TorquePrediction prediction = TorquePrediction::kDynamics,
                                TorqueForm form = TorqueForm::kTighten) {
  TorqueLimits::Config config;
  config.prediction = prediction;
  config.form = form;
  config.sigma = sigma;
  config.static_gain = 0.0;
  config.contacts = kFeet;
  config.limits = {{"legs", 20.0}};
  return config;
}

void Apply(TorqueLimits& limits, RobotModel& robot, const State& s, const ControlContext& context) {
  robot.Update(s.q, s.qd);
  for (size_t c = 0; c < kFeet.size(); ++c) limits.SetMeasuredWrench(kFeet[c], s.force_S[c], s.torque_S[c]);
  limits.SetMeasuredJointState(s.q, s.qd, Eigen::VectorXd(), 0.0);
  limits.Update(robot, context);
}

// min ||J x - b||^2 + eps ||x||^2 for a random Cartesian target under the
// constraint's rows and bounds (or none).
Eigen::VectorXd SolveWithTask(const RobotModel& robot, const Eigen::MatrixXd& J,
                              const Eigen::VectorXd& b, const TorqueLimits* limits) {
  const int nv = robot.nv();
  QpProblem problem;
  const int m = limits ? static_cast<int>(limits->C().rows()) : 0;
  problem.Resize(nv, 0, m);
  problem.H = J.transpose() * J + 1e-6 * Eigen::MatrixXd::Identity(nv, nv);
  problem.g = -J.transpose() * b;
  if (limits) {
    problem.C = limits->C();
    problem.l = limits->l();
    problem.u = limits->u();
    problem.lb = limits->lb();
    problem.ub = limits->ub();
  }
  SolverOptions options;
  options.tolerance = 1e-10;
  options.max_iterations = 500;
  auto solver = MakeQpSolver(options);
  const QpSolution& solution = solver->Solve(problem);
  REQUIRE(solution.status == SolverStatus::kSolved);
  return solution.x;
}

TEST_CASE("the dynamics prediction equals MuJoCo's inverse dynamics minus the wrench term",
          "[constraints][torque]") {
  auto robot = test::LoadComan();
  InverseDynamics reference(*robot);
  std::mt19937 rng(21);
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    const ControlContext context{0.001, level};
    for (int trial = 0; trial < 50; ++trial) {
      TorqueLimits limits("torque_limits", FeetConfig(0.85), *robot);
      const State s = RandomState(*robot, rng);
      Apply(limits, *robot, s, context);
      const Eigen::VectorXd x = s.qd + test::RandomVector(robot->nv(), rng, 0.01);
      const Eigen::VectorXd qdd = level == ControlLevel::kVelocity
                                      ? Eigen::VectorXd((x - s.qd) / context.dt_s)
                                      : x;
      Eigen::VectorXd tau(robot->num_joints());
      limits.PredictedTorques(x, tau);
      const Eigen::VectorXd tau_ref = reference.Torques(s, qdd);
      INFO("trial " << trial);
      CHECK((tau - tau_ref).cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, tau_ref.cwiseAbs().maxCoeff()));
    }
  }
}

// The per-tick input through the stack: the context's Measurements, its
// wrench frames in an order of their own and with a frame the constraint
// does not use, give the rows the setters give.
TEST_CASE("the constraint reads the context's measurements as it reads its setters",
          "[constraints][torque]") {
  auto robot = test::LoadComan();
  std::mt19937 rng(21);
  for (const TorquePrediction prediction : {TorquePrediction::kDynamics, TorquePrediction::kServo}) {
    TorqueLimits by_setters("torque", FeetConfig(0.85, prediction), *robot);
    TorqueLimits by_context("torque", FeetConfig(0.85, prediction), *robot);
    Measurements m;
    m.wrench_frames = {"l_arm_ft", "r_leg_ft", "l_leg_ft"};
    m.wrenches.assign(3, Vector6d::Zero());
    m.wrench_measured = {0, 1, 1};
    ControlContext with_measurements;
    with_measurements.measured = &m;
    for (int tick = 0; tick < 3; ++tick) {
      const State s = RandomState(*robot, rng);
      Apply(by_setters, *robot, s, ControlContext());
      m.wrenches[2] << s.force_S[0], s.torque_S[0];
      m.wrenches[1] << s.force_S[1], s.torque_S[1];
      m.q = s.q;
      m.v = s.qd;
      m.has_joint_state = true;
      by_context.Update(*robot, with_measurements);
      INFO("prediction " << static_cast<int>(prediction) << ", tick " << tick);
      CHECK(by_context.C() == by_setters.C());
      CHECK(by_context.l() == by_setters.l());
      CHECK(by_context.u() == by_setters.u());
      CHECK(by_context.lb() == by_setters.lb());
      CHECK(by_context.ub() == by_setters.ub());
    }
  }
  TorqueLimits limits("torque", FeetConfig(0.85), *robot);
  Measurements without_feet;
  without_feet.wrench_frames = {"l_leg_ft"};
  without_feet.wrenches.assign(1, Vector6d::Zero());
  without_feet.wrench_measured = {1};
  ControlContext context;
  context.measured = &without_feet;
  robot->Update(robot->Keyframe("home"), Eigen::VectorXd::Zero(robot->nv()));
  CHECK_THROWS_WITH(limits.Update(*robot, context),
                    Catch::Contains("contact 'r_leg_ft' is not among the measured frames: l_leg_ft"));
}

TEST_CASE("torque limits default to the URDF effort and are overridden by group and joint",
          "[constraints][torque]") {
  auto robot = test::LoadComan();
  TorqueLimits::Config config = FeetConfig(1.0);
  config.limits = {{"legs", 20.0}, {"LKneeSag", 30.0}};
  TorqueLimits limits("torque_limits", config, *robot);
  const auto& legs = robot->description().GroupJoints("legs");
  REQUIRE(legs.size() == 12);
  for (int j = 0; j < robot->num_joints(); ++j) {
    const std::string& name = robot->joint_names()[j];
    double expected = robot->description().joints[j].limits.effort;
    if (std::find(legs.begin(), legs.end(), name) != legs.end()) expected = 20.0;
    if (name == "LKneeSag") expected = 30.0;
    CHECK(limits.tau_max()[j] == expected);
    CHECK(limits.tau_min()[j] == -expected);
  }
  limits.SetLimit(*robot, "arms", 7.0);
  CHECK(limits.tau_max()[robot->description().JointIndex("LElbj")] == 7.0);
  CHECK_THROWS_WITH(limits.SetLimit(*robot, "leggs", 1.0),
                    Catch::Contains("leggs") && Catch::Contains("LKneeSag") && Catch::Contains("legs"));
  CHECK_THROWS_AS(limits.SetLimit(*robot, "legs", -1.0), std::invalid_argument);
  config.contacts = {"l_foot_ft"};
  CHECK_THROWS_WITH(TorqueLimits("t", config, *robot), Catch::Contains("l_leg_ft"));
  CHECK_THROWS_AS(TorqueLimits("t", FeetConfig(0.0), *robot), std::invalid_argument);
  CHECK_THROWS_WITH(TorqueLimits("t", FeetConfig(0.9, TorquePrediction::kServo, TorqueForm::kPaper), *robot),
                    Catch::Contains("needs prediction dynamics"));
  config = FeetConfig(1.0);
  config.static_gain = 1.5;
  CHECK_THROWS_WITH(TorqueLimits("t", config, *robot), Catch::Contains("static_gain"));
  CHECK(limits.relaxation_stage() == 2);  // after the velocity limits
}

// The property the constraint promises: for every sigma in (0, 1], a
// solution that meets its rows implies torques inside the nominal limits,
// whatever the state, velocities and wrenches; sigma only tightens.
TEST_CASE("with form tighten the torques allowed lie inside the limits for every sigma",
          "[constraints][torque]") {
  auto robot = test::LoadComan();
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int frame = robot->FrameIndex("l_wrist");
  Eigen::MatrixXd J(6, robot->nv());
  const int n = robot->num_joints();
  int binding = 0;
  for (TorquePrediction prediction : {TorquePrediction::kServo, TorquePrediction::kDynamics}) {
    for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
      const ControlContext context{0.001, level};
      for (int trial = 0; trial < 40; ++trial) {
        const double sigma = std::max(1e-3, unit(rng));
        const State s = RandomState(*robot, rng);
        TorqueLimits limits("torque_limits", FeetConfig(sigma, prediction), *robot);
        Apply(limits, *robot, s, context);
        INFO(ToString(prediction) << ", trial " << trial << ", sigma " << sigma);
        for (int j = 0; j < n; ++j) {
          // A joint relaxed to hold its posture is the one exception, reported.
          if (limits.relaxed(j)) continue;
          CHECK(limits.bound_min()[j] >= limits.tau_min()[j]);
          CHECK(limits.bound_max()[j] <= limits.tau_max()[j]);
          CHECK(limits.bound_max()[j] - limits.bound_min()[j] ==
                Approx(sigma * (limits.tau_max()[j] - limits.tau_min()[j])));
        }
        robot->FrameJacobian(frame, J);
        const Eigen::VectorXd b = level == ControlLevel::kVelocity
                                      ? Eigen::VectorXd(J * s.qd + test::RandomVector(6, rng, 2.0))
                                      : Eigen::VectorXd(test::RandomVector(6, rng, 500.0));
        const Eigen::VectorXd x = SolveWithTask(*robot, J, b, &limits);
        Eigen::VectorXd tau(n);
        limits.PredictedTorques(x, tau);
        for (int j = 0; j < n; ++j) {
          if (limits.relaxed(j)) continue;
          const double tol = 1e-6 * std::max(1.0, std::abs(limits.tau_max()[j]));
          CHECK(tau[j] >= limits.bound_min()[j] - tol);
          CHECK(tau[j] <= limits.bound_max()[j] + tol);
          binding += tau[j] < limits.bound_min()[j] + 1e-3 || tau[j] > limits.bound_max()[j] - 1e-3;
        }
      }
    }
  }
  // The targets need more than the limits: rows bind.
  CHECK(binding > 100);
}

TEST_CASE("form paper is eq. 8 as printed, and at 1 ms its bounds leave the limits",
          "[constraints][torque]") {
  auto robot = test::LoadComan();
  InverseDynamics reference(*robot);
  std::mt19937 rng(25);
  const ControlContext context{0.001, ControlLevel::kVelocity};
  const double sigma = 0.85;
  int outside = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const State s = RandomState(*robot, rng);
    TorqueLimits limits("torque_limits", FeetConfig(sigma, TorquePrediction::kDynamics, TorqueForm::kPaper),
                        *robot);
    Apply(limits, *robot, s, context);
    const Eigen::VectorXd tau_zero_motion = reference.Torques(s, Eigen::VectorXd::Zero(robot->nv()));
    for (int j = 0; j < robot->num_joints(); ++j) {
      if (limits.relaxed(j)) continue;
      // sigma (dT (D + tau_lim) + M qd) <= M x, with tau = (M x - M qd)/dT - D:
      // tau >= sigma tau_lim - (1 - sigma)(D + M qd / dT), D = -tau(qdd = 0).
      const double D = -tau_zero_motion[j];
      const double Mqd = robot->mass_matrix().row(robot->dof_address(j)).dot(s.qd);
      const double shift = (1.0 - sigma) * (D + Mqd / context.dt_s);
      CHECK(limits.bound_min()[j] == Approx(sigma * limits.tau_min()[j] - shift).margin(1e-6));
      CHECK(limits.bound_max()[j] == Approx(sigma * limits.tau_max()[j] - shift).margin(1e-6));
      outside += limits.bound_min()[j] < limits.tau_min()[j] || limits.bound_max()[j] > limits.tau_max()[j];
    }
  }
  // The (1 - sigma) M qd / dT term moves the bounds beyond the limits.
  CHECK(outside > 30);
}

TEST_CASE("QP solutions under the dynamics rows imply MuJoCo's torques within the bounds",
          "[constraints][torque]") {
  auto robot = test::LoadComan();
  InverseDynamics reference(*robot);
  std::mt19937 rng(23);
  const int frame = robot->FrameIndex("l_wrist");
  Eigen::MatrixXd J(6, robot->nv());
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    const ControlContext context{0.001, level};
    for (int trial = 0; trial < 30; ++trial) {
      const State s = RandomState(*robot, rng);
      TorqueLimits limits("torque_limits", FeetConfig(0.85), *robot);
      Apply(limits, *robot, s, context);
      robot->FrameJacobian(frame, J);
      const Eigen::VectorXd b = level == ControlLevel::kVelocity
                                    ? Eigen::VectorXd(J * s.qd + test::RandomVector(6, rng, 0.5))
                                    : Eigen::VectorXd(test::RandomVector(6, rng, 200.0));
      const Eigen::VectorXd x = SolveWithTask(*robot, J, b, &limits);
      const Eigen::VectorXd qdd =
          level == ControlLevel::kVelocity ? Eigen::VectorXd((x - s.qd) / context.dt_s) : x;
      const Eigen::VectorXd tau = reference.Torques(s, qdd);
      for (int j = 0; j < robot->num_joints(); ++j) {
        CHECK(tau[j] >= limits.bound_min()[j] - 1e-6);
        CHECK(tau[j] <= limits.bound_max()[j] + 1e-6);
      }
      // Loose limits: the constraint is inactive and the solution is the
      // unconstrained one.
      TorqueLimits::Config loose = FeetConfig(1.0);
      loose.limits = {{"chains", 1e7}};
      TorqueLimits loose_limits("loose", loose, *robot);
      Apply(loose_limits, *robot, s, context);
      const Eigen::VectorXd x_loose = SolveWithTask(*robot, J, b, &loose_limits);
      const Eigen::MatrixXd H = J.transpose() * J + 1e-6 * Eigen::MatrixXd::Identity(robot->nv(), robot->nv());
      const Eigen::VectorXd x_free = H.ldlt().solve(J.transpose() * b);
      CHECK((x_loose - x_free).cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, x_free.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("a joint that cannot hold its posture within its bounds is relaxed to hold it",
          "[constraints][torque]") {
  auto robot = test::LoadComan();
  // Standing at home, each ankle carrying half the weight: the knees need a
  // few N m to hold the crouch.
  State s;
  s.q = robot->Keyframe("home");
  s.qd = Eigen::VectorXd::Zero(robot->nv());
  for (size_t c = 0; c < kFeet.size(); ++c) {
    s.force_S.emplace_back(0, 0, 0.5 * robot->total_mass() * 9.81);
    s.torque_S.emplace_back(0, 0, 0);
  }
  TorqueLimits::Config config = FeetConfig(1.0, TorquePrediction::kServo);
  config.static_gain = 0.1;
  TorqueLimits probe("probe", config, *robot);
  const ControlContext context{0.001, ControlLevel::kVelocity};
  Apply(probe, *robot, s, context);
  const int knee = robot->description().JointIndex("LKneeSag");
  const double hold = probe.static_torque()[knee];
  REQUIRE(std::abs(hold) > 2.0);
  CHECK_FALSE(probe.relaxed(knee));

  config.limits = {{"legs", 20.0}, {"LKneeSag", 0.5 * std::abs(hold)}};
  TorqueLimits limits("torque_limits", config, *robot);
  Apply(limits, *robot, s, context);
  REQUIRE(limits.relaxed(knee));
  // Widened to hold (plus a reserve of 20 % of it and 5 % of the bound), not dropped.
  const double reserve = 0.2 * std::abs(hold) + 0.05 * limits.tau_max()[knee];
  CHECK(std::min(limits.bound_min()[knee], -limits.bound_max()[knee]) ==
        Approx(-std::abs(hold) - reserve).margin(1e-9));
  std::vector<TorqueRowState> states;
  limits.RowStates(s.qd, 1e-4, states);
  CHECK(states[knee] == TorqueRowState::kRelaxed);
  CHECK(states[robot->description().JointIndex("RHipLat")] != TorqueRowState::kRelaxed);
  // Its static row forbids making it worse: zero on the exceeded side.
  const int row = knee;  // servo prediction: C holds the static rows only
  CHECK((hold > 0 ? limits.u()[row] : limits.l()[row]) == 0.0);
}

}  // namespace
}  // namespace wbc::controllers
