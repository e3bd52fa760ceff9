#pragma once
// What one run of a scenario recorded: one Sample per WBC_STATE tick from
// t = 0 on, the marks the script set, and how the run ended. Plain data,
// filled by the runner (scenario_runner.h) or by a test.

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace wbc::scenario {

// controller_status_t.STATUS_SOLVED and STATUS_RELAXED (the runner checks
// them against the generated type with static_assert).
constexpr int8_t kStatusSolved = 0;
constexpr int8_t kStatusRelaxed = 1;

// controller_status_t.TORQUE_ROW_* (static_assert in the runner): the state
// of a joint's torque rows in a tick's solution.
constexpr int8_t kRowOff = 0;      // no torque constraint is active
constexpr int8_t kRowFree = 1;     // in force, not binding
constexpr int8_t kRowLower = 2;    // the torque row binds at tau_min
constexpr int8_t kRowUpper = 3;    // the torque row binds at tau_max
constexpr int8_t kRowStatic = 4;   // the static (posture-holding) row binds
constexpr int8_t kRowRelaxed = 5;  // widened to hold the posture
// "OFF", "FREE", "LOWER", "UPPER", "STATIC", "RELAXED" ("?" otherwise).
const char* TorqueRowName(int8_t row);

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One tracked task at a tick: the runner's reference and the measured pose
// of the distal frame in the task's base frame. The reference is NaN
// before the runner first set it.
struct TaskSample {
  double p_ref[3] = {kNaN, kNaN, kNaN};           // m
  double quat_ref[4] = {kNaN, kNaN, kNaN, kNaN};  // w x y z (unit)
  double p[3] = {0, 0, 0};                        // m
  double quat[4] = {1, 0, 0, 0};                  // w x y z (unit)
};

// p_ref - p (3 x 1), m; NaN without a reference.
Eigen::Vector3d PositionError(const TaskSample& s);
// The angle of the rotation from the measured to the reference orientation
// (of R_ref R^T), rad in [0, pi]; NaN without a reference.
double OrientationError(const TaskSample& s);

// One control tick: the measured state, the quantities the runner derives
// from it with the robot model, and the daemon's status for that state.
struct RefusedReference {
  std::string task;
  std::string reason;
};

struct Sample {
  double t_s = 0.0;    // simulated time since t = 0, s
  int64_t utime = 0;   // robot_state_t.utime, us
  int64_t seq = 0;     // robot_state_t.seq
  std::vector<double> q, qd, tau;  // measured joints, run joint order (n x 1)
  double base_position[3] = {0, 0, 0};  // world, m
  std::vector<TaskSample> tasks;        // per tracked task (TrackedTask order)
  // Per foot frame: horizontal (x y) distance from its t = 0 position, m.
  std::vector<double> foot_slip;
  // Self-collision of the measured state (model::SelfCollisionGeometry on
  // the runner's model, every pair MuJoCo would collide): the number of
  // pairs with signed distance < 0, and the least signed distance, m, with
  // its pair (index into RunRecord::self_pairs; -1 and +inf when the model
  // has no pair).
  int self_contacts = 0;
  double self_distance_m = std::numeric_limits<double>::infinity();
  int self_pair = -1;
  // The daemon's controller_status_t answering this state (state_seq ==
  // seq); has_status false when none arrived (the fields below then keep
  // their defaults).
  bool has_status = false;
  std::vector<int8_t> level_status;  // controller_status_t STATUS_* per level
  bool relaxed = false;
  int8_t mode = 0;
  std::string fault;  // the status's fault line ("" none)
  double trajectory_rate = kNaN;  // [0, 1]
  // Per joint, run joint order (n x 1), mapped from the status by joint
  // name (NaN, kRowOff and 0 for a joint the status does not list): the
  // torque the status predicts the next state reports, the nominal limits,
  // the bounds in force, N m; TORQUE_ROW_*; TORQUE_FAULT_* bits.
  std::vector<double> tau_predicted, tau_limit_min, tau_limit_max, tau_min, tau_max;
  std::vector<int8_t> torque_row, torque_fault;
  // Per constraint of RunRecord::constraint_names: the rows and variable
  // bounds at a bound (constraint_binding; -1 when the status lacks it).
  std::vector<int> constraint_binding;
  // The references the status acknowledges as refused (its reference_*
  // arrays): the task and why.
  std::vector<RefusedReference> refused_references;
};

// A kind of message the runner ignored (scenario/source_filter.h:
// "other_session", "utime_leap", "other_sender", ...) and how many.
struct IgnoredCount {
  std::string kind;
  int64_t count = 0;
};

struct RunRecord {
  std::string name;
  std::vector<std::string> joint_names;  // order of Sample::q, qd, tau, ...
  std::vector<double> joint_effort;      // URDF effort per joint, N m (may be empty)
  std::vector<std::string> task_names;   // order of Sample::tasks
  std::vector<std::string> foot_frames;  // order of Sample::foot_slip
  std::vector<std::string> constraint_names;  // order of Sample::constraint_binding
  std::vector<std::string> self_pairs;   // "BodyA/BodyB", Sample::self_pair
  std::vector<Sample> samples;           // increasing t_s
  std::map<std::string, double> marks;   // mark -> t, s
  bool aborted = false;       // the run did not finish its script
  std::string abort_reason;   // why, when aborted
  double wall_time_s = 0.0;   // wall-clock duration of the run
  int num_states_before_start = 0;  // states received before t = 0
  // The states and statuses ignored as not the run's children's (or not
  // continuing their stream), by kind, first seen first.
  std::vector<IgnoredCount> ignored_states, ignored_statuses;
};

// Index of `name` in `names`, or -1.
int IndexOf(const std::vector<std::string>& names, const std::string& name);

// Measured |tau| over the nominal limit on its side at a tick: tau /
// tau_limit_max for tau >= 0, tau / tau_limit_min for tau < 0 (>= 0); NaN
// without a status or when that limit is not on tau's side of 0 (e.g. 0:
// no torque constraint).
double OverLimit(double tau, double limit_min, double limit_max);

// A joint is limited at a tick when its status lists it with nominal
// limits, not both 0, of which one is below its URDF effort in magnitude.
bool Limited(const RunRecord& record, const Sample& s, int joint);

}  // namespace wbc::scenario
