#include "bridge/sensor_state.h"

#include <stdexcept>

#include <Eigen/Geometry>

namespace wbc::bridge {
namespace {

model::BaseEstimator::Config EstimatorConfig(const SensorState::Config& config) {
  model::BaseEstimator::Config out;
  for (const auto& foot : config.feet) out.feet.push_back(foot.sole_frame);
  out.contact_force_N = config.contact_force_N;
  out.velocity_time_constant_s = config.velocity_time_constant_s;
  return out;
}

}  // namespace

SensorState::SensorState(model::RobotModel& robot, const RobotLayout& layout,
                         const Config& config)
    : robot_(robot),
      layout_(layout),
      estimator_(robot, EstimatorConfig(config)),
      orientation_(config.orientation_time_constant_s),
      imu_frame_(robot.FrameIndex(layout.imu_frame)) {
  if (layout_.joint_names != robot.joint_names())
    throw std::invalid_argument(
        "the robot's joints differ from the model's (names or order); the driver must report "
        "the URDF's joints in the URDF's order");
  for (const auto& foot : config.feet) {
    std::size_t k = 0;
    while (k < layout_.ft_frames.size() && layout_.ft_frames[k] != foot.ft_frame) ++k;
    if (k == layout_.ft_frames.size())
      throw std::invalid_argument("foot " + foot.sole_frame + ": the robot has no F/T sensor '" +
                                  foot.ft_frame + "'");
    foot_ft_.push_back(static_cast<int>(k));
  }
  foot_force_N_.assign(config.feet.size(), 0.0);
  q_joints_ = Eigen::VectorXd::Zero(robot.num_joints());
  q_model_ = Eigen::VectorXd::Zero(robot.nq());
  q_model_[3] = 1.0;
}

void SensorState::Init(wbc::robot_state_t* state) const {
  const int n = static_cast<int>(layout_.joint_names.size());
  state->num_joints = n;
  state->joint_name = layout_.joint_names;
  state->q.assign(n, 0.0);
  state->qd.assign(n, 0.0);
  state->tau.assign(n, 0.0);
  state->num_wrenches = static_cast<int>(layout_.ft_frames.size());
  state->wrenches.resize(layout_.ft_frames.size());
  for (std::size_t k = 0; k < layout_.ft_frames.size(); ++k) state->wrenches[k].frame = layout_.ft_frames[k];
}

void SensorState::Fill(const SensorFrame& frame, int64_t seq, wbc::robot_state_t* state) {
  const int n = static_cast<int>(layout_.joint_names.size());
  state->utime = frame.robot_time_us;
  state->seq = seq;
  for (int i = 0; i < n; ++i) {
    state->q[i] = frame.q[i];
    state->qd[i] = frame.qd[i];
    state->tau[i] = frame.tau[i];
    q_joints_[i] = frame.q[i];
  }
  for (std::size_t k = 0; k < layout_.ft_frames.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      state->wrenches[k].force[a] = frame.ft[6 * k + a];
      state->wrenches[k].torque[a] = frame.ft[6 * k + 3 + a];
    }
  }
  // The IMU's mounting in the base, R_BI, from the kinematics at these
  // joint angles (the IMU may sit on any link); then R_WB = R_WI R_BI^T.
  for (int j = 0; j < robot_.num_joints(); ++j) q_model_[robot_.qpos_address(j)] = q_joints_[j];
  robot_.UpdateFramePoses(q_model_);
  const Eigen::Matrix3d R_BI = robot_.FramePose(imu_frame_).rotation();
  const Eigen::Quaterniond R_WI(frame.imu_orientation[0], frame.imu_orientation[1],
                                frame.imu_orientation[2], frame.imu_orientation[3]);
  const Eigen::Quaterniond R_WB_measured(R_WI.normalized().toRotationMatrix() * R_BI.transpose());
  const Eigen::Vector3d w_B =
      R_BI * Eigen::Vector3d(frame.imu_angular_velocity[0], frame.imu_angular_velocity[1],
                             frame.imu_angular_velocity[2]);
  const double dt_s = started_ ? std::max(1e-6, static_cast<double>(frame.robot_time_us -
                                                                      last_time_us_) * 1e-6)
                               : layout_.period_s;
  last_time_us_ = frame.robot_time_us;
  const Eigen::Quaterniond& R_WB = orientation_.Update(w_B, R_WB_measured, dt_s);

  for (std::size_t f = 0; f < foot_ft_.size(); ++f) {
    const double* force = &frame.ft[6 * foot_ft_[f]];
    foot_force_N_[f] = Eigen::Vector3d(force[0], force[1], force[2]).norm();
  }
  if (!started_) {
    estimator_.ResetOnGround(R_WB, q_joints_);
    started_ = true;
  }
  estimator_.Update(R_WB, q_joints_, foot_force_N_, dt_s);

  const Eigen::Vector3d& p = estimator_.position();
  const Eigen::Vector3d& v = estimator_.velocity();
  const Eigen::Quaterniond& R = estimator_.orientation();
  for (int a = 0; a < 3; ++a) {
    state->base_position[a] = p[a];
    state->base_linear_velocity[a] = v[a];
    state->base_angular_velocity[a] = w_B[a];
  }
  state->base_orientation[0] = R.w();
  state->base_orientation[1] = R.x();
  state->base_orientation[2] = R.y();
  state->base_orientation[3] = R.z();
}

}  // namespace wbc::bridge
