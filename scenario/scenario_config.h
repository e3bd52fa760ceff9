#pragma once
// A scripted acceptance-test scenario, as read from a scenario YAML file
// (scenarios/*.yaml): which processes to run, the timed steps each run plays,
// and the checks evaluated over the recorded ticks. Plain data; filled by
// ParseScenario() and validated against the robot by ValidateScenario().
//
// Times are simulated time in seconds, t = 0 at the first WBC_STATE the
// daemon answered (see scenario_runner.h).

#include <map>
#include <string>
#include <vector>

#include "model/robot_description.h"
#include "lcmtypes/trajectory_profile.h"
#include "scenario/stack_names.h"

namespace wbc::scenario {

// A point in time of a run: the time of a mark plus an offset, s.
// mark "" means absolute time (t = offset_s). Marks: "start" (t = 0), "end"
// (the last recorded tick), and for every step with `mark: NAME`, NAME (the
// step's start) and NAME.end (the step's completion).
// Written in YAML as a number ("1.5") or "NAME", "NAME+0.1", "NAME.end-0.05".
struct TimeRef {
  std::string mark;
  double offset_s = 0.0;
};

// Parses the YAML spelling of a TimeRef; throws std::invalid_argument
// describing the accepted forms when `text` is none of them.
TimeRef ParseTimeRef(const std::string& text);
std::string FormatTimeRef(const TimeRef& ref);

enum class StepKind {
  kWait,         // wait duration_s
  kSettle,       // wait until every joint speed and the base speed have
                 // stayed < speed_tol for window_s after min_s; not by
                 // duration_s (max_s): the run aborts
  kMove,         // KIND_TRAJECTORY of each task: current reference + offset
  kMoveTo,       // KIND_TRAJECTORY of one task to an absolute pose
  kSetPose,      // KIND_POSE of one task (absolute)
  kActivate,     // KIND_ACTIVATION of a task or constraint
  kTorqueLimit,  // KIND_TORQUE_LIMIT of a torque constraint
  kPosture,      // KIND_POSTURE of a postural task
  kGains,        // KIND_GAINS of a task
};

// Name of a step kind as written in YAML ("wait", "move", ...).
const char* StepKindName(StepKind kind);

// One step of a run's script. Which fields are read depends on `kind`.
struct Step {
  StepKind kind = StepKind::kWait;
  std::string key;   // where it was written: "runs[0].steps[2]" (for errors)
  std::string mark;  // optional name of the step's start time
  double duration_s = 0.0;  // wait, move, move_to: > 0; settle: max_s
  double min_s = 0.0;       // settle: the still window starts at or after it, >= 0
  double window_s = 0.3;    // settle: how long the speeds stay < speed_tol, >= 0
  double speed_tol = 0.0;   // settle: rad/s (joints) and m/s (base), > 0
  bool wait = true;         // move, move_to: block until the move is over
  // move, move_to: the time scaling of the trajectory (`profile: linear |
  // minimum_jerk`, task_reference_t.profile).
  lcmtypes::TrajectoryProfile profile = lcmtypes::TrajectoryProfile::kLinear;
  // move: the tasks that move by `offset`; others: tasks[0] is the task or
  // constraint named by the step.
  std::vector<std::string> tasks;
  double offset[3] = {0, 0, 0};     // move: m, in the task's base frame
  double position[3] = {0, 0, 0};   // move_to, set_pose: m, base frame
  double orientation[4] = {1, 0, 0, 0};  // w x y z (unit)
  bool has_orientation = false;  // false: keep the current reference's
  bool active = true;            // activate
  // torque_limit: joint or SRDF group names (groups expanded by
  // ValidateScenario); posture: joint names (values in `values`).
  std::vector<std::string> joints;
  std::vector<double> values;  // torque_limit: N m (> 0) per joint
  double lambda = 0.0;         // gains: (0, 1]
  double weight = 0.0;         // gains: > 0
  // move_to, posture: `planned: F`, the target F of the way from the
  // scenario's plan's start to its answer (planned_targets.h fills
  // position / joints and values); false: as written.
  bool planned = false;
  double planned_fraction = 1.0;
};

// A Cartesian task whose reference the runner knows and whose measured pose
// it computes from the measured state (for task errors).
struct TrackedTask {
  std::string task;          // task name in the daemon's stack file
  std::string distal_frame;  // e.g. "l_wrist"
  std::string base_frame;    // "world" or a frame name
};

// The metrics a check reduces a run's window to (README, "Metrics", gives
// each one's keys, value and unit).
enum class Metric {
  kPeakAbsTau,        // max over window and joints of |tau| measured, N m
  kPeakAbsQd,         // max over window and joints of |qd| measured, rad/s
  kPeakAbsTaskError,  // max over window of |error| of `task` along `axis`:
                      // m (x, y, z, position: the norm), rad (orientation:
                      // the rotation's angle); also as peak_abs_task_z_error
  kMinBaseHeight,     // min over window of base_position z, m
  kMaxFootSlip,       // max over window and frames of the horizontal
                      // displacement of the frame from t = 0, m
  kSolverFailures,    // ticks in the window whose status is missing or has
                      // a level not SOLVED (RELAXED allowed if allow_relaxed)
  kTorquePredictionError,  // `statistic` of |tau_predicted(k) - tau(k+1)|
                           // over the ticks k+1 whose measured |tau| is at
                           // least near_limit of the nominal limit, N m
  kBindingTicks,      // ticks with a `rows` row of a listed joint
  kRowsBindAtPeak,    // 1 when the status before the peak |tau| of `joints`
                      // has a LOWER / UPPER row of a `binding` joint, else 0
  kRelaxedTicks,      // ticks with a RELAXED row of a listed joint
  kSelfContacts,      // ticks with a penetrating robot-robot pair
  kMinSelfDistance,   // least signed self-collision distance, m
  kPeakOverLimit,     // max over window and joints of |tau| / nominal limit
  kTorqueFaults,      // ticks with a torque_fault bit of a listed joint
  kMinTrajectoryRate,      // lowest trajectory_rate
  kTrajectorySlowedTicks,  // ticks with trajectory_rate < 1
  kConstraintBindingTicks, // ticks with constraint_binding > 0 of `constraint`
  kRefusedReferences,      // references the statuses acknowledge as refused
                           // (of `task`, when given)
};
const char* MetricName(Metric metric);

// peak_abs_task_error's axis.
enum class TaskAxis { kX, kY, kZ, kPosition, kOrientation };
const char* TaskAxisName(TaskAxis axis);

// torque_prediction_error's statistic (p95: linear between order statistics).
enum class Statistic { kMedian, kP95, kMax };
const char* StatisticName(Statistic statistic);

// binding_ticks' rows: torque LOWER / UPPER, STATIC, RELAXED, any of them.
enum class RowSet { kTorque, kStatic, kRelaxed, kAny };
const char* RowSetName(RowSet rows);

// What a metric is computed over. Joint lists have SRDF groups expanded
// (ValidateScenario); where a metric reads no joints an empty list means
// every joint.
struct MetricSpec {
  Metric metric = Metric::kPeakAbsTau;
  std::vector<std::string> joints;
  // `joints: limited`: the joints limited in the window (Limited(),
  // run_record.h: a nominal limit in the status below the URDF effort).
  bool limited_joints = false;
  std::vector<std::string> binding;  // kRowsBindAtPeak; empty: the peak joint
  std::string task;                  // kPeakAbsTaskError, kRefusedReferences
  TaskAxis axis = TaskAxis::kZ;      // kPeakAbsTaskError
  std::string constraint;            // kConstraintBindingTicks
  std::vector<std::string> frames;   // kMaxFootSlip (default: foot_frames)
  bool allow_relaxed = false;        // kSolverFailures
  Statistic statistic = Statistic::kMax;  // kTorquePredictionError
  double near_limit = 0.8;           // kTorquePredictionError, in [0, 1]
  RowSet rows = RowSet::kTorque;     // kBindingTicks
  TimeRef from{"start", 0.0};
  TimeRef to{"end", 0.0};
};

// Pass condition of a check: value <= max, >= min, > above, < below.
enum class BoundKind { kMax, kMin, kAbove, kBelow };
struct Bound {
  BoundKind kind = BoundKind::kMax;
  double value = 0.0;
};

// A check evaluated on each of `runs` (all runs when empty).
struct CheckConfig {
  std::string name;
  std::string key;
  std::vector<std::string> runs;
  MetricSpec spec;
  Bound bound;
};

// A cross-run check: metric(greater) > metric(lesser) + margin.
struct ComparisonConfig {
  std::string name;
  std::string key;
  MetricSpec spec;
  std::string greater_run;
  std::string lesser_run;
  double margin = 0.0;  // in the metric's unit, >= 0
};

struct RunConfig {
  std::string name;  // [A-Za-z0-9_-]+, used in file names
  std::string key;
  // The run's own stack file for wbcd (absolute), "" for the scenario's: a
  // variant that changes settings (sigma, a back-end) but names the same
  // tasks and constraints, so the steps, checks and columns hold for it.
  std::string stack;
  std::vector<Step> steps;
};

// A gnuplot figure made from the runs' CSV files: one panel per entry of
// `panels`, every CSV column of a panel drawn solid for run `solid` and
// dashed for run `dashed`, and horizontal lines at +-limit when limit > 0.
// A column is drawn with lines, steps (a value held until the next tick:
// bounds) or points; a panel's `binding` joints get a point series per run
// on the ticks their torque row binds, at the bound in force (row_J LOWER:
// tau_lo_J, UPPER: tau_hi_J).
enum class PlotStyle { kLines, kSteps, kPoints };
struct PlotColumn {
  std::string column;  // CSV column name
  PlotStyle style = PlotStyle::kLines;
};
struct PlotPanel {
  std::string title;
  std::vector<PlotColumn> columns;
  std::vector<std::string> binding;  // joints (groups expanded by ValidateScenario)
};
struct PlotConfig {
  std::string file;  // output PNG, relative to the output directory
  std::string key;
  std::string title;
  std::string ylabel;
  std::string solid;
  std::string dashed;
  double limit = 0.0;
  std::vector<PlotPanel> panels;
};

struct ScenarioConfig {
  std::string name;  // the scenario's name (JUnit testsuite prefix)
  std::string file;  // path it was read from
  // Paths, resolved against the scenario file's directory.
  std::string stack;  // the daemon's stack file
  std::string urdf;
  std::string srdf;
  std::string mjcf;  // scene the sim runs and the runner's kinematics use
  std::string plan;  // a plan file (wbc-plan's) that `planned` steps take targets from; "" none
  std::string channel_prefix = "WBC_";
  std::string sim_mode = "lockstep";  // lockstep | realtime | fast
  double daemon_rate_hz = 0.0;        // > 0: passed as --rate; 0: not passed
  std::vector<std::string> sim_args;     // extra arguments
  std::vector<std::string> daemon_args;  // extra arguments
  std::string daemon_plan;  // daemon.plan: passed as --plan (resolved); "" none
  bool attach = false;  // use already running processes
  double timeout_s = 300.0;         // wall clock per run
  double startup_timeout_s = 60.0;  // wall clock until t = 0
  double stop_grace_s = 3.0;        // SIGTERM -> SIGKILL
  // Wall time between starting wbcd and starting wbc-sim, so that the
  // daemon listens before the sim's first state (a lockstep sim whose first
  // state goes unanswered steps on after its timeout, which shifts t = 0 by
  // a tick and makes the runs differ). >= 0.
  double daemon_startup_s = 2.0;
  // Settle steps judge the speeds low-passed with this time constant, s,
  // >= 0 (0: as measured). A robot's noisy velocities (the bridge) are never
  // all below a tight tolerance at once; their mean over 50 ms is.
  double settle_filter_s = 0.0;
  std::vector<std::string> foot_frames{"l_sole", "r_sole"};
  std::vector<TrackedTask> tracked_tasks;
  std::vector<std::string> summary_joints;  // per-joint peaks (groups expanded)
  // Every run plays setup, then its own steps, then motion.
  std::vector<Step> setup;
  std::vector<Step> motion;
  std::vector<RunConfig> runs;
  std::vector<CheckConfig> checks;
  std::vector<ComparisonConfig> comparisons;
  std::vector<PlotConfig> plots;
  // Where each key was written: key path ("runs[0].steps[2].move.tasks[1]")
  // -> line (1-based), for messages after parsing (see Where()).
  std::map<std::string, int> key_lines;
  // The stack file's names (ValidateScenario fills it).
  StackNames stack_names;
};

// "FILE:LINE: KEY" for a key of `config`, the line being that of the key
// or of its nearest enclosing key that has one ("FILE: KEY" without).
std::string Where(const ScenarioConfig& config, const std::string& key);

// The stack file wbcd runs with in `run`: its own or the scenario's.
const std::string& RunStack(const ScenarioConfig& config, const RunConfig& run);

// The steps a run plays: config.setup + run.steps + config.motion.
std::vector<Step> RunSteps(const ScenarioConfig& config, const RunConfig& run);

// Parses scenario YAML text. A top-level `parameters` map is not read: it
// holds YAML anchors (&name) that steps refer to (*name). `file` names it in error messages and anchors
// relative paths (its directory). Read by YamlNode
// (controllers/config/yaml_node.h), as the stack files are: a key without a
// value is as if absent. Throws std::runtime_error "FILE:LINE: KEY: what is
// wrong, what is expected" for any unknown key, missing field, wrong type or
// out-of-range value.
ScenarioConfig ParseScenario(const std::string& yaml_text, const std::string& file);

// Reads and parses a scenario file; throws std::runtime_error when it cannot
// be read or is invalid (see ParseScenario).
ScenarioConfig LoadScenarioFile(const std::string& path);

// Checks `config` against the robot and the stack file before anything
// runs, and expands SRDF group names into joint names (URDF order within a
// group):
//   - every joint, group and frame name against the robot;
//   - every task and constraint name against the stack: tracked tasks and
//     the tasks of move / move_to / set_pose are Cartesian tasks of the
//     stack (tracked with the stack's distal and base frames), posture
//     names a Postural task, gains a task, torque_limit a TorqueLimits
//     constraint, activate a task or constraint, checks' `constraint` a
//     constraint;
//   - the runs named by checks, comparisons and plots exist, the tasks of
//     checks are tracked, plot columns are CSV columns;
//   - a run's own stack names the same tasks and constraints (with their
//     types and frames) as `stack`, and no run has one when config->attach;
//   - every mark of a window bound is start, end, or set by a step of each
//     run the check applies to, and no window is impossible (from after to)
//     where that is known before the run: see the README ("Windows").
// Stores `stack` in config->stack_names. Throws std::runtime_error
// "FILE:LINE: KEY: what is wrong; the known names".
void ValidateScenario(const model::RobotDescription& robot, const StackNames& stack,
                      ScenarioConfig* config);

}  // namespace wbc::scenario
