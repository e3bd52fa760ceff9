#pragma once
// The Cartesian targets the daemon was sent (WBC_REFERENCE), as markers:
// per task the position of its latest KIND_POSE, or the goal of its latest
// KIND_TRAJECTORY. A reference's position is in the task's base frame; the
// stack file, when given, names it (base_link), else the world is assumed.

#include <map>
#include <string>

#include "viewer/robot_scene.h"
#include "wbc/task_reference_t.hpp"

namespace wbc::viewer {

class TaskTargets {
 public:
  // task -> base_link, e.g. from the stack file; "world" or absent: world.
  explicit TaskTargets(std::map<std::string, std::string> base_links = {})
      : base_links_(std::move(base_links)) {}

  // Notes a reference; other kinds and non-finite positions are ignored.
  void Note(const wbc::task_reference_t& reference);
  void Clear() { targets_.clear(); }

  // The markers, in the world, for the scene's current pose (a target in a
  // link's frame moves with the link; a link the model lacks: no marker).
  std::vector<Marker> Markers(const RobotScene& scene) const;

 private:
  std::map<std::string, std::string> base_links_;
  std::map<std::string, Eigen::Vector3d> targets_;  // task -> position in its base frame
};

}  // namespace wbc::viewer
