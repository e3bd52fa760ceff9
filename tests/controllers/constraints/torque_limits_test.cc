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

TorqueLimits::Config FeetConfig(double sigma) {
  TorqueLimits::Config config;
  config.sigma = sigma;
  config.contacts = kFeet;
  config.limits = {{"legs", 20.0}};
  return config;
}

void Apply(TorqueLimits& limits, RobotModel& robot, const State& s, const ControlContext& context) {
  robot.Update(s.q, s.qd);
  for (size_t c = 0; c < kFeet.size(); ++c) limits.SetMeasuredWrench(kFeet[c], s.force_S[c], s.torque_S[c]);
  limits.Update(robot, context);
}

TEST_CASE("predicted torques equal MuJoCo's inverse dynamics minus the wrench term",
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
  config = FeetConfig(0.0);
  CHECK_THROWS_AS(TorqueLimits("t", config, *robot), std::invalid_argument);
  CHECK(limits.relaxable());
}

TEST_CASE("the wrench filter is the exponential moving average of eq. (9)", "[constraints][torque]") {
  auto robot = test::LoadComan();
  TorqueLimits::Config config = FeetConfig(1.0);
  config.alpha = 0.9;
  TorqueLimits limits("torque_limits", config, *robot);
  std::mt19937 rng(22);
  Vector6d expected = Vector6d::Zero();
  for (int k = 0; k < 20; ++k) {
    const Vector6d w = Vector6d(test::RandomVector(6, rng, 100.0));
    limits.SetMeasuredWrench("r_leg_ft", w.head<3>(), w.tail<3>());
    expected = k == 0 ? w : Vector6d(expected + 0.9 * (w - expected));
    CHECK((limits.filtered_wrench(1) - expected).cwiseAbs().maxCoeff() < 1e-12);
  }
  // A step is approached monotonically, never overshot (unlike the literal
  // reading of the printed eq. 9).
  limits.ResetFilter();
  limits.SetMeasuredWrench(0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  double previous = 0.0;
  for (int k = 0; k < 10; ++k) {
    limits.SetMeasuredWrench(0, Eigen::Vector3d(0, 0, 100), Eigen::Vector3d::Zero());
    const double fz = limits.filtered_wrench(0)[2];
    CHECK(fz > previous);
    CHECK(fz <= 100.0);
    previous = fz;
  }
  CHECK(previous == Approx(100.0).epsilon(1e-8));
  CHECK_THROWS_AS(limits.SetMeasuredWrench("l_sole", Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
                  std::invalid_argument);
}

// min ||J x - b||^2 + eps ||x||^2 for a random Cartesian target, with or
// without the torque rows.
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
  }
  SolverOptions options;
  options.tolerance = 1e-10;
  options.max_iterations = 500;
  auto solver = MakeQpSolver(options);
  const QpSolution& solution = solver->Solve(problem);
  REQUIRE(solution.status == SolverStatus::kSolved);
  return solution.x;
}

TEST_CASE("QP solutions under the torque constraint imply torques within the bounds",
          "[constraints][torque]") {
  auto robot = test::LoadComan();
  InverseDynamics reference(*robot);
  std::mt19937 rng(23);
  const int frame = robot->FrameIndex("l_wrist");
  Eigen::MatrixXd J(6, robot->nv());
  int active_trials = 0;
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    const ControlContext context{0.001, level};
    const double sigma = level == ControlLevel::kVelocity ? 0.85 : 1.0;
    for (int trial = 0; trial < 50; ++trial) {
      const State s = RandomState(*robot, rng);
      TorqueLimits limits("torque_limits", FeetConfig(sigma), *robot);
      Apply(limits, *robot, s, context);
      robot->FrameJacobian(frame, J);
      // A hand twist (velocity level) or acceleration far beyond what 20 N m
      // at the legs allows in one millisecond.
      const Eigen::VectorXd b = level == ControlLevel::kVelocity
                                    ? Eigen::VectorXd(J * s.qd + test::RandomVector(6, rng, 0.5))
                                    : Eigen::VectorXd(test::RandomVector(6, rng, 200.0));
      const Eigen::VectorXd x = SolveWithTask(*robot, J, b, &limits);
      const Eigen::VectorXd qdd =
          level == ControlLevel::kVelocity ? Eigen::VectorXd((x - s.qd) / context.dt_s) : x;
      const Eigen::VectorXd tau = reference.Torques(s, qdd);
      // The bounds on the implied torque: eq. (8) solved for
      // tau = (M x - M qd)/dT - D, i.e. sigma (D + tau_lim) - D + (sigma - 1) M qd / dT
      // at velocity level; exactly tau_lim at acceleration level (sigma = 1).
      const Eigen::VectorXd tau_zero_motion = reference.Torques(s, Eigen::VectorXd::Zero(robot->nv()));
      Eigen::VectorXd lo(robot->num_joints()), hi(robot->num_joints());
      bool active = false;
      for (int j = 0; j < robot->num_joints(); ++j) {
        // -D_j = (h - J^T w)_j = tau at qdd = 0.
        const double D = -tau_zero_motion[j];
        const double Mqd = robot->mass_matrix().row(robot->dof_address(j)).dot(s.qd);
        const double qd_term =
            level == ControlLevel::kVelocity ? (sigma - 1.0) * Mqd / context.dt_s : 0.0;
        lo[j] = sigma * (D + limits.tau_min()[j]) - D + qd_term;
        hi[j] = sigma * (D + limits.tau_max()[j]) - D + qd_term;
        CHECK(tau[j] >= lo[j] - 1e-6);
        CHECK(tau[j] <= hi[j] + 1e-6);
        active = active || tau[j] < lo[j] + 1e-3 || tau[j] > hi[j] - 1e-3;
      }
      if (level == ControlLevel::kAcceleration) {
        CHECK((tau - limits.tau_min()).minCoeff() >= -1e-6);
        CHECK((limits.tau_max() - tau).minCoeff() >= -1e-6);
      }
      active_trials += active ? 1 : 0;
      // The constraint's own prediction agrees.
      Eigen::VectorXd predicted(robot->num_joints());
      limits.PredictedTorques(x, predicted);
      CHECK((predicted - tau).cwiseAbs().maxCoeff() < 1e-6 * std::max(1.0, tau.cwiseAbs().maxCoeff()));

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
  // The targets were chosen to need more than the limits: most trials end
  // on a bound.
  CHECK(active_trials > 50);
}

}  // namespace
}  // namespace wbc::controllers
