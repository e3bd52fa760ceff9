#pragma once
// wbc-ctl status: one controller_status_t as a terminal table. No LCM, no
// terminal control: the program clears the screen (on a tty) and prints
// what this returns.
//
//   wbcd t = 12.345 s  seq 12346 (state 12345)  mode track  tick 58.8 us  trajectory rate 1.00
//
//   level  status      time_us  iterations
//       0  solved         12.3           0
//   ...
//   joint          tau_predicted   tau_min   tau_max   limit            row
//   LKneeSag              -12.31    -17.00     17.00   [-20.00, 20.00]  free
//   ...
//   task                     error
//   left_wrist             0.00210
//   ...
//   constraints: joint_limits on, velocity_limits on (2 binding), ...
//   fault: none (last: TEXT, at t = 2.381 s)
//   references: 3 accepted, 1 refused
//
// The joints listed are the limited ones (nominal limits tighter than the
// URDF effort: the stack file's `limits` and later KIND_TORQUE_LIMIT), and
// any other whose torque row binds or that has a torque fault.

#include <cstdint>
#include <map>
#include <string>

#include "wbc/controller_status_t.hpp"

namespace wbc::ctl {

// What the table shows besides the status.
struct StatusView {
  // The last non-empty fault seen (this status's when it has one) and the
  // utime of the status that carried it.
  std::string last_fault;
  int64_t last_fault_utime = 0;
  // Wall seconds since this status arrived; from kStaleAge_s on the table
  // says the daemon has gone quiet.
  double age_s = 0.0;
  // Joint name -> URDF effort, N m (model::JointLimits::effort).
  std::map<std::string, double> effort;
};

inline constexpr double kStaleAge_s = 0.5;

std::string FormatStatusTable(const wbc::controller_status_t& status, const StatusView& view);

// True when joint j's nominal limits are tighter than its effort (by more
// than 1e-6 N m); false for a joint `effort` does not know.
bool IsLimitedJoint(const wbc::controller_status_t& status, int j,
                    const std::map<std::string, double>& effort);

// The names of the status's enums: mode (joint_command_t.MODE_*), a level's
// STATUS_*, a joint's TORQUE_ROW_*.
const char* CommandModeName(int8_t mode);
const char* LevelStatusName(int8_t status);
const char* TorqueRowName(int8_t row);

}  // namespace wbc::ctl
