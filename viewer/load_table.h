#pragma once
// The viewer's table of the most loaded joints: per joint its measured
// torque against its limit and the torque the daemon predicted for its
// command against the bound in force, as percentages.

#include <string>
#include <vector>

#include "viewer/robot_scene.h"

namespace wbc::viewer {

struct LoadTable {
  std::string joints;  // one per line
  std::string values;  // "86 %  plan 87 %", one per line
};

// The `rows` joints with the largest measured or predicted load, largest
// first; empty when no joint has a limit.
LoadTable MostLoaded(const std::vector<JointLoad>& measured, const std::vector<JointLoad>& predicted,
                     int rows);

}  // namespace wbc::viewer
