#pragma once
// wbc-ctl's command line: the global options (before the command), then one
// command with its arguments and options. No LCM, no files: a bad command
// line is a model::UsageError with a one-line message (wbc-ctl exits 2).
//
//   wbc-ctl [--lcm-url URL] [--channel-prefix P] [--timeout S] [--stack FILE]
//           [--urdf PATH] [--srdf PATH] [--mjcf PATH] COMMAND ARGS...
//
// What can be checked here is: the numbers are finite (and in the range the
// message documents: a duration > 0, a torque limit > 0, lambda in (0, 1],
// a weight > 0, a unit quaternion), on|off, JOINT=VALUE. Names (tasks,
// constraints, joints) are the daemon's to judge: it refuses with its reason.

#include <string>
#include <vector>

#include "wbc/task_reference_t.hpp"

namespace wbc::ctl {

// wbcd's defaults.
inline constexpr char kDefaultLcmUrl[] = "udpm://239.255.76.67:7667?ttl=0";
inline constexpr char kDefaultPrefix[] = "WBC_";
inline constexpr double kDefaultTimeout_s = 2.0;
inline constexpr double kDefaultMoveDuration_s = 1.0;

struct GlobalOptions {
  std::string lcm_url = kDefaultLcmUrl;
  std::string prefix = kDefaultPrefix;
  double timeout_s = kDefaultTimeout_s;  // for the daemon's (or the robot side's) answer
  // Empty: the defaults (model/data_path.h), filled in by the program.
  std::string stack, urdf, srdf, mjcf;
  std::string key;  // --key FILE: sign the reference (wbcd --key takes only signed ones)
  bool help = false;
};

enum class CommandKind {
  kMove,      // move TASK dx dy dz [--duration S] [--profile P]
  kPose,      // pose TASK x y z [qw qx qy qz]
  kPosture,   // posture TASK JOINT=RAD...
  kActivate,  // activate NAME on|off
  kLimit,     // limit [CONSTRAINT] JOINT|GROUP=NM...
  kGains,     // gains TASK LAMBDA WEIGHT
  kEstop,     // estop [REASON]
  kReset,     // reset
  kStatus,    // status [--once]
};

// The command's name on the command line ("move").
const char* CommandName(CommandKind kind);

// One NAME=VALUE argument, as given (a name may be an SRDF group).
struct NamedValue {
  std::string name;
  double value = 0.0;
};

struct Command {
  CommandKind kind = CommandKind::kStatus;
  // The task (move, pose, posture, gains), task or constraint (activate),
  // torque-limit constraint (limit; empty: the stack file's one).
  std::string target;
  // move: the displacement; pose: the position; m, in the task's base frame.
  double xyz[3] = {0.0, 0.0, 0.0};
  // pose: the orientation w x y z, normalised, when given.
  bool has_orientation = false;
  double wxyz[4] = {1.0, 0.0, 0.0, 0.0};
  // move.
  double duration_s = kDefaultMoveDuration_s;
  int8_t profile = wbc::task_reference_t::PROFILE_MINIMUM_JERK;
  // posture (rad), limit (N m).
  std::vector<NamedValue> values;
  // activate.
  bool active = false;
  // gains.
  double lambda = 0.0, weight = 0.0;
  // estop.
  std::string reason = "wbc-ctl";
  // status.
  bool once = false;
};

struct CommandLine {
  GlobalOptions options;
  Command command;  // unset when options.help
};

// Parses argv[1..]. Throws model::UsageError naming what is wrong. --help
// (before the command, or anywhere after it) sets options.help.
CommandLine ParseCommandLine(const std::vector<std::string>& args);

// True for the commands that send a task_reference_t and wait for its
// acknowledgement (move, pose, posture, activate, limit, gains).
bool SendsReference(CommandKind kind);

}  // namespace wbc::ctl
