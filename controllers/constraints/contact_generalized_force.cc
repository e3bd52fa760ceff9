#include "controllers/constraints/contact_generalized_force.h"

namespace wbc::controllers {

void ContactGeneralizedForce(const model::RobotModel& robot, const std::vector<int>& frames,
                             const std::vector<model::Vector6d>& w_W,
                             Eigen::Ref<Eigen::VectorXd> tau_c,
                             Eigen::Ref<Eigen::MatrixXd> J_scratch) {
  tau_c.setZero();
  for (size_t c = 0; c < frames.size(); ++c) {
    robot.FrameJacobian(frames[c], J_scratch);
    tau_c.noalias() += J_scratch.transpose() * w_W[c];  // + J^T w: see the header
  }
}

}  // namespace wbc::controllers
