#pragma once
// Builds the bus state message (wbc::robot_state_t) from the simulation.

#include <cstdint>

#include "sim/sim_scene.h"
#include "wbc/robot_state_t.hpp"

namespace wbc::sim {

// Sizes every array of *msg for the scene and writes the names (joint names
// in bus order, F/T frame names). Allocates; call once.
void InitRobotState(const SimScene& scene, wbc::robot_state_t* msg);

// Fills *msg (prepared by InitRobotState) from the scene's current mjData:
//   utime = simulated time (us); seq; q, qd in bus order; tau = the applied
//   (saturated) actuator torque of the last step; base pose = free joint
//   qpos[0:3], qpos[3:7] (w x y z); base_linear_velocity = qvel[0:3] (world);
//   base_angular_velocity = qvel[3:6] (base frame);
//   wrenches[k] = the wrench the distal side applies to the robot at the
//   sensor site, in site axes:  w_bus = -(MuJoCo force, torque sensor).
// MuJoCo's force/torque sensors report the interaction force of the site's
// body subtree with its parent, pointing from child to parent, i.e. the
// force the robot's proximal side exerts on the distal side; the bus carries
// its reaction. Standing, an ankle sensor reads force z ~ +(load above it).
// The wrenches are those of the last mj_step's forward pass (one step old).
// No allocation; throws nothing.
void FillRobotState(const SimScene& scene, int64_t seq,
                    wbc::robot_state_t* msg) noexcept;

}  // namespace wbc::sim
