// BaseEstimator against the simulator's ground truth on the recorded squat
// (bench/squat_recording.h: the real controller and physics in one process):
// the orientation as an ideal IMU gives it, the joints and the feet's
// forces as measured; the drift of the estimated base position and velocity.

#include "model/base_estimator.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "bench/squat_recording.h"
#include "tests/support/coman.h"

namespace wbc::model {
namespace {

// The state's joint positions (URDF order) and the base quaternion.
Eigen::VectorXd Joints(const RobotModel& robot, const Eigen::VectorXd& q) {
  Eigen::VectorXd out(robot.num_joints());
  for (int j = 0; j < robot.num_joints(); ++j) out[j] = q[robot.qpos_address(j)];
  return out;
}

TEST_CASE("the base estimated from the IMU and the standing feet follows the squat's ground truth",
          "[model][estimator]") {
  const auto files = bench::ComanFiles::FromDataDir(WBC_SOURCE_DIR);
  const std::string stack = std::string(WBC_SOURCE_DIR) + "/controllers/config/coman_squat.yaml";
  const bench::SquatRecording recording = bench::RecordSquat(files, stack, bench::kSquatTicks);
  auto robot = test::LoadComan(false);
  BaseEstimator::Config config;
  config.feet = {"l_sole", "r_sole"};
  BaseEstimator estimator(*robot, config);
  const auto& first = recording.states.front().q;
  estimator.Reset(first.head<3>());
  double worst_position = 0.0, worst_velocity = 0.0, final_position = 0.0;
  int single_support = 0;
  long first_single = -1;
  std::vector<double> forces(2);
  const double dt = 0.001;
  for (std::size_t k = 0; k < recording.states.size(); ++k) {
    const auto& s = recording.states[k];
    for (const auto& w : s.wrenches) {
      if (w.frame == "l_leg_ft") forces[0] = w.force_S.norm();
      if (w.frame == "r_leg_ft") forces[1] = w.force_S.norm();
    }
    const Eigen::Quaterniond R(s.q[3], s.q[4], s.q[5], s.q[6]);
    estimator.Update(R, Joints(*robot, s.q), forces, dt);
    const double e_p = (estimator.position() - s.q.head<3>()).norm();
    worst_position = std::max(worst_position, e_p);
    final_position = e_p;
    if (k > 20) worst_velocity = std::max(worst_velocity, (estimator.velocity() - s.v.head<3>()).norm());
    single_support += !(estimator.in_contact()[0] && estimator.in_contact()[1]);
    if (!(estimator.in_contact()[0] && estimator.in_contact()[1]) && first_single < 0) first_single = k;
  }
  WARN("base estimator on the squat: worst position error " << worst_position << " m, at the end "
       << final_position << " m; worst velocity error " << worst_velocity << " m/s; "
       << single_support << " ticks without both feet counted standing (first " << first_single << ")");
  CHECK(single_support <= 5);  // the first ticks only: the robot starts on unloaded feet
  CHECK(worst_position < 0.005);
  CHECK(worst_velocity < 0.05);
}

TEST_CASE("with no foot standing the estimate coasts at its last velocity", "[model][estimator]") {
  auto robot = test::LoadComan(false);
  BaseEstimator::Config config;
  config.feet = {"l_sole", "r_sole"};
  BaseEstimator estimator(*robot, config);
  estimator.Reset(Eigen::Vector3d(0, 0, 0.5));
  const Eigen::VectorXd joints = Eigen::VectorXd::Zero(robot->num_joints());
  const Eigen::Quaterniond upright = Eigen::Quaterniond::Identity();
  estimator.Update(upright, joints, {300.0, 300.0}, 0.001);
  CHECK(estimator.position().isApprox(Eigen::Vector3d(0, 0, 0.5)));
  estimator.Update(upright, joints, {0.0, 0.0}, 0.001);  // airborne: nothing anchors it
  CHECK(estimator.position().isApprox(Eigen::Vector3d(0, 0, 0.5)));
  CHECK_FALSE(estimator.in_contact()[0]);
  CHECK_THROWS_AS(BaseEstimator(*robot, BaseEstimator::Config{{"l_sole"}, 0.0, 0.01}),
                  std::invalid_argument);
}

}  // namespace
}  // namespace wbc::model
