#include "scenario/scenario_report.h"

#include <algorithm>
#include <chrono>
#include <cctype>
#include <cmath>
#include <limits>

namespace wbc::scenario {

namespace {

MetricValue Evaluate(const RunRecord& record, Metric metric, const std::vector<std::string>& joints = {}) {
  MetricSpec spec;
  spec.metric = metric;
  spec.joints = joints;
  return EvaluateMetric(record, spec);
}

void SummarizeTorques(const ScenarioConfig& config, const RunRecord& record, RunSummary* s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::string> joints = config.summary_joints;
  s->torques_are_limited = joints.empty();
  if (joints.empty()) {
    const double end = record.samples.empty() ? 0.0 : record.samples.back().t_s;
    for (int j : LimitedJoints(record, 0.0, end))
      joints.push_back(record.joint_names[static_cast<std::size_t>(j)]);
  }
  for (const auto& name : joints) {
    JointTorqueSummary t;
    t.joint = name;
    t.peak_abs_tau = t.t_s = t.limit = t.over_limit = nan;
    t.prediction_median = t.prediction_p95 = t.prediction_max = nan;
    const int j = IndexOf(record.joint_names, name);
    const MetricValue peak = Evaluate(record, Metric::kPeakAbsTau, {name});
    if (j >= 0 && peak.valid) {
      t.peak_abs_tau = peak.value;
      t.t_s = peak.t_s;
      std::size_t k = 0;
      while (k < record.samples.size() && record.samples[k].t_s < peak.t_s) ++k;
      if (k > 0 && k < record.samples.size() && record.samples[k - 1].has_status &&
          record.samples[k - 1].seq + 1 == record.samples[k].seq) {
        const Sample& before = record.samples[k - 1];
        const auto u = static_cast<std::size_t>(j);
        t.rows_known = true;
        if (u < before.tau_limit_min.size()) {
          const double tau = record.samples[k].tau[u];
          t.limit = tau >= 0 ? before.tau_limit_max[u] : -before.tau_limit_min[u];
          t.over_limit = OverLimit(tau, before.tau_limit_min[u], before.tau_limit_max[u]);
        }
        for (std::size_t b = 0; b < before.torque_row.size(); ++b) {
          const int8_t row = before.torque_row[b];
          if (row == kRowLower || row == kRowUpper || row == kRowStatic || row == kRowRelaxed)
            t.bound_by.push_back(record.joint_names[b] + ":" + TorqueRowName(row));
        }
      }
    }
    MetricSpec prediction;
    prediction.metric = Metric::kTorquePredictionError;
    prediction.joints = {name};
    prediction.near_limit = t.near_limit;
    for (Statistic st : {Statistic::kMedian, Statistic::kP95, Statistic::kMax}) {
      prediction.statistic = st;
      const MetricValue v = j >= 0 ? EvaluateMetric(record, prediction) : MetricValue{};
      if (!v.valid) continue;
      t.prediction_ticks = v.counted;
      (st == Statistic::kMedian ? t.prediction_median
       : st == Statistic::kP95  ? t.prediction_p95
                                : t.prediction_max) = v.value;
    }
    s->torques.push_back(t);
  }
  s->binding_ticks = static_cast<int>(Evaluate(record, Metric::kBindingTicks).value);
  s->relaxed_row_ticks = static_cast<int>(Evaluate(record, Metric::kRelaxedTicks).value);
  s->fault_ticks = static_cast<int>(Evaluate(record, Metric::kTorqueFaults).value);
  s->self_contact_ticks = static_cast<int>(Evaluate(record, Metric::kSelfContacts).value);
  s->trajectory_slowed_ticks = static_cast<int>(Evaluate(record, Metric::kTrajectorySlowedTicks).value);
  const MetricValue d = Evaluate(record, Metric::kMinSelfDistance);
  s->min_self_distance_m = d.valid ? d.value : nan;
  s->min_self_pair = d.valid ? d.where : "";
  const MetricValue rate = Evaluate(record, Metric::kMinTrajectoryRate);
  s->min_trajectory_rate = rate.valid ? rate.value : nan;
}

}  // namespace

std::string FaultKind(const std::string& fault) {
  std::string out;
  for (std::size_t i = 0; i < fault.size();) {
    if (!std::isdigit(static_cast<unsigned char>(fault[i]))) {
      out += fault[i++];
      continue;
    }
    while (i < fault.size() &&
           (std::isdigit(static_cast<unsigned char>(fault[i])) ||
            (fault[i] == '.' && i + 1 < fault.size() &&
             std::isdigit(static_cast<unsigned char>(fault[i + 1])))))
      ++i;
    out += '#';
  }
  return out;
}

int64_t Total(const std::vector<IgnoredCount>& counts) {
  int64_t n = 0;
  for (const auto& c : counts) n += c.count;
  return n;
}

RunSummary Summarize(const ScenarioConfig& config, const RunRecord& record) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RunSummary s;
  s.name = record.name;
  s.ticks = static_cast<int>(record.samples.size());
  s.duration_s = record.samples.empty() ? 0.0 : record.samples.back().t_s;
  s.wall_time_s = record.wall_time_s;
  s.aborted = record.aborted;
  s.abort_reason = record.abort_reason;
  s.ignored_states = record.ignored_states;
  s.ignored_statuses = record.ignored_statuses;
  for (const auto& j : config.summary_joints) {
    const int i = IndexOf(record.joint_names, j);
    double peak = nan;
    for (const auto& x : record.samples)
      if (i >= 0 && !(std::abs(x.tau[i]) <= peak)) peak = std::abs(x.tau[i]);
    s.peak_abs_tau.emplace_back(j, peak);
    double peak_qd = nan;
    for (const auto& x : record.samples)
      if (i >= 0 && !(std::abs(x.qd[i]) <= peak_qd)) peak_qd = std::abs(x.qd[i]);
    s.peak_abs_qd.emplace_back(j, peak_qd);
  }
  for (std::size_t t = 0; t < record.task_names.size(); ++t) {
    double peak = nan;
    for (const auto& x : record.samples) {
      const double e = std::abs(x.tasks[t].p_ref[2] - x.tasks[t].p[2]);
      if (!std::isnan(e) && !(e <= peak)) peak = e;
    }
    s.peak_abs_task_z_error.emplace_back(record.task_names[t], peak);
  }
  s.min_base_height = nan;
  for (const auto& x : record.samples)
    if (!(x.base_position[2] >= s.min_base_height)) s.min_base_height = x.base_position[2];
  for (std::size_t f = 0; f < record.foot_frames.size(); ++f) {
    double peak = nan;
    for (const auto& x : record.samples)
      if (!(x.foot_slip[f] <= peak)) peak = x.foot_slip[f];
    s.max_foot_slip.emplace_back(record.foot_frames[f], peak);
  }
  SummarizeTorques(config, record, &s);
  for (const auto& x : record.samples) {
    if (!x.has_status) {
      ++s.missing_status;
      continue;
    }
    if (!x.fault.empty()) {
      const std::string kind = FaultKind(x.fault);
      auto it = std::find_if(s.faults.begin(), s.faults.end(),
                             [&](const FaultSummary& f) { return FaultKind(f.fault) == kind; });
      if (it == s.faults.end()) {
        s.faults.push_back({x.fault, x.t_s, x.t_s, 0});
        it = s.faults.end() - 1;
      }
      it->last_t_s = x.t_s;
      ++it->ticks;
    }
    bool failed = false, relaxed = false;
    for (int8_t l : x.level_status) {
      if (l == kStatusRelaxed) relaxed = true;
      else if (l != kStatusSolved) failed = true;
    }
    if (failed) ++s.solver_failures;
    else if (relaxed) ++s.relaxed_ticks;
  }
  return s;
}

bool ScenarioReport::Passed() const {
  for (const auto* list : {&checks, &comparisons})
    for (const auto& c : *list)
      if (!c.passed && !c.skipped) return false;
  for (const auto& r : runs)
    if (r.aborted) return false;
  return true;
}

ScenarioReport EvaluateScenario(const ScenarioConfig& config, std::vector<RunRecord> runs,
                                const std::vector<std::string>& selected) {
  auto is_selected = [&](const std::string& run) {
    return selected.empty() || std::find(selected.begin(), selected.end(), run) != selected.end();
  };
  auto timed = [](auto evaluate) {
    const auto t0 = std::chrono::steady_clock::now();
    CheckResult r = evaluate();
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  ScenarioReport report;
  report.scenario = config.name;
  report.runs = std::move(runs);
  auto find = [&](const std::string& name) -> const RunRecord* {
    for (const auto& r : report.runs)
      if (r.name == name) return &r;
    return nullptr;
  };
  for (const auto& r : report.runs) report.summaries.push_back(Summarize(config, r));
  for (const auto& run : config.runs) {
    const RunRecord* rec = find(run.name);
    for (const auto& check : config.checks) {
      if (!check.runs.empty() &&
          std::find(check.runs.begin(), check.runs.end(), run.name) == check.runs.end())
        continue;
      if (rec == nullptr) {
        CheckResult r;
        r.name = check.name;
        r.run = run.name;
        r.skipped = !is_selected(run.name);
        r.message = r.skipped ? "run '" + run.name + "' not selected (--runs)"
                              : "run '" + run.name + "' was not run";
        report.checks.push_back(r);
        continue;
      }
      report.checks.push_back(timed([&] { return EvaluateCheck(check, *rec); }));
    }
  }
  for (const auto& cmp : config.comparisons) {
    const RunRecord* g = find(cmp.greater_run);
    const RunRecord* l = find(cmp.lesser_run);
    if (g == nullptr || l == nullptr) {
      CheckResult r;
      r.name = cmp.name;
      r.run = cmp.greater_run + " vs " + cmp.lesser_run;
      const std::string& missing = g ? cmp.lesser_run : cmp.greater_run;
      r.skipped = !is_selected(missing);
      r.message = "run '" + missing + (r.skipped ? "' not selected (--runs)" : "' was not run");
      report.comparisons.push_back(r);
      continue;
    }
    report.comparisons.push_back(timed([&] { return EvaluateComparison(cmp, *g, *l); }));
  }
  return report;
}

}  // namespace wbc::scenario
