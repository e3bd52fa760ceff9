#pragma once
// Test support for the robot side (sim, supervisor, bridge): the scene, the
// bus joint order, a valid command.

#include <cstdlib>
#include <string>
#include <vector>

#include "model/robot_description.h"
#include "wbc/joint_command_t.hpp"

namespace wbc::test {

inline std::string ScenePath() {
  // WBC_SIM_TEST_SCENE overrides the scene (to try another MJCF by hand).
  if (const char* path = std::getenv("WBC_SIM_TEST_SCENE")) return path;
  return std::string(WBC_SOURCE_DIR) + "/mjcf/coman_scene.xml";
}

inline std::string UrdfPath() {
  return std::string(WBC_SOURCE_DIR) + "/model/coman/coman.urdf";
}

inline std::vector<std::string> UrdfJointNames() {
  const auto robot = wbc::model::LoadRobotDescription(UrdfPath());
  std::vector<std::string> names;
  for (const auto& joint : robot.joints) names.push_back(joint.name);
  return names;
}

// A MODE_TRACK command for `names` with every value set.
inline wbc::joint_command_t MakeCommand(const std::vector<std::string>& names,
                                        double q_ref = 0.1, double kp = 100.0,
                                        double kd = 2.0) {
  wbc::joint_command_t cmd;
  const int n = static_cast<int>(names.size());
  cmd.utime = 0;
  cmd.seq = 0;
  cmd.state_seq = 0;
  cmd.sender = 1;
  cmd.num_joints = n;
  cmd.joint_name = names;
  cmd.q_ref.assign(n, q_ref);
  cmd.qd_ref.assign(n, 0.0);
  cmd.tau_ff.assign(n, 0.0);
  cmd.kp.assign(n, kp);
  cmd.kd.assign(n, kd);
  cmd.mode = wbc::joint_command_t::MODE_TRACK;
  cmd.auth_tag_size = 0;  // unsigned
  return cmd;
}

}  // namespace wbc::test
