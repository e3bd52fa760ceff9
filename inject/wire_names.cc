#include "inject/wire_names.h"

namespace wbc::inject {

WireNames DefaultWireNames() {
  WireNames names;
  names.joints = {"LHipSag", "LKneeSag", "LAnkSag", "RHipSag", "RKneeSag", "RAnkSag", "WaistLat"};
  names.frames = {"l_leg_ft", "r_leg_ft", "l_arm_ft", "r_arm_ft"};
  names.tasks = {"left_wrist", "right_wrist", "com", "posture", "torque_limits"};
  return names;
}

void LearnNames(const wbc::robot_state_t& state, WireNames* names) {
  if (state.joint_name.empty()) return;
  names->joints = state.joint_name;
  if (state.wrenches.empty()) return;
  names->frames.clear();
  for (const auto& w : state.wrenches) names->frames.push_back(w.frame);
}

void LearnNames(const wbc::controller_status_t& status, WireNames* names) {
  if (status.task_name.empty() && status.constraint_name.empty()) return;
  names->tasks = status.task_name;
  names->tasks.insert(names->tasks.end(), status.constraint_name.begin(),
                      status.constraint_name.end());
}

}  // namespace wbc::inject
