#pragma once
// What one run of a scenario recorded: one Sample per WBC_STATE tick from
// t = 0 on, the marks the script set, and how the run ended. Plain data,
// filled by the runner (scenario_runner.h) or by a test.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace wbc::scenario {

// controller_status_t.STATUS_SOLVED and STATUS_RELAXED (the runner checks
// them against the generated type with static_assert).
constexpr int8_t kStatusSolved = 0;
constexpr int8_t kStatusRelaxed = 1;

// One control tick: the measured state, the quantities the runner derives
// from it with the robot model, and the daemon's status for that state.
struct Sample {
  double t_s = 0.0;    // simulated time since t = 0, s
  int64_t utime = 0;   // robot_state_t.utime, us
  int64_t seq = 0;     // robot_state_t.seq
  std::vector<double> q, qd, tau;  // measured joints, run joint order (n x 1)
  double base_position[3] = {0, 0, 0};  // world, m
  // Per tracked task (TrackedTask order): the runner's reference z and the
  // measured z of the distal frame in the task's base frame, m. The
  // reference is NaN before the runner first set it.
  std::vector<double> task_z_ref, task_z;
  // Per foot frame: horizontal (x y) distance from its t = 0 position, m.
  std::vector<double> foot_slip;
  // The daemon's controller_status_t answering this state (state_seq ==
  // seq); has_status false when none arrived.
  bool has_status = false;
  std::vector<int8_t> level_status;  // controller_status_t STATUS_* per level
  bool relaxed = false;
  int8_t mode = 0;
};

struct RunRecord {
  std::string name;
  std::vector<std::string> joint_names;  // order of Sample::q, qd, tau
  std::vector<std::string> task_names;   // order of Sample::task_z*
  std::vector<std::string> foot_frames;  // order of Sample::foot_slip
  std::vector<Sample> samples;           // increasing t_s
  std::map<std::string, double> marks;   // mark -> t, s
  bool aborted = false;       // the run did not finish its script
  std::string abort_reason;   // why, when aborted
  double wall_time_s = 0.0;   // wall-clock duration of the run
  int num_states_before_start = 0;  // states received before t = 0
};

// Index of `name` in `names`, or -1.
int IndexOf(const std::vector<std::string>& names, const std::string& name);

}  // namespace wbc::scenario
