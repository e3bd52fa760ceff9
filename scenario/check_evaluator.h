#pragma once
// Evaluation of a scenario's checks over recorded runs: a metric reduced
// over a time window of one run, compared with a bound (per-run checks) or
// with the same metric of another run (comparisons).

#include <string>
#include <vector>

#include "scenario/run_record.h"
#include "scenario/scenario_config.h"

namespace wbc::scenario {

// A metric's value over a window, and where it was attained.
struct MetricValue {
  bool valid = false;   // false: no sample in the window had the quantity
  double value = 0.0;   // in the metric's unit (N m, m, ticks)
  double t_s = 0.0;     // time of the extreme sample (not for counts)
  std::string where;    // the joint, frame or task of the extreme
  int samples = 0;      // samples in the window
  double from_s = 0.0, to_s = 0.0;  // the window, resolved
  std::string error;    // why it is not valid (unknown mark, empty window)
};

// Resolves a TimeRef against the record's marks ("start" = 0, "end" = the
// last sample's time). Returns false with *error set for an unknown mark.
bool ResolveTime(const RunRecord& record, const TimeRef& ref, double* t_s, std::string* error);

// Computes spec's metric over the samples with from <= t_s <= to.
// A peak metric ignores NaN values; kSolverFailures counts ticks.
MetricValue EvaluateMetric(const RunRecord& record, const MetricSpec& spec);

struct CheckResult {
  std::string name;     // check name
  std::string run;      // run name, or "greater vs than" for comparisons
  bool passed = false;
  double measured = 0.0;
  std::string message;  // "peak |tau| 23.1 N m (LKneeSag at 1.02 s), expected <= 21"
};

// Evaluates a check on one run. An aborted run fails every check with the
// abort reason.
CheckResult EvaluateCheck(const CheckConfig& check, const RunRecord& record);

// Evaluates a comparison on two runs.
CheckResult EvaluateComparison(const ComparisonConfig& cmp, const RunRecord& greater,
                               const RunRecord& lesser);

// The unit a metric is written in ("N m", "m", "ticks").
const char* MetricUnit(Metric metric);

}  // namespace wbc::scenario
