#pragma once
// The floating base's pose and velocity without a ground-truth base pose,
// as a robot's hardware side has it: the orientation from the IMU, the
// position from the stance feet's kinematics. A foot in contact (its
// sensor's normal force above a threshold) is taken as still: when it lands,
// its world position is recorded from the estimate; while it stands, the
// base is where the joint angles put it relative to the standing feet
// (their average). The velocity is the position's finite difference through
// a first-order low-pass. With no foot in contact (a jump, a fall) the
// position keeps its last velocity.
//
// Drift comes from feet that slip or roll while counted in contact and from
// the joint encoders' errors; tests/model/base_estimator_test.cc measures it
// on the squat.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/robot_model.h"

namespace wbc::model {

class BaseEstimator {
 public:
  struct Config {
    std::vector<std::string> feet;        // sole frames, one per force sensor reading
    double contact_force_N = 50.0;        // normal force above which a foot stands, > 0
    double velocity_time_constant_s = 0.01;  // of the velocity's low-pass, >= 0
  };

  // `robot` is the estimator's own model (its state is overwritten). Throws
  // std::invalid_argument for an unknown frame or a bad number.
  BaseEstimator(RobotModel& robot, Config config);

  // Starts from a known base position (e.g. the pose the robot was set
  // down in); the feet in contact then are anchored from it.
  void Reset(const Eigen::Vector3d& p_WB);
  // Starts standing on flat ground with no known position (a robot's first
  // measurement): the base at x = y = 0 in orientation R_WB, at the height
  // that puts the lowest foot frame at z = 0. No allocation.
  void ResetOnGround(const Eigen::Quaterniond& R_WB,
                     const Eigen::Ref<const Eigen::VectorXd>& q_joints);

  // One measurement: the IMU's base orientation (base to world), the joint
  // positions (num_joints, URDF order), each foot's normal force (N, along
  // the sole's z), the time step dt_s > 0. No allocation.
  void Update(const Eigen::Quaterniond& R_WB, const Eigen::Ref<const Eigen::VectorXd>& q_joints,
              const std::vector<double>& foot_normal_force_N, double dt_s);

  const Eigen::Vector3d& position() const { return p_WB_; }
  const Eigen::Vector3d& velocity() const { return v_WB_; }
  const Eigen::Quaterniond& orientation() const { return R_WB_; }
  // Whether each foot counted as standing at the last Update.
  const std::vector<char>& in_contact() const { return contact_; }
  // How many feet counted as standing at the last Update.
  int feet_in_contact() const;

 private:
  // robot_ at the base origin in orientation R_WB_ with q_joints.
  void PoseAtOrigin(const Eigen::Quaterniond& R_WB, const Eigen::Ref<const Eigen::VectorXd>& q_joints);

  RobotModel& robot_;
  Config config_;
  std::vector<int> foot_frames_;
  std::vector<char> contact_;
  std::vector<Eigen::Vector3d> anchor_W_;  // a standing foot's world position
  Eigen::VectorXd q_;                      // (nq) base at the origin, R_WB, the joints
  Eigen::Vector3d p_WB_ = Eigen::Vector3d::Zero(), v_WB_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond R_WB_ = Eigen::Quaterniond::Identity();
};

}  // namespace wbc::model
