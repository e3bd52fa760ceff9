#pragma once
// Position of the centre of mass in the world, 3-D (x y z; XY only with
// TaskConfig::indices = [0, 1]).
//
//   e = p_WT - p_WCoM (3),  J = J_WCoM (3 x nv),  Jdot v = CoM bias
//   acceleration (acceleration level only), feed-forward = target velocity.
//
// The target defaults to the CoM at the first Update (e = 0) until
// SetTarget is called; ClearTarget() makes the next Update capture it again.

#include <Eigen/Core>

#include "controllers/tasks/task.h"

namespace wbc::controllers {

class ComTask : public Task {
 public:
  ComTask(TaskConfig task_config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;

  // Target CoM position (m) and velocity (m/s), world frame.
  void SetTarget(const Eigen::Vector3d& p_WT,
                 const Eigen::Vector3d& v_ff = Eigen::Vector3d::Zero());
  void SetTargetAcceleration(const Eigen::Vector3d& a_ff);  // m/s^2
  void ClearTarget() { target_set_ = false; }

  const Eigen::Vector3d& target() const { return p_WT_; }
  const Eigen::Vector3d& position() const { return p_WCoM_; }  // at the last Update

 private:
  bool target_set_ = false;
  Eigen::Vector3d p_WT_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WCoM_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ff_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ff_target_ = Eigen::Vector3d::Zero();
};

}  // namespace wbc::controllers
