#include "bridge/emulator/sensor_model.h"

#include <mujoco/mujoco.h>

#include <stdexcept>

namespace wbc::bridge::emulator {
namespace {

int SensorAddress(const sim::SimScene& scene, const std::string& name, int dimension) {
  const mjModel* m = scene.model();
  const int id = mj_name2id(m, mjOBJ_SENSOR, name.c_str());
  if (id < 0 || m->sensor_dim[id] != dimension)
    throw std::runtime_error(scene.mjcf_path() + ": no " + std::to_string(dimension) +
                             "-D sensor '" + name + "' (the IMU's; see --imu-frame)");
  return m->sensor_adr[id];
}

// q * exp(r): q (w x y z) turned by the rotation vector r (rad) in its own frame.
void Rotate(const double* q, const double* r, double* out) {
  const double angle = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  double d[4] = {1.0, 0.0, 0.0, 0.0};
  if (angle > 0.0) {
    const double s = std::sin(0.5 * angle) / angle;
    d[0] = std::cos(0.5 * angle);
    for (int a = 0; a < 3; ++a) d[1 + a] = s * r[a];
  }
  mju_mulQuat(out, q, d);
}

}  // namespace

SensorModel::SensorModel(const sim::SimScene& scene, const std::string& imu_frame,
                         const SensorNoise& noise, uint64_t seed)
    : scene_(scene),
      noise_(noise),
      source_(seed),
      quat_address_(SensorAddress(scene, imu_frame + "_quat", 4)),
      gyro_address_(SensorAddress(scene, imu_frame + "_gyro", 3)),
      accelerometer_address_(SensorAddress(scene, imu_frame + "_accelerometer", 3)) {}

void SensorModel::Measure(const wbc::robot_state_t& truth, SensorFrame* frame) noexcept {
  frame->seq = truth.seq;
  frame->robot_time_us = truth.utime;
  const std::size_t n = frame->q.size();
  for (std::size_t i = 0; i < n; ++i) {
    frame->q[i] = Quantize(source_.Apply(noise_.encoder, truth.q[i]), noise_.encoder_step_rad);
    frame->qd[i] = source_.Apply(noise_.joint_velocity, truth.qd[i]);
    frame->tau[i] = source_.Apply(noise_.joint_torque, truth.tau[i]);
  }
  for (std::size_t k = 0; k < frame->ft.size() / 6; ++k) {
    for (int a = 0; a < 3; ++a) {
      frame->ft[6 * k + a] = source_.Apply(noise_.ft_force, truth.wrenches[k].force[a]);
      frame->ft[6 * k + 3 + a] = source_.Apply(noise_.ft_torque, truth.wrenches[k].torque[a]);
    }
  }
  const double* sensordata = scene_.data()->sensordata;
  double error[3];
  for (double& e : error) e = source_.Apply(noise_.imu_orientation, 0.0);
  Rotate(sensordata + quat_address_, error, frame->imu_orientation);
  for (int a = 0; a < 3; ++a) {
    frame->imu_angular_velocity[a] = source_.Apply(noise_.imu_gyro, sensordata[gyro_address_ + a]);
    frame->imu_linear_acceleration[a] =
        source_.Apply(noise_.imu_accelerometer, sensordata[accelerometer_address_ + a]);
  }
}

}  // namespace wbc::bridge::emulator
