#include "scenario/scenario_report.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wbc::scenario {

RunSummary Summarize(const ScenarioConfig& config, const RunRecord& record) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  RunSummary s;
  s.name = record.name;
  s.ticks = static_cast<int>(record.samples.size());
  s.duration_s = record.samples.empty() ? 0.0 : record.samples.back().t_s;
  s.wall_time_s = record.wall_time_s;
  s.aborted = record.aborted;
  s.abort_reason = record.abort_reason;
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
  for (const auto& x : record.samples) {
    if (!x.has_status) {
      ++s.missing_status;
      continue;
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
      if (!c.passed) return false;
  for (const auto& r : runs)
    if (r.aborted) return false;
  return true;
}

ScenarioReport EvaluateScenario(const ScenarioConfig& config, std::vector<RunRecord> runs) {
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
        r.message = "run '" + run.name + "' was not run";
        report.checks.push_back(r);
        continue;
      }
      report.checks.push_back(EvaluateCheck(check, *rec));
    }
  }
  for (const auto& cmp : config.comparisons) {
    const RunRecord* g = find(cmp.greater_run);
    const RunRecord* l = find(cmp.lesser_run);
    if (g == nullptr || l == nullptr) {
      CheckResult r;
      r.name = cmp.name;
      r.run = cmp.greater_run + " vs " + cmp.lesser_run;
      r.message = "run '" + (g ? cmp.lesser_run : cmp.greater_run) + "' was not run";
      report.comparisons.push_back(r);
      continue;
    }
    report.comparisons.push_back(EvaluateComparison(cmp, *g, *l));
  }
  return report;
}

}  // namespace wbc::scenario
