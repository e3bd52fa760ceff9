#pragma once
// Measured kinematics from a WBC_STATE message: builds MuJoCo's q (nq) and
// v (nv) from robot_state_t, updates the robot model, and gives the
// measured poses the runner evaluates (tracked tasks' distal frames in their
// base frames, foot frames in the world).
//
//   q = [base_position (3), base_orientation w x y z (4), joints at
//        qpos_address(j)],  v = [base linear velocity (world, 3), base angular
//        velocity (base frame, 3), joint rates at dof_address(j)]

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/robot_model.h"
#include "scenario/scenario_config.h"
#include "wbc/robot_state_t.hpp"

namespace wbc::scenario {

class StateKinematics {
 public:
  // robot must outlive this object. Throws std::invalid_argument (from the
  // model) naming an unknown frame.
  StateKinematics(model::RobotModel* robot, const std::vector<TrackedTask>& tasks,
                  const std::vector<std::string>& foot_frames);

  // Checks that the state carries exactly the model's joints in its order
  // (URDF order). Throws std::runtime_error listing the first difference:
  // a different order is an error, never silently reordered.
  void CheckJointNames(const wbc::robot_state_t& state) const;

  // Updates the model from the state. Precondition: CheckJointNames passed
  // for a state with the same names.
  void Update(const wbc::robot_state_t& state);

  // X_BD of tracked task i (distal frame in the task's base frame) and the
  // world position of foot frame f, at the last Update.
  Eigen::Isometry3d TaskPose(int i) const;
  Eigen::Vector3d FootPosition(int f) const;

  const Eigen::VectorXd& q() const { return q_; }  // (nq x 1)
  const Eigen::VectorXd& v() const { return v_; }  // (nv x 1)

 private:
  model::RobotModel* robot_;
  std::vector<int> distal_, base_;  // frame indices, base -1 = world
  std::vector<int> feet_;
  Eigen::VectorXd q_, v_;
};

}  // namespace wbc::scenario
