#pragma once
// Pose of a distal frame D relative to a base frame B ("world" or any frame
// of the robot), 6-D with rows [position (3); orientation (3)], both in B's
// axes. Row subsets (e.g. position only, orientation only) are chosen with
// TaskConfig::indices, applied by BuildTaskRows.
//
//   error       e = [p_BT - p_BD; log(R_BT R_BD^T)]          (6)
//   Jacobian    [v_BD; w_BD] = J v, the velocity of D relative to B, in B:
//               J = blkdiag(R_WB^T, R_WB^T) [J_D,lin - J_B,lin + [r]_x J_B,ang;
//                                            J_D,ang - J_B,ang],  r = p_WD - p_WB
//               (world base: J = J_WD)                           (6 x nv)
//   Jdot v      (acceleration level only), with qdd = 0:
//               lin = R_WB^T (a_D - a_B - alpha_B x r - 2 w_B x (v_D - v_B)
//                             + w_B x (w_B x r))
//               ang = R_WB^T (alpha_D - alpha_B - w_B x w_D)
//               from RobotModel::FrameBiasAcceleration of D and B.
//   feed-forward: the target twist (B's axes) and target acceleration.
//
// The target X_BT defaults to the pose at the first Update (e = 0) until
// SetTarget is called; ClearTarget() makes the next Update capture it again.

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "controllers/tasks/task.h"

namespace wbc::controllers {

class CartesianTask : public Task {
 public:
  struct Config {
    std::string distal_link;           // frame D, a RobotModel frame name
    std::string base_link = "world";   // frame B: "world" or a frame name
  };

  // Throws std::invalid_argument (from RobotModel::FrameIndex, listing the
  // frames) for an unknown frame, or if distal and base are the same frame.
  CartesianTask(TaskConfig task_config, Config config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;

  // Target pose of D in B and feed-forward twist [v; w] of D relative to B,
  // in B's axes (m/s, rad/s).
  void SetTarget(const Eigen::Isometry3d& X_BT,
                 const model::Vector6d& twist_ff = model::Vector6d::Zero());
  // Feed-forward acceleration (acceleration level), B's axes; zero by default.
  void SetTargetAcceleration(const model::Vector6d& acceleration_ff);
  void ClearTarget() { target_set_ = false; }
  bool has_target() const { return target_set_; }

  const Eigen::Isometry3d& target() const { return X_BT_; }
  const Eigen::Isometry3d& pose() const { return X_BD_; }  // X_BD at the last Update
  const Config& cartesian_config() const { return cfg_; }
  bool world_base() const { return base_ < 0; }

 private:
  Config cfg_;
  int distal_;
  int base_;  // -1: world
  bool target_set_ = false;
  Eigen::Isometry3d X_BT_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_BD_ = Eigen::Isometry3d::Identity();
  model::Vector6d twist_ff_ = model::Vector6d::Zero();
  model::Vector6d acc_ff_ = model::Vector6d::Zero();
  Eigen::MatrixXd J_D_, J_B_;  // (6 x nv) scratch
  Eigen::Matrix<double, 3, Eigen::Dynamic> tmp_;  // (3 x nv) scratch
};

}  // namespace wbc::controllers
