#pragma once
// Evaluation of a scenario's checks over recorded runs: a metric reduced
// over a time window of one run, compared with a bound (per-run checks) or
// with the same metric of another run (comparisons). The metrics' meaning
// and units are in scenario_config.h (Metric) and the README ("Metrics").

#include <string>
#include <vector>

#include "scenario/run_record.h"
#include "scenario/scenario_config.h"

namespace wbc::scenario {

// A metric's value over a window, and where it was attained.
struct MetricValue {
  bool valid = false;   // false: no sample in the window had the quantity
  double value = 0.0;   // in the metric's unit (N m, m, ticks)
  double t_s = 0.0;     // time of the extreme sample (counts: the first counted)
  // The joint, frame, task or pair of the extreme; rows_bind_at_peak: the
  // binding joint and row ("LKneeSag:LOWER"), or "none (LKneeSag:FREE)".
  std::string where;
  std::string detail;   // more for the message (the peak of rows_bind_at_peak)
  int samples = 0;      // samples in the window
  int counted = 0;      // the values reduced (torque_prediction_error: near-limit joint-ticks)
  double from_s = 0.0, to_s = 0.0;  // the window, resolved
  std::string error;    // why it is not valid (unknown mark, empty window)
};

// Resolves a TimeRef against the record's marks ("start" = 0, "end" = the
// last sample's time). Returns false with *error set for an unknown mark.
bool ResolveTime(const RunRecord& record, const TimeRef& ref, double* t_s, std::string* error);

// Computes spec's metric over the samples with from <= t_s <= to.
// A peak metric ignores NaN values; counts count ticks (with a status, for
// the metrics that read the status).
MetricValue EvaluateMetric(const RunRecord& record, const MetricSpec& spec);

// The joints a spec names, as indices into record.joint_names: spec.joints,
// or with `limited` the joints Limited() at some tick in [from_s, to_s];
// empty `joints` (where a metric allows it): every joint. Returns false
// with *error set for a joint the record lacks, or when `limited` finds
// none.
bool ResolveJoints(const RunRecord& record, const MetricSpec& spec, double from_s, double to_s,
                   std::vector<int>* joints, std::string* error);

// The joints limited at some tick of the record (Limited()), in joint order.
std::vector<int> LimitedJoints(const RunRecord& record, double from_s, double to_s);

// q-quantile (0 <= q <= 1) of `values`, linear between the order
// statistics at q (n - 1) (numpy's default); NaN when empty. Reorders.
double Quantile(std::vector<double>* values, double q);

struct CheckResult {
  std::string name;     // check name
  std::string run;      // run name, or "greater vs than" for comparisons
  bool passed = false;
  // Neither passed nor failed: the run aborted (a child died, a timeout:
  // an error, which fails the scenario) or was not selected (--runs:
  // skipped, which does not).
  bool error = false;
  bool skipped = false;
  double measured = 0.0;
  std::string message;  // "peak |tau| 23.1 N m (LKneeSag at 1.02 s), expected <= 21"
  double time_s = 0.0;  // wall time evaluating it
};

// Evaluates a check on one run. An aborted run fails every check with the
// abort reason.
CheckResult EvaluateCheck(const CheckConfig& check, const RunRecord& record);

// Evaluates a comparison on two runs.
CheckResult EvaluateComparison(const ComparisonConfig& cmp, const RunRecord& greater,
                               const RunRecord& lesser);

// The unit a metric is written in ("N m", "m", "rad", "ticks"; "" for the
// dimensionless ones).
const char* MetricUnit(const MetricSpec& spec);

}  // namespace wbc::scenario
