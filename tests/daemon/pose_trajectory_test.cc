// PoseTrajectory: a straight line and a slerp timed by a profile, its twist
// and acceleration the derivatives of its pose.

#include "daemon/pose_trajectory.h"

#include <catch2/catch.hpp>

namespace wbc::daemon {
namespace {

struct Ends {
  Ends() {
    start.translation() = Eigen::Vector3d(0.1, -0.18, 0.5);
    goal = start;
    goal.translation() += Eigen::Vector3d(0.02, 0.03, -0.18);
    goal.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  }
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
};

// The twist from central differences of the pose at t: [v; w], w in the
// poses' frame (R(t + h) R(t - h)^T = exp(2 h [w]_x)).
PoseTrajectory::Vector6d TwistByDifferences(const PoseTrajectory& trajectory, double t, double h) {
  PoseTrajectory::Vector6d twist;
  const Eigen::Isometry3d after = trajectory.Pose(t + h);
  const Eigen::Isometry3d before = trajectory.Pose(t - h);
  twist.head<3>() = (after.translation() - before.translation()) / (2 * h);
  const Eigen::AngleAxisd dR(after.linear() * before.linear().transpose());
  twist.tail<3>() = dR.axis() * dR.angle() / (2 * h);
  return twist;
}

TEST_CASE("a linear pose trajectory is a straight line whose twist is its derivative", "[daemon]") {
  const Ends e;
  const PoseTrajectory trajectory(e.start, e.goal, 2.0, 1.5);
  CHECK(trajectory.profile() == TrajectoryProfile::kLinear);  // the default
  CHECK(trajectory.end_s() == 3.5);

  CHECK(trajectory.Pose(1.0).isApprox(e.start));
  CHECK(trajectory.Pose(3.5).isApprox(e.goal));
  CHECK(trajectory.Pose(10.0).isApprox(e.goal));
  const Eigen::Vector3d mid = trajectory.Pose(2.75).translation();
  CHECK((mid - 0.5 * (e.start.translation() + e.goal.translation())).norm() < 1e-12);

  for (double t : {2.1, 2.9, 3.4}) {
    INFO("t = " << t);
    CHECK((trajectory.Twist(t) - TwistByDifferences(trajectory, t, 1e-6)).norm() < 1e-6);
    CHECK(trajectory.Acceleration(t).isZero());
  }
  // The closed interval: at both ends the twist is the constant rate.
  const PoseTrajectory::Vector6d rate = trajectory.Twist(2.75);
  CHECK(rate.head<3>().isApprox((e.goal.translation() - e.start.translation()) / 1.5));
  CHECK(trajectory.Twist(2.0) == rate);
  CHECK(trajectory.Twist(3.5) == rate);
  CHECK(trajectory.Twist(1.0).isZero());
  CHECK(trajectory.Twist(3.5 + 1e-9).isZero());
  CHECK(trajectory.Twist(4.0).isZero());
}

TEST_CASE("a minimum-jerk pose trajectory: derivatives, ends at rest, the same path",
          "[daemon]") {
  const Ends e;
  const double t0 = 1.0, T = 0.8;
  const PoseTrajectory jerk(e.start, e.goal, t0, T, TrajectoryProfile::kMinimumJerk);
  const PoseTrajectory linear(e.start, e.goal, t0, T);
  CHECK(jerk.Pose(t0).isApprox(e.start));
  CHECK(jerk.Pose(t0 + T).isApprox(e.goal));
  CHECK(jerk.Pose(t0 + 0.5 * T).isApprox(linear.Pose(t0 + 0.5 * T), 1e-12));  // s(1/2) = 1/2
  // At rest at both ends (exactly: s' and s'' vanish there).
  for (double t : {t0, t0 + T}) {
    CHECK(jerk.Twist(t).isZero());
    CHECK(jerk.Acceleration(t).isZero());
  }
  // The peak rate at mid-way, 15/8 of the linear one.
  CHECK(jerk.Twist(t0 + 0.5 * T).isApprox(1.875 * linear.Twist(t0 + 0.5 * T)));

  const double h = 1e-6;
  for (double t : {t0 + 0.01, t0 + 0.13, t0 + 0.4, t0 + 0.61, t0 + T - 0.02}) {
    INFO("t = " << t);
    CHECK((jerk.Twist(t) - TwistByDifferences(jerk, t, h)).norm() < 1e-6);
    const PoseTrajectory::Vector6d acceleration_fd = (jerk.Twist(t + h) - jerk.Twist(t - h)) / (2 * h);
    CHECK((jerk.Acceleration(t) - acceleration_fd).norm() < 1e-5);
    // The same straight line: the position lies on the segment.
    const Eigen::Vector3d d = e.goal.translation() - e.start.translation();
    const Eigen::Vector3d p = jerk.Pose(t).translation() - e.start.translation();
    CHECK((p - p.dot(d) / d.squaredNorm() * d).norm() < 1e-12);
  }
  // The pose is continuous at the ends (a sample just inside is next to the
  // end pose).
  CHECK(jerk.Pose(t0 + 1e-4).isApprox(e.start, 1e-9));
  CHECK(jerk.Pose(t0 + T - 1e-4).isApprox(e.goal, 1e-9));
}

TEST_CASE("a zero-duration trajectory jumps to its goal at its start", "[daemon]") {
  Eigen::Isometry3d goal = Eigen::Isometry3d::Identity();
  goal.translation() = Eigen::Vector3d(1, 2, 3);
  for (TrajectoryProfile profile : {TrajectoryProfile::kLinear, TrajectoryProfile::kMinimumJerk}) {
    const PoseTrajectory trajectory(Eigen::Isometry3d::Identity(), goal, 1.0, 0.0, profile);
    CHECK(trajectory.Pose(0.5).isApprox(Eigen::Isometry3d::Identity()));
    CHECK(trajectory.Pose(1.0).isApprox(goal));
    CHECK(trajectory.Twist(1.0).isZero());
    CHECK(trajectory.Acceleration(1.0).isZero());
  }
}

}  // namespace
}  // namespace wbc::daemon
