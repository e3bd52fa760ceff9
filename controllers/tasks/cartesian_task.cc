#include "controllers/tasks/cartesian_task.h"

#include <stdexcept>

#include "controllers/tasks/pose_error.h"

namespace wbc::controllers {

CartesianTask::CartesianTask(TaskConfig task_config, Config config,
                             const model::RobotModel& robot)
    : Task(std::move(task_config), 6),
      cfg_(std::move(config)),
      distal_(robot.FrameIndex(cfg_.distal_link)),
      base_(cfg_.base_link.empty() || cfg_.base_link == "world" ? -1
                                                                 : robot.FrameIndex(cfg_.base_link)) {
  if (base_ == distal_) {
    throw std::invalid_argument("Cartesian task '" + name() + "': distal_link and base_link are both '" +
                                cfg_.distal_link + "'; choose another base_link (or world)");
  }
  const int nv = robot.nv();
  J_ = Eigen::MatrixXd::Zero(6, nv);
  J_D_ = Eigen::MatrixXd::Zero(6, nv);
  J_B_ = Eigen::MatrixXd::Zero(6, nv);
  tmp_ = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nv);
}

void CartesianTask::SetTarget(const Eigen::Isometry3d& X_BT, const model::Vector6d& twist_ff) {
  X_BT_ = X_BT;
  twist_ff_ = twist_ff;
  target_set_ = true;
}

void CartesianTask::SetTargetAcceleration(const model::Vector6d& acceleration_ff) {
  acc_ff_ = acceleration_ff;
}

void CartesianTask::Update(const model::RobotModel& robot, const ControlContext& context) {
  const bool acceleration = context.level == ControlLevel::kAcceleration;
  const Eigen::Isometry3d X_WD = robot.FramePose(distal_);
  robot.FrameJacobian(distal_, J_D_);
  if (base_ < 0) {
    X_BD_ = X_WD;
    J_ = J_D_;
    if (acceleration) Jdot_v_ = robot.FrameBiasAcceleration(distal_);
  } else {
    const Eigen::Isometry3d X_WB = robot.FramePose(base_);
    robot.FrameJacobian(base_, J_B_);
    const Eigen::Matrix3d R_BW = X_WB.linear().transpose();
    const Eigen::Vector3d r = X_WD.translation() - X_WB.translation();
    X_BD_ = X_WB.inverse() * X_WD;
    // Linear rows: R_BW (J_D,lin - J_B,lin + [r]_x J_B,ang).
    tmp_ = J_D_.topRows<3>() - J_B_.topRows<3>();
    tmp_.noalias() += Skew(r).lazyProduct(J_B_.bottomRows<3>());
    J_.topRows<3>().noalias() = R_BW.lazyProduct(tmp_);
    // Angular rows: R_BW (J_D,ang - J_B,ang).
    tmp_ = J_D_.bottomRows<3>() - J_B_.bottomRows<3>();
    J_.bottomRows<3>().noalias() = R_BW.lazyProduct(tmp_);
    if (acceleration) {
      const Eigen::VectorXd& v = robot.v();
      model::Vector6d V_D, V_B;
      V_D.noalias() = J_D_ * v;
      V_B.noalias() = J_B_ * v;
      const model::Vector6d A_D = robot.FrameBiasAcceleration(distal_);
      const model::Vector6d A_B = robot.FrameBiasAcceleration(base_);
      const Eigen::Vector3d w_B = V_B.tail<3>();
      const Eigen::Vector3d lin = A_D.head<3>() - A_B.head<3>() - A_B.tail<3>().cross(r) -
                                  2.0 * w_B.cross(V_D.head<3>() - V_B.head<3>()) +
                                  w_B.cross(w_B.cross(r));
      const Eigen::Vector3d ang = A_D.tail<3>() - A_B.tail<3>() - w_B.cross(V_D.tail<3>());
      Jdot_v_.head<3>() = R_BW * lin;
      Jdot_v_.tail<3>() = R_BW * ang;
    }
  }
  if (!acceleration) Jdot_v_.setZero();
  if (!target_set_) {
    X_BT_ = X_BD_;
    twist_ff_.setZero();
    target_set_ = true;
  }
  e_ = PoseError(X_BT_, X_BD_);
  xdot_ff_ = twist_ff_;
  a_ff_ = acc_ff_;
}

}  // namespace wbc::controllers
