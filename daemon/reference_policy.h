#pragma once
// What a WBC_REFERENCE may ask of the daemon's stack, checked before it is
// applied, against the stack file's `references` bounds
// (controllers::ReferenceLimits); each check returns "" or one line saying
// why the reference is refused. A well-formed reference can still be wrong
// (a hand sent 1 m away, a gain that makes a task jump, a foot contact
// switched off), and the robot would follow it; these bounds make such a
// reference a refusal that the status reports instead.
//
//  - Targets. A Cartesian task's target position (when the task controls a
//    position row; an orientation-only task's position is not used) must
//    lie within the reach of the task's chain (model/frame_reach.h) plus
//    workspace_margin_m: from its base frame's origin for a task with a
//    base link; for a world task, from every active contact's frame (the
//    feet stay where they are, so the target must be reachable from each).
//    And it must be at most max_target_step_m from the task's current
//    target. Both need the robot's pose: before the first tick of a
//    session a target is refused.
//  - Gains within [lambda_min, lambda_max] and a weight within weight_ratio
//    of the task's weight in the file. Torque limits within
//    [min_torque_limit_nm, max_torque_limit_factor times the joint's effort]
//    (every joint of a group).
//    Posture targets within the joint's limits.
//  - Switching off a Contact task or a TorqueLimits constraint only when
//    the file's may_deactivate names it; switching anything on is allowed.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/config/stack_loader.h"
#include "controllers/tasks/cartesian_task.h"
#include "model/robot_model.h"

namespace wbc::daemon {

class ReferencePolicy {
 public:
  // robot and stack must outlive the policy.
  ReferencePolicy(const model::RobotModel& robot, const controllers::LoadedStack& stack);

  // p_goal: the target position, in the task's base frame (finite).
  // has_pose: the task's pose and the contacts' are of the current session
  // (the controller has ticked on it).
  std::string CheckTarget(const controllers::CartesianTask& task, const Eigen::Vector3d& p_goal,
                          bool has_pose) const;
  std::string CheckGains(const std::string& task, double lambda, double weight) const;
  std::string CheckTorqueLimit(const std::string& joint_or_group, double tau_nm) const;
  std::string CheckPostureTarget(const std::string& joint, double q_rad) const;
  std::string CheckActivation(const std::string& name, bool active) const;

 private:
  // A frame the target must be reachable from, and the reach.
  struct Anchor {
    int frame;     // robot frame
    double reach;  // m, FrameReach to the task's distal frame
    const controllers::Task* contact;  // its Contact task (nullptr: a base link)
  };
  struct TargetBounds {
    bool positions = false;  // the task controls a position row
    std::vector<Anchor> anchors;
  };

  const model::RobotModel& robot_;
  const controllers::LoadedStack& stack_;
  const controllers::ReferenceLimits& limits_;
  std::map<const controllers::CartesianTask*, TargetBounds> targets_;
  std::map<std::string, double> file_weights_;  // task -> weight as loaded
};

}  // namespace wbc::daemon
