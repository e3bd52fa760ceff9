#include "controllers/constraints/contact_wrenches.h"

#include <stdexcept>

#include "controllers/constraints/contact_generalized_force.h"

namespace wbc::controllers {

ContactWrenches::ContactWrenches(const model::RobotModel& robot, std::vector<std::string> frames,
                                 double alpha)
    : names_(std::move(frames)), alpha_(alpha) {
  if (!(alpha_ > 0.0 && alpha_ <= 1.0)) {
    throw std::invalid_argument("contact wrench filter: alpha must be in (0, 1], got " +
                                std::to_string(alpha_));
  }
  for (const auto& name : names_) frames_.push_back(robot.FrameIndex(name));
  w_S_.assign(frames_.size(), model::Vector6d::Zero());
  w_W_.assign(frames_.size(), model::Vector6d::Zero());
  has_measurement_.assign(frames_.size(), false);
  tau_c_ = Eigen::VectorXd::Zero(robot.nv());
  J_ = Eigen::MatrixXd::Zero(6, robot.nv());
}

int ContactWrenches::Index(const std::string& frame) const {
  for (std::size_t c = 0; c < names_.size(); ++c) {
    if (names_[c] == frame) return static_cast<int>(c);
  }
  return -1;
}

void ContactWrenches::SetMeasured(int contact, const Eigen::Vector3d& force_S,
                                  const Eigen::Vector3d& torque_S) {
  model::Vector6d w;
  w << force_S, torque_S;
  if (!has_measurement_[contact]) {
    w_S_[contact] = w;
    has_measurement_[contact] = true;
  } else {
    w_S_[contact] += alpha_ * (w - w_S_[contact]);
  }
}

void ContactWrenches::Reset() {
  for (std::size_t c = 0; c < w_S_.size(); ++c) {
    w_S_[c].setZero();
    has_measurement_[c] = false;
  }
}

void ContactWrenches::Update(const model::RobotModel& robot) {
  for (std::size_t c = 0; c < frames_.size(); ++c) {
    const Eigen::Matrix3d R_WS = robot.FramePose(frames_[c]).linear();
    w_W_[c].head<3>() = R_WS * w_S_[c].head<3>();
    w_W_[c].tail<3>() = R_WS * w_S_[c].tail<3>();
  }
  ContactGeneralizedForce(robot, frames_, w_W_, tau_c_, J_);
}

}  // namespace wbc::controllers
