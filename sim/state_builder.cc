#include "sim/state_builder.h"

#include <mujoco/mujoco.h>

namespace wbc::sim {

void InitRobotState(const SimScene& scene, wbc::robot_state_t* msg) {
  const int n = scene.num_joints();
  msg->num_joints = n;
  msg->joint_name = scene.joint_names();
  msg->q.assign(n, 0.0);
  msg->qd.assign(n, 0.0);
  msg->tau.assign(n, 0.0);
  const auto& sensors = scene.force_torque_sensors();
  msg->num_wrenches = static_cast<int32_t>(sensors.size());
  msg->wrenches.resize(sensors.size());
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    msg->wrenches[k].frame = sensors[k].frame;
    for (int a = 0; a < 3; ++a) {
      msg->wrenches[k].force[a] = 0.0;
      msg->wrenches[k].torque[a] = 0.0;
    }
  }
}

void FillRobotState(const SimScene& scene, int64_t seq,
                    wbc::robot_state_t* msg) noexcept {
  const mjModel* m = scene.model();
  const mjData* d = scene.data();
  msg->utime = scene.time_us();
  msg->seq = seq;
  scene.ReadJointState(msg->q.data(), msg->qd.data());
  scene.ReadAppliedTorque(msg->tau.data());
  const int base_q = m->jnt_qposadr[0];
  const int base_v = m->jnt_dofadr[0];
  for (int a = 0; a < 3; ++a) {
    msg->base_position[a] = d->qpos[base_q + a];
    msg->base_linear_velocity[a] = d->qvel[base_v + a];
    msg->base_angular_velocity[a] = d->qvel[base_v + 3 + a];
  }
  for (int a = 0; a < 4; ++a) msg->base_orientation[a] = d->qpos[base_q + 3 + a];
  const auto& sensors = scene.force_torque_sensors();
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    for (int a = 0; a < 3; ++a) {
      msg->wrenches[k].force[a] = -d->sensordata[sensors[k].force_address + a];
      msg->wrenches[k].torque[a] = -d->sensordata[sensors[k].torque_address + a];
    }
  }
}

}  // namespace wbc::sim
