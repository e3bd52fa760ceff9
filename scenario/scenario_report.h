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
};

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
// config.runs; a missing run fails its checks).
ScenarioReport EvaluateScenario(const ScenarioConfig& config, std::vector<RunRecord> runs);

}  // namespace wbc::scenario
