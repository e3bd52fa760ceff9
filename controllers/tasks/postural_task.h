#pragma once
// Joint posture of the actuated joints (URDF order), num_joints-D.
//
//   e_j = q_T,j - q_j,  J = S (num_joints x nv) selecting each joint's dof
//   column (the floating base is free), Jdot v = 0, feed-forward = target
//   joint velocity.
//
// The target defaults to the posture at the first Update (e = 0) until a
// target is set; ClearTarget() makes the next Update capture it again.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/tasks/task.h"

namespace wbc::controllers {

class PosturalTask : public Task {
 public:
  PosturalTask(TaskConfig task_config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;

  // Target of every joint (num_joints, rad, URDF order) and optional target
  // velocity (num_joints, rad/s; empty: zero). Throws std::invalid_argument
  // on a size mismatch.
  void SetTarget(const Eigen::Ref<const Eigen::VectorXd>& q_target,
                 const Eigen::Ref<const Eigen::VectorXd>& qd_ff = Eigen::VectorXd());
  // Target of one joint by URDF name (rad); the others keep their target
  // (captured from the current posture first if none was set). Throws
  // std::invalid_argument listing the joints for an unknown name.
  void SetJointTarget(const model::RobotModel& robot, const std::string& joint, double q_rad);
  void ClearTarget() { target_set_ = false; }

  const Eigen::VectorXd& target() const { return q_target_; }  // (num_joints)

 private:
  void CaptureTarget(const model::RobotModel& robot);

  bool target_set_ = false;
  Eigen::VectorXd q_target_, qd_ff_;  // (num_joints)
  std::vector<int> qpos_;             // qpos address of each joint
};

}  // namespace wbc::controllers
