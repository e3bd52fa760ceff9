#include "model/rigid_contact_dynamics.h"

namespace wbc::model {

RigidContactDynamics::RigidContactDynamics(const RobotModel& robot, std::vector<int> frames)
    : frames_(std::move(frames)) {
  const int nv = robot.nv();
  const int m = 6 * static_cast<int>(frames_.size());
  J_.setZero(m, nv);
  J_frame_.setZero(6, nv);
  Jdot_v_.setZero(m);
  MinvJt_.setZero(nv, m);
  K_.setZero(m, m);
  K_llt_ = Eigen::LLT<Eigen::MatrixXd>(m);
  lambda_.setZero(m);
}

bool RigidContactDynamics::Prepare(const RobotModel& robot) {
  if (frames_.empty()) return true;
  for (std::size_t c = 0; c < frames_.size(); ++c) {
    robot.FrameJacobian(frames_[c], J_frame_);
    J_.middleRows(6 * c, 6) = J_frame_;
    Jdot_v_.segment<6>(6 * c) = robot.FrameBiasAcceleration(frames_[c]);
  }
  MinvJt_ = J_.transpose();
  robot.SolveMassMatrix(MinvJt_);
  K_.noalias() = J_ * MinvJt_;
  K_llt_.compute(K_);
  return K_llt_.info() == Eigen::Success;
}

void RigidContactDynamics::Acceleration(const RobotModel& robot,
                                        const Eigen::Ref<const Eigen::VectorXd>& f,
                                        Eigen::Ref<Eigen::VectorXd> qdd) {
  Solve(robot, f, true, qdd);
}

void RigidContactDynamics::Response(const RobotModel& robot,
                                    const Eigen::Ref<const Eigen::VectorXd>& df,
                                    Eigen::Ref<Eigen::VectorXd> dqdd) {
  Solve(robot, df, false, dqdd);
}

void RigidContactDynamics::Solve(const RobotModel& robot, const Eigen::Ref<const Eigen::VectorXd>& f,
                                 bool with_bias, Eigen::Ref<Eigen::VectorXd> qdd) {
  qdd = f;
  robot.SolveMassMatrix(qdd);
  if (frames_.empty()) return;
  lambda_.noalias() = J_ * qdd;
  if (with_bias) lambda_ += Jdot_v_;
  K_llt_.solveInPlace(lambda_);
  qdd.noalias() -= MinvJt_ * lambda_;
}

}  // namespace wbc::model
