// COMAN standing still in MuJoCo (mjcf/coman_scene.xml, keyframe `home`,
// joint PD to home under gravity): the torques TorqueLimits' dynamics
// prediction gives for "no acceleration", and its static torques, from the
// simulated state and the simulated F/T sensors, equal the actuator torques
// the simulator applies.

#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "controllers/constraints/torque_limits.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

TEST_CASE("predicted torques of a robot standing still match the simulator's", "[constraints][torque]") {
  auto robot = test::LoadComan();
  const mjModel* m = robot->mj_model();
  mjData* d = mj_makeData(m);
  const int key = mj_name2id(m, mjOBJ_KEY, "home");
  REQUIRE(key >= 0);
  mj_resetDataKeyframe(m, d, key);
  const Eigen::VectorXd q_home = Eigen::Map<const Eigen::VectorXd>(m->key_qpos + key * m->nq, m->nq);

  // Joint PD to home on every motor, gains capped by each dof's inertia so
  // that the explicit step stays stable on the light wrists; 3 s to settle.
  const double dt = m->opt.timestep;
  auto pd = [&] {
    for (int a = 0; a < m->nu; ++a) {
      const int jnt = m->actuator_trnid[2 * a];
      const int qa = m->jnt_qposadr[jnt], va = m->jnt_dofadr[jnt];
      const double inertia = d->qM[m->dof_Madr[va]];
      const double kp = std::min(300.0, 0.1 * inertia / (dt * dt));
      const double kd = std::min(10.0, 0.5 * inertia / dt);
      d->ctrl[a] = kp * (q_home[qa] - d->qpos[qa]) - kd * d->qvel[va];
    }
  };
  for (int step = 0; step < 3000; ++step) {
    pd();
    mj_step(m, d);
  }
  pd();
  mj_forward(m, d);  // actuator_force and sensordata for the current state and ctrl
  const Eigen::VectorXd qpos = Eigen::Map<Eigen::VectorXd>(d->qpos, m->nq);
  const Eigen::VectorXd qvel = Eigen::Map<Eigen::VectorXd>(d->qvel, m->nv);
  INFO("max |qvel| after settling " << qvel.cwiseAbs().maxCoeff());
  REQUIRE(qvel.cwiseAbs().maxCoeff() < 0.02);

  // MuJoCo's force/torque sensors report the wrench the parent body applies
  // to the child (the sensor site's body, carrying the sole geometry), in
  // the site frame, about the site. The robot (the parent side) receives the
  // opposite: w_S = -sensordata.
  TorqueLimits::Config config;
  config.prediction = TorquePrediction::kDynamics;
  config.contacts = {"l_leg_ft", "r_leg_ft"};
  TorqueLimits limits("torque_limits", config, *robot);
  robot->Update(qpos, qvel);
  double total_fz = 0.0;
  for (const std::string& frame : config.contacts) {
    const int f = mj_name2id(m, mjOBJ_SENSOR, (frame + "_force").c_str());
    const int t = mj_name2id(m, mjOBJ_SENSOR, (frame + "_torque").c_str());
    REQUIRE(f >= 0);
    REQUIRE(t >= 0);
    const Eigen::Vector3d force_S = -Eigen::Map<const Eigen::Vector3d>(d->sensordata + m->sensor_adr[f]);
    const Eigen::Vector3d torque_S = -Eigen::Map<const Eigen::Vector3d>(d->sensordata + m->sensor_adr[t]);
    limits.SetMeasuredWrench(frame, force_S, torque_S);
    total_fz += (robot->FramePose(robot->FrameIndex(frame)).linear() * force_S).z();
  }
  // The floor carries the robot's weight, upwards.
  CHECK(total_fz == Approx(robot->total_mass() * 9.81).epsilon(0.01));

  limits.Update(*robot, {m->opt.timestep, ControlLevel::kVelocity});
  Eigen::VectorXd tau(robot->num_joints());
  limits.PredictedTorques(qvel, tau);  // x = qd: zero acceleration

  double worst = 0.0;
  for (int a = 0; a < m->nu; ++a) {
    const int jnt = m->actuator_trnid[2 * a];
    const int j = robot->description().JointIndex(mj_id2name(m, mjOBJ_JOINT, jnt));
    const double error = std::abs(tau[j] - d->actuator_force[a]);
    INFO(robot->joint_names()[j] << ": predicted " << tau[j] << " N m, static "
         << limits.static_torque()[j] << " N m, simulator " << d->actuator_force[a] << " N m");
    CHECK(error < 0.5);
    CHECK(std::abs(limits.static_torque()[j] - d->actuator_force[a]) < 0.5);
    worst = std::max(worst, error);
  }
  // The knees carry real load, so the comparison is not trivially 0 = 0.
  CHECK(std::abs(tau[robot->description().JointIndex("LKneeSag")]) > 1.0);
  WARN("standing: worst |predicted - simulated| torque " << worst << " N m");
  mj_deleteData(d);
}

}  // namespace
}  // namespace wbc::controllers
