#pragma once
// The outcome of a scenario: its runs' records, every check result, and the
// per-run summary numbers (what summary.json, summary.txt and the printed
// table show).

#include <map>
#include <string>
#include <vector>

#include "scenario/check_evaluator.h"
#include "scenario/run_record.h"
#include "scenario/scenario_config.h"

namespace wbc::scenario {

// One joint's torque at its peak measured |tau| over the run.
struct JointTorqueSummary {
  std::string joint;
  double peak_abs_tau = 0.0;  // N m (NaN: no tick)
  double t_s = 0.0;           // when
  // The nominal limit on the peak's side in the status before the peak,
  // N m (NaN: none), and the peak over it.
  double limit = 0.0;
  double over_limit = 0.0;
  // The torque rows binding (LOWER, UPPER, STATIC, RELAXED) in the status of
  // the tick before the peak, whose command produced it: "LKneeSag:LOWER".
  std::vector<std::string> bound_by;
  bool rows_known = false;  // that status exists
  // |tau_predicted(k) - tau(k+1)| over the near-limit ticks (measured |tau|
  // >= near_limit of the nominal limit), N m (NaN: no such tick).
  double near_limit = 0.8;
  int prediction_ticks = 0;
  double prediction_median = 0.0, prediction_p95 = 0.0, prediction_max = 0.0;
};

// A kind of fault line of the status: the lines that differ only in their
// numbers ("LKneeSag predicted -20.12 N m outside ..." every tick), with
// the first of them, when the kind first and last appeared, and in how many
// ticks.
struct FaultSummary {
  std::string fault;  // the first line of the kind
  double first_t_s = 0.0;
  double last_t_s = 0.0;
  int ticks = 0;
};

// The kind of a fault line: every number replaced by '#'.
std::string FaultKind(const std::string& fault);

// Whole-run numbers of one run (over every recorded tick, t >= 0).
struct RunSummary {
  std::string name;
  int ticks = 0;
  double duration_s = 0.0;  // simulated time of the last tick
  double wall_time_s = 0.0;
  bool aborted = false;
  std::string abort_reason;
  std::vector<std::pair<std::string, double>> peak_abs_tau;  // summary joints, N m
  std::vector<std::pair<std::string, double>> peak_abs_qd;   // summary joints, rad/s
  std::vector<std::pair<std::string, double>> peak_abs_task_z_error;  // m (NaN: none)
  double min_base_height = 0.0;  // m (NaN when no tick)
  std::vector<std::pair<std::string, double>> max_foot_slip;  // m
  int solver_failures = 0;   // ticks with a level neither SOLVED nor RELAXED
  int relaxed_ticks = 0;     // ticks with a RELAXED level (and no failure)
  int missing_status = 0;    // ticks without a status
  // The limited joints (LimitedJoints over the run), or summary_joints when
  // the scenario names them.
  std::vector<JointTorqueSummary> torques;
  bool torques_are_limited = true;  // false: summary_joints
  int binding_ticks = 0;       // ticks with a LOWER / UPPER torque row
  int relaxed_row_ticks = 0;   // ticks with a RELAXED torque row
  int fault_ticks = 0;         // ticks with a torque_fault bit
  int self_contact_ticks = 0;  // ticks with a penetrating self pair
  double min_self_distance_m = 0.0;  // NaN: no pair
  std::string min_self_pair;
  double min_trajectory_rate = 0.0;  // NaN: no status
  int trajectory_slowed_ticks = 0;
  std::vector<FaultSummary> faults;  // the kinds of fault lines, first seen first
  // The messages the runner ignored, by kind (RunRecord's).
  std::vector<IgnoredCount> ignored_states, ignored_statuses;
};

// The sum of the counts.
int64_t Total(const std::vector<IgnoredCount>& counts);

RunSummary Summarize(const ScenarioConfig& config, const RunRecord& record);

struct ScenarioReport {
  std::string scenario;
  std::vector<RunRecord> runs;
  std::vector<RunSummary> summaries;      // one per run
  std::vector<CheckResult> checks;        // per-run checks, run order
  std::vector<CheckResult> comparisons;   // cross-run checks
  bool Passed() const;
};

// Evaluates every check and comparison of `config` on `runs` (named as in
// config.runs). The checks of a run not in `selected` (when it is not empty:
// --runs) are skipped; a selected run without a record (the scenario was
// stopped) fails its checks.
ScenarioReport EvaluateScenario(const ScenarioConfig& config, std::vector<RunRecord> runs,
                                const std::vector<std::string>& selected = {});

}  // namespace wbc::scenario
