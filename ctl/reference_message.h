#pragma once
// The task_reference_t a wbc-ctl command sends, and the daemon's answer to
// it in a controller_status_t. No LCM: the program (wbc_ctl_main.cc) reads
// the bus and the files, these functions build and match messages.
//
// A reference is matched to its answer by its utime and task
// (controller_status_t's reference_utime and reference_task): the program
// stamps each one with the wall clock in microseconds, so two wbc-ctl runs
// share one only if they name the same task in the same microsecond.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ctl/ctl_command.h"
#include "scenario/stack_names.h"
#include "wbc/controller_status_t.hpp"
#include "wbc/task_reference_t.hpp"

namespace wbc::ctl {

// SRDF group name -> its joints (model::RobotDescription::groups).
using JointGroups = std::map<std::string, std::vector<std::string>>;

// The frames of a Cartesian task of the stack file.
struct TaskFrames {
  std::string distal;  // distal_link
  std::string base;    // base_link, "world" when the file gives none
};

// The frames of `task` when the stack file defines it as a Cartesian task;
// nullopt otherwise (unknown, or of another type).
std::optional<TaskFrames> CartesianFrames(const scenario::StackNames& stack,
                                          const std::string& task);

// True when the command's reference is built from the task's measured pose
// (the distal frame in the base frame): move, and pose without an
// orientation.
bool NeedsMeasuredPose(const Command& command);

// limit's constraint: the one named on the command line, else the stack
// file's torque-limit constraint when it has exactly one. Throws
// model::UsageError when it has none or several.
std::string TorqueLimitConstraint(const Command& command, const scenario::StackNames& stack);

// NAME=VALUE with each SRDF group replaced by its joints (the group's value
// for each), in the order given; other names as given (the daemon judges
// them).
std::vector<NamedValue> ExpandGroups(const std::vector<NamedValue>& values,
                                     const JointGroups& groups);

// What a reference takes besides the command.
struct ReferenceInputs {
  int64_t utime = 0;  // the reference's own
  // move, pose without an orientation: X_BD, the task's distal frame in its
  // base frame as measured; nullptr when the stack file has no Cartesian
  // task of that name (see BuildReference).
  const Eigen::Isometry3d* measured_pose = nullptr;
  std::string constraint;        // limit: TorqueLimitConstraint
  const JointGroups* groups = nullptr;  // limit: the SRDF's groups (nullptr: none)
};

// The command's reference:
//   move      KIND_TRAJECTORY to the measured position + (dx, dy, dz), the
//             measured orientation, over duration_s with the profile;
//   pose      KIND_POSE at (x, y, z) and the given or measured orientation;
//   posture   KIND_POSTURE, the joints and values;
//   activate  KIND_ACTIVATION;
//   limit     KIND_TORQUE_LIMIT of inputs.constraint, groups expanded;
//   gains     KIND_GAINS.
// A move or pose whose pose cannot be built (no measured pose: the task is
// not a Cartesian task of the stack file) carries a zero quaternion, which
// wbcd refuses whatever the task (after checking the name and the task's
// type, so its reason says which is wrong): the user gets the daemon's
// reason, and a stack file that differs from the daemon's never sends a
// made-up target. Precondition: SendsReference(command.kind).
wbc::task_reference_t BuildReference(const Command& command, const ReferenceInputs& inputs);

// The daemon's answer to a reference, from its status.
struct Answer {
  bool accepted = false;
  std::string error;  // why it was refused; empty when accepted
};

// The answer in `status` to the reference stamped `utime` for `task`;
// nullopt when the status does not list it.
std::optional<Answer> FindAnswer(const wbc::controller_status_t& status, int64_t utime,
                                 const std::string& task);

}  // namespace wbc::ctl
