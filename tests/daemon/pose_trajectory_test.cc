// PoseTrajectory: a straight line at constant rate, its twist its derivative.

#include "daemon/pose_trajectory.h"

#include <catch2/catch.hpp>

namespace wbc::daemon {
namespace {

TEST_CASE("a pose trajectory is a straight line whose twist is its derivative", "[daemon]") {
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  start.translation() = Eigen::Vector3d(0.1, -0.18, 0.5);
  Eigen::Isometry3d goal = start;
  goal.translation().z() -= 0.18;
  goal.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const PoseTrajectory trajectory(start, goal, 2.0, 1.5);

  CHECK(trajectory.Pose(1.0).isApprox(start));
  CHECK(trajectory.Pose(3.5).isApprox(goal));
  CHECK(trajectory.Pose(10.0).isApprox(goal));
  CHECK(trajectory.Finished(3.5));
  CHECK_FALSE(trajectory.Finished(3.4));
  const Eigen::Vector3d mid = trajectory.Pose(2.75).translation();
  CHECK((mid - 0.5 * (start.translation() + goal.translation())).norm() < 1e-12);

  const double h = 1e-6;
  for (double t : {2.1, 2.9, 3.4}) {
    const auto twist = trajectory.Twist(t);
    const Eigen::Vector3d v_fd =
        (trajectory.Pose(t + h).translation() - trajectory.Pose(t - h).translation()) / (2 * h);
    const Eigen::AngleAxisd dR(trajectory.Pose(t + h).linear() *
                               trajectory.Pose(t - h).linear().transpose());
    CHECK((twist.head<3>() - v_fd).norm() < 1e-6);
    CHECK((twist.tail<3>() - dR.axis() * dR.angle() / (2 * h)).norm() < 1e-6);
  }
  CHECK(trajectory.Twist(1.0).isZero());
  CHECK(trajectory.Twist(4.0).isZero());
}

TEST_CASE("a zero-duration trajectory jumps to its goal at its start", "[daemon]") {
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.translation() = Eigen::Vector3d(1, 2, 3);
  const PoseTrajectory trajectory(Eigen::Isometry3d::Identity(), goal, 1.0, 0.0);
  CHECK(trajectory.Pose(0.5).isApprox(Eigen::Isometry3d::Identity()));
  CHECK(trajectory.Pose(1.0).isApprox(goal));
  CHECK(trajectory.Twist(1.0).isZero());
}

}  // namespace
}  // namespace wbc::daemon
