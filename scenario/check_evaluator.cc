#include "scenario/check_evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace wbc::scenario {

const char* MetricUnit(Metric metric) {
  switch (metric) {
    case Metric::kPeakAbsTau: return "N m";
    case Metric::kPeakAbsQd: return "rad/s";
    case Metric::kSolverFailures: return "ticks";
    default: return "m";
  }
}

bool ResolveTime(const RunRecord& record, const TimeRef& ref, double* t_s, std::string* error) {
  double base = 0.0;
  if (ref.mark.empty() || ref.mark == "start") {
    base = 0.0;
  } else if (ref.mark == "end") {
    base = record.samples.empty() ? 0.0 : record.samples.back().t_s;
  } else {
    const auto it = record.marks.find(ref.mark);
    if (it == record.marks.end()) {
      std::string known = "start, end";
      for (const auto& m : record.marks) known += ", " + m.first;
      *error = "mark '" + ref.mark + "' was not reached in run '" + record.name +
               "' (marks: " + known + ")";
      return false;
    }
    base = it->second;
  }
  *t_s = base + ref.offset_s;
  return true;
}

namespace {

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

// Updates the running maximum (or minimum when `lowest`) with v.
void Extreme(MetricValue* m, double v, double t, const std::string& where, bool lowest) {
  if (std::isnan(v)) return;
  if (!m->valid || (lowest ? v < m->value : v > m->value)) {
    m->valid = true;
    m->value = v;
    m->t_s = t;
    m->where = where;
  }
}

std::string Describe(const MetricSpec& spec, const MetricValue& v) {
  if (!v.valid) return v.error.empty() ? "no value" : v.error;
  std::string out;
  switch (spec.metric) {
    case Metric::kPeakAbsTau:
      out = "peak |tau| " + Format("%.3f", v.value) + " N m (" + v.where + " at " +
            Format("%.3f", v.t_s) + " s)";
      break;
    case Metric::kPeakAbsQd:
      out = "peak |qd| " + Format("%.3f", v.value) + " rad/s (" + v.where + " at " +
            Format("%.3f", v.t_s) + " s)";
      break;
    case Metric::kPeakAbsTaskZError:
      out = "peak |z error| of " + v.where + " " + Format("%.4f", v.value) + " m (at " +
            Format("%.3f", v.t_s) + " s)";
      break;
    case Metric::kMinBaseHeight:
      out = "lowest base height " + Format("%.4f", v.value) + " m (at " + Format("%.3f", v.t_s) +
            " s)";
      break;
    case Metric::kMaxFootSlip:
      out = "largest foot slip " + Format("%.4f", v.value) + " m (" + v.where + " at " +
            Format("%.3f", v.t_s) + " s)";
      break;
    case Metric::kSolverFailures:
      out = Format("%.0f", v.value) + " of " + std::to_string(v.samples) +
            " ticks with a missing status or a level not SOLVED" +
            (spec.allow_relaxed ? " or RELAXED" : "") +
            (v.where.empty() ? "" : " (first: " + v.where + ")");
      break;
  }
  return out + " over [" + Format("%.3f", v.from_s) + ", " + Format("%.3f", v.to_s) + "] s";
}

}  // namespace

MetricValue EvaluateMetric(const RunRecord& record, const MetricSpec& spec) {
  MetricValue m;
  if (!ResolveTime(record, spec.from, &m.from_s, &m.error) ||
      !ResolveTime(record, spec.to, &m.to_s, &m.error))
    return m;
  std::vector<int> joints;
  for (const auto& j : spec.joints) {
    const int i = IndexOf(record.joint_names, j);
    if (i < 0) {
      m.error = "joint '" + j + "' is not in the recorded state";
      return m;
    }
    joints.push_back(i);
  }
  const int task = spec.metric == Metric::kPeakAbsTaskZError ? IndexOf(record.task_names, spec.task) : -1;
  if (spec.metric == Metric::kPeakAbsTaskZError && task < 0) {
    m.error = "task '" + spec.task + "' is not recorded";
    return m;
  }
  std::vector<int> frames;
  if (spec.metric == Metric::kMaxFootSlip) {
    for (const auto& f : spec.frames.empty() ? record.foot_frames : spec.frames) {
      const int i = IndexOf(record.foot_frames, f);
      if (i < 0) {
        m.error = "frame '" + f + "' is not recorded";
        return m;
      }
      frames.push_back(i);
    }
  }
  int failures = 0;
  for (const auto& s : record.samples) {
    if (s.t_s < m.from_s || s.t_s > m.to_s) continue;
    ++m.samples;
    switch (spec.metric) {
      case Metric::kPeakAbsTau:
        for (int j : joints) Extreme(&m, std::abs(s.tau[j]), s.t_s, record.joint_names[j], false);
        break;
      case Metric::kPeakAbsQd:
        for (int j : joints) Extreme(&m, std::abs(s.qd[j]), s.t_s, record.joint_names[j], false);
        break;
      case Metric::kPeakAbsTaskZError:
        Extreme(&m, std::abs(s.tasks[task].p_ref[2] - s.tasks[task].p[2]), s.t_s, spec.task, false);
        break;
      case Metric::kMinBaseHeight:
        Extreme(&m, s.base_position[2], s.t_s, "base", true);
        break;
      case Metric::kMaxFootSlip:
        for (int f : frames) Extreme(&m, s.foot_slip[f], s.t_s, record.foot_frames[f], false);
        break;
      case Metric::kSolverFailures: {
        std::string why;
        if (!s.has_status) {
          why = "no status";
        } else {
          for (std::size_t k = 0; k < s.level_status.size() && why.empty(); ++k) {
            const int8_t st = s.level_status[k];
            if (st == kStatusSolved || (spec.allow_relaxed && st == kStatusRelaxed)) continue;
            why = "level " + std::to_string(k) + " status " + std::to_string(int{st});
          }
        }
        if (!why.empty()) {
          if (failures == 0) m.where = why + " at " + Format("%.3f", s.t_s) + " s";
          ++failures;
        }
        break;
      }
    }
  }
  if (spec.metric == Metric::kSolverFailures) {
    m.valid = m.samples > 0;
    m.value = failures;
  }
  if (!m.valid && m.error.empty())
    m.error = "no sample in the window [" + Format("%.3f", m.from_s) + ", " +
              Format("%.3f", m.to_s) + "] s";
  return m;
}

CheckResult EvaluateCheck(const CheckConfig& check, const RunRecord& record) {
  CheckResult r;
  r.name = check.name;
  r.run = record.name;
  if (record.aborted) {
    r.message = "run aborted: " + record.abort_reason;
    return r;
  }
  const MetricValue v = EvaluateMetric(record, check.spec);
  if (!v.valid) {
    r.message = "cannot evaluate " + std::string(MetricName(check.spec.metric)) + ": " + v.error;
    return r;
  }
  r.measured = v.value;
  const double b = check.bound.value;
  const char* op = "<=";
  switch (check.bound.kind) {
    case BoundKind::kMax: r.passed = v.value <= b; op = "<="; break;
    case BoundKind::kMin: r.passed = v.value >= b; op = ">="; break;
    case BoundKind::kAbove: r.passed = v.value > b; op = ">"; break;
    case BoundKind::kBelow: r.passed = v.value < b; op = "<"; break;
  }
  r.message = Describe(check.spec, v) + ", expected " + op + " " + Format("%g", b) + " " +
              MetricUnit(check.spec.metric);
  return r;
}

CheckResult EvaluateComparison(const ComparisonConfig& cmp, const RunRecord& greater,
                               const RunRecord& lesser) {
  CheckResult r;
  r.name = cmp.name;
  r.run = greater.name + " vs " + lesser.name;
  for (const RunRecord* rec : {&greater, &lesser}) {
    if (rec->aborted) {
      r.message = "run '" + rec->name + "' aborted: " + rec->abort_reason;
      return r;
    }
  }
  const MetricValue g = EvaluateMetric(greater, cmp.spec);
  const MetricValue l = EvaluateMetric(lesser, cmp.spec);
  if (!g.valid || !l.valid) {
    r.message = "cannot evaluate " + std::string(MetricName(cmp.spec.metric)) + ": " +
                (g.valid ? l.error : g.error);
    return r;
  }
  r.measured = g.value - l.value;
  r.passed = g.value > l.value + cmp.margin;
  r.message = greater.name + ": " + Describe(cmp.spec, g) + "; " + lesser.name + ": " +
              Describe(cmp.spec, l) + "; expected " + greater.name + " > " + lesser.name +
              (cmp.margin > 0
                   ? " + " + Format("%g", cmp.margin) + " " + MetricUnit(cmp.spec.metric)
                   : std::string());
  return r;
}

}  // namespace wbc::scenario
