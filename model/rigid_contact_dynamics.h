#pragma once
// Forward dynamics with some frames held still (rigid contacts): for a
// generalised force f (nv), the acceleration
//
//   qdd = M^-1 (f + J^T lambda),  J qdd + Jdot v = 0
//   =>  lambda = -(J M^-1 J^T)^-1 (J M^-1 f + Jdot v)
//
// with J (6k x nv) the stacked world-aligned Jacobians of the k frames
// (RobotModel::FrameJacobian) and Jdot v their bias accelerations, at the
// state of the robot's last Update. lambda is the contact wrench the
// environment applies (project sign: M qdd + h = S^T tau + J^T lambda, so
// f = S^T tau - h). Without frames, qdd = M^-1 f.

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "model/robot_model.h"

namespace wbc::model {

class RigidContactDynamics {
 public:
  // `frames`: RobotModel frame indices held still. Sizes every buffer.
  RigidContactDynamics(const RobotModel& robot, std::vector<int> frames);

  // Factorises for the robot's last Update; call before Acceleration.
  // Returns false when J M^-1 J^T is singular (redundant contacts). No
  // allocation.
  bool Prepare(const RobotModel& robot);
  // qdd (nv) for the generalised force f (nv). Precondition: Prepare
  // returned true for the current state. No allocation.
  void Acceleration(const RobotModel& robot, const Eigen::Ref<const Eigen::VectorXd>& f,
                    Eigen::Ref<Eigen::VectorXd> qdd);
  // The change of qdd (nv) that a change of force df (nv) causes, the held
  // frames' accelerations unchanged (J dqdd = 0): Acceleration without h and
  // Jdot v. Same precondition. No allocation.
  void Response(const RobotModel& robot, const Eigen::Ref<const Eigen::VectorXd>& df,
                Eigen::Ref<Eigen::VectorXd> dqdd);

 private:
  void Solve(const RobotModel& robot, const Eigen::Ref<const Eigen::VectorXd>& f, bool with_bias,
             Eigen::Ref<Eigen::VectorXd> qdd);

  std::vector<int> frames_;
  Eigen::MatrixXd J_;        // (6k x nv)
  Eigen::MatrixXd J_frame_;  // (6 x nv) scratch
  Eigen::VectorXd Jdot_v_;   // (6k)
  Eigen::MatrixXd MinvJt_;   // (nv x 6k)
  Eigen::MatrixXd K_;        // J M^-1 J^T (6k x 6k)
  Eigen::LLT<Eigen::MatrixXd> K_llt_;
  Eigen::VectorXd lambda_;   // (6k) scratch
};

}  // namespace wbc::model
