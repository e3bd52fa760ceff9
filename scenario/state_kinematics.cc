#include "scenario/state_kinematics.h"

#include <stdexcept>

namespace wbc::scenario {

StateKinematics::StateKinematics(model::RobotModel* robot, const std::vector<TrackedTask>& tasks,
                                 const std::vector<std::string>& foot_frames)
    : robot_(robot), q_(Eigen::VectorXd::Zero(robot->nq())), v_(Eigen::VectorXd::Zero(robot->nv())) {
  if (robot->nq() != robot->num_joints() + 7 || robot->nv() != robot->num_joints() + 6)
    throw std::invalid_argument(
        "StateKinematics: the model must have a floating base (nq = joints + 7); got nq = " +
        std::to_string(robot->nq()));
  for (const auto& t : tasks) {
    distal_.push_back(robot->FrameIndex(t.distal_frame));
    base_.push_back(t.base_frame == "world" ? -1 : robot->FrameIndex(t.base_frame));
  }
  for (const auto& f : foot_frames) feet_.push_back(robot->FrameIndex(f));
  q_[3] = 1.0;
}

void StateKinematics::CheckJointNames(const wbc::robot_state_t& state) const {
  const auto& names = robot_->joint_names();
  if (state.num_joints != static_cast<int32_t>(names.size()) ||
      state.joint_name.size() != names.size() || state.q.size() != names.size() ||
      state.qd.size() != names.size() || state.tau.size() != names.size())
    throw std::runtime_error("WBC_STATE has " + std::to_string(state.num_joints) +
                             " joints, the model has " + std::to_string(names.size()) +
                             "; run the sim with the same robot (--mjcf)");
  for (std::size_t j = 0; j < names.size(); ++j)
    if (state.joint_name[j] != names[j])
      throw std::runtime_error("WBC_STATE joint " + std::to_string(j) + " is '" +
                               state.joint_name[j] + "', the model's is '" + names[j] +
                               "'; the state must list the URDF joints in URDF order");
}

void StateKinematics::Update(const wbc::robot_state_t& state) {
  for (int i = 0; i < 3; ++i) {
    q_[i] = state.base_position[i];
    v_[i] = state.base_linear_velocity[i];
    v_[3 + i] = state.base_angular_velocity[i];
  }
  for (int i = 0; i < 4; ++i) q_[3 + i] = state.base_orientation[i];
  for (int j = 0; j < robot_->num_joints(); ++j) {
    q_[robot_->qpos_address(j)] = state.q[static_cast<std::size_t>(j)];
    v_[robot_->dof_address(j)] = state.qd[static_cast<std::size_t>(j)];
  }
  robot_->Update(q_, v_);
}

Eigen::Isometry3d StateKinematics::TaskPose(int i) const {
  const Eigen::Isometry3d X_WD = robot_->FramePose(distal_.at(static_cast<std::size_t>(i)));
  const int base = base_.at(static_cast<std::size_t>(i));
  if (base < 0) return X_WD;
  return robot_->FramePose(base).inverse() * X_WD;
}

Eigen::Vector3d StateKinematics::FootPosition(int f) const {
  return robot_->FramePose(feet_.at(static_cast<std::size_t>(f))).translation();
}

}  // namespace wbc::scenario
