#include "sim/state_builder.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "supervisor/command_supervisor.h"
#include "sim/pd_law.h"
#include "sim/sim_scene.h"
#include "tests/support/bus_fixtures.h"

namespace wbc::sim {
namespace {

constexpr double kGravity = 9.81;

std::vector<double> DefaultGains(const SimScene& scene, double large, double small) {
  std::vector<double> g(scene.num_joints());
  for (int i = 0; i < scene.num_joints(); ++i) g[i] = scene.tau_max()[i] > 10.0 ? large : small;
  return g;
}

// Runs the sim from home with the startup hold (no command) for `seconds`.
void StandAtHome(SimScene& scene, double seconds) {
  supervisor::SupervisorConfig config;
  config.home_q = scene.home_q();
  config.default_kp = DefaultGains(scene, 300.0, 20.0);
  config.default_kd = DefaultGains(scene, 5.0, 0.5);
  supervisor::CommandSupervisor supervisor(config);
  const int n = scene.num_joints();
  std::vector<double> q(n), qd(n), tau(n);
  const int steps = static_cast<int>(std::lround(seconds / scene.timestep_s()));
  for (int k = 0; k < steps; ++k) {
    scene.ReadJointState(q.data(), qd.data());
    const auto& ref = supervisor.Update(scene.time_us(), q.data());
    ComputePdTorque(ref, q.data(), qd.data(), scene.tau_min().data(),
                    scene.tau_max().data(), tau.data());
    scene.SetJointTorque(tau.data());
    scene.Step();
  }
}

const wbc::wrench_t* FindWrench(const wbc::robot_state_t& s, const std::string& frame) {
  for (const auto& w : s.wrenches)
    if (w.frame == frame) return &w;
  return nullptr;
}

TEST_CASE("Scene: bus order is the URDF order, limits from ctrlrange", "[sim][state]") {
  const auto names = test::UrdfJointNames();
  SimScene scene(test::ScenePath(), names);
  REQUIRE(scene.num_joints() == 29);
  CHECK(scene.joint_names() == names);
  CHECK(scene.timestep_s() == Approx(0.001));
  for (int i = 0; i < scene.num_joints(); ++i) {
    INFO(names[i]);
    CHECK(scene.tau_max()[i] == -scene.tau_min()[i]);
    CHECK((scene.tau_max()[i] == Approx(50.0) || scene.tau_max()[i] == Approx(5.0)));
  }
  CHECK_THROWS_WITH(SimScene(test::ScenePath(), {"WaistLat", "NoSuchJoint"}),
                    Catch::Contains("NoSuchJoint"));
}

TEST_CASE("State: names, order and values follow MuJoCo's addresses", "[sim][state]") {
  const auto names = test::UrdfJointNames();
  SimScene scene(test::ScenePath(), names);
  StandAtHome(scene, 0.05);  // some motion, so velocities are not all zero
  wbc::robot_state_t state{};
  InitRobotState(scene, &state);
  FillRobotState(scene, 42, &state);
  const mjModel* m = scene.model();
  const mjData* d = scene.data();

  CHECK(state.seq == 42);
  CHECK(state.utime == 50000);
  REQUIRE(state.num_joints == static_cast<int>(names.size()));
  CHECK(state.joint_name == names);
  double speed = 0.0;
  for (int i = 0; i < state.num_joints; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, names[i].c_str());
    REQUIRE(j >= 0);
    CHECK(state.q[i] == d->qpos[m->jnt_qposadr[j]]);
    CHECK(state.qd[i] == d->qvel[m->jnt_dofadr[j]]);
    const int a = mj_name2id(m, mjOBJ_ACTUATOR, names[i].c_str());
    if (a >= 0) CHECK(state.tau[i] == Approx(d->actuator_force[a] * m->actuator_gear[6 * a]));
    speed += std::abs(state.qd[i]);
  }
  CHECK(speed > 0.0);
  for (int a = 0; a < 3; ++a) {
    CHECK(state.base_position[a] == d->qpos[a]);
    CHECK(state.base_linear_velocity[a] == d->qvel[a]);
    CHECK(state.base_angular_velocity[a] == d->qvel[3 + a]);
  }
  for (int a = 0; a < 4; ++a) CHECK(state.base_orientation[a] == d->qpos[3 + a]);
  REQUIRE(state.num_wrenches == 4);
  for (const char* frame : {"l_leg_ft", "r_leg_ft", "l_arm_ft", "r_arm_ft"})
    CHECK(FindWrench(state, frame) != nullptr);
}

TEST_CASE("State: standing at home, the F/T wrenches balance the robot's weight",
          "[sim][state]") {
  SimScene scene(test::ScenePath(), test::UrdfJointNames());
  StandAtHome(scene, 5.0);  // the slow sway of the soft contacts settles by then
  wbc::robot_state_t state{};
  InitRobotState(scene, &state);
  FillRobotState(scene, 0, &state);
  const mjModel* m = scene.model();
  const mjData* d = scene.data();

  // The robot stands: the base stays near its home height and upright.
  const double home_z = m->key_qpos[mj_name2id(m, mjOBJ_KEY, "home") * m->nq + 2];
  CHECK(state.base_position[2] == Approx(home_z).margin(0.03));
  CHECK(std::abs(state.base_orientation[0]) > 0.99);
  for (int w = 0; w < mjNWARNING; ++w) {
    INFO("MuJoCo warning " << w);
    CHECK(d->warning[w].number == 0);
  }

  // Mass above all four sensors ("middle" part) and its centre of mass.
  const double total = scene.total_mass();
  double distal = 0.0;
  Eigen::Vector3d distal_moment = Eigen::Vector3d::Zero();
  for (const auto& sensor : scene.force_torque_sensors()) {
    const int body = m->site_bodyid[sensor.site];
    distal += sensor.distal_mass;
    distal_moment += sensor.distal_mass * Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * body);
  }
  const double middle = total - distal;
  const Eigen::Vector3d com_total = Eigen::Map<const Eigen::Vector3d>(d->subtree_com + 3 * 1);
  const Eigen::Vector3d com_middle = (total * com_total - distal_moment) / middle;

  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();   // sum of the wrenches, world
  Eigen::Vector3d moment_W = Eigen::Vector3d::Zero();  // about the world origin
  double ankle_z = 0.0;
  for (std::size_t k = 0; k < scene.force_torque_sensors().size(); ++k) {
    const auto& sensor = scene.force_torque_sensors()[k];
    const auto& w = state.wrenches[k];
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WS(d->site_xmat + 9 * sensor.site);
    const Eigen::Map<const Eigen::Vector3d> p_WS(d->site_xpos + 3 * sensor.site);
    const Eigen::Vector3d f_W = R_WS * Eigen::Vector3d(w.force[0], w.force[1], w.force[2]);
    const Eigen::Vector3d t_W = R_WS * Eigen::Vector3d(w.torque[0], w.torque[1], w.torque[2]);
    force_W += f_W;
    moment_W += p_WS.cross(f_W) + t_W;
    INFO(w.frame << " force (sensor axes) " << w.force[0] << " " << w.force[1] << " " << w.force[2]);
    if (w.frame == "l_leg_ft" || w.frame == "r_leg_ft") {
      CHECK(w.force[2] > 0.2 * middle * kGravity);  // each foot carries a share, upward
      ankle_z += w.force[2];
    } else {
      // An arm sensor carries the hand below it: its weight pulls down.
      CHECK(f_W.z() == Approx(-sensor.distal_mass * kGravity).epsilon(0.05));
    }
  }
  // The two ankles carry the weight of everything above them, within 3 %:
  // the robot's mass minus the feet below the sensors (MuJoCo's force sensor
  // sees the interaction of the site's body subtree with its parent, so the
  // feet's own weight, ~4 % of the robot, is not in the reading).
  double feet = 0.0;
  for (const auto& sensor : scene.force_torque_sensors())
    if (sensor.frame == "l_leg_ft" || sensor.frame == "r_leg_ft") feet += sensor.distal_mass;
  CAPTURE(total, feet, middle, ankle_z, ankle_z / (total * kGravity));
  CHECK(ankle_z == Approx((total - feet) * kGravity).epsilon(0.03));
  // Static balance of the middle part: sensor wrenches + gravity = 0.
  const Eigen::Vector3d gravity_W(0.0, 0.0, -middle * kGravity);
  CHECK((force_W + gravity_W).norm() < 0.03 * middle * kGravity);
  CHECK((moment_W + com_middle.cross(gravity_W)).norm() < 0.03 * middle * kGravity * 0.1);
}

}  // namespace
}  // namespace wbc::sim
