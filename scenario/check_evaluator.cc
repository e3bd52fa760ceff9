#include "scenario/check_evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/join.h"

namespace wbc::scenario {

const char* MetricUnit(const MetricSpec& spec) {
  switch (spec.metric) {
    case Metric::kPeakAbsTau:
    case Metric::kTorquePredictionError: return "N m";
    case Metric::kPeakAbsQd: return "rad/s";
    case Metric::kPeakAbsTaskError: return spec.axis == TaskAxis::kOrientation ? "rad" : "m";
    case Metric::kMinBaseHeight:
    case Metric::kMaxFootSlip:
    case Metric::kMinSelfDistance: return "m";
    case Metric::kSolverFailures:
    case Metric::kBindingTicks:
    case Metric::kRelaxedTicks:
    case Metric::kSelfContacts:
    case Metric::kTorqueFaults:
    case Metric::kTrajectorySlowedTicks:
    case Metric::kConstraintBindingTicks: return "ticks";
    case Metric::kRefusedReferences: return "references";
    case Metric::kRowsBindAtPeak:
    case Metric::kPeakOverLimit:
    case Metric::kMinTrajectoryRate: return "";
  }
  return "";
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

std::vector<int> LimitedJoints(const RunRecord& record, double from_s, double to_s) {
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(record.joint_names.size()); ++j) {
    for (const auto& s : record.samples) {
      if (s.t_s < from_s || s.t_s > to_s || !Limited(record, s, j)) continue;
      out.push_back(j);
      break;
    }
  }
  return out;
}

bool ResolveJoints(const RunRecord& record, const MetricSpec& spec, double from_s, double to_s,
                   std::vector<int>* joints, std::string* error) {
  joints->clear();
  if (spec.limited_joints) {
    *joints = LimitedJoints(record, from_s, to_s);
    if (joints->empty()) {
      *error = "no joint is limited in the window (joints: limited means a nominal limit in the "
               "status below the URDF effort; is a torque constraint in the stack?)";
      return false;
    }
    return true;
  }
  if (spec.joints.empty()) {
    for (int j = 0; j < static_cast<int>(record.joint_names.size()); ++j) joints->push_back(j);
    return true;
  }
  for (const auto& name : spec.joints) {
    const int i = IndexOf(record.joint_names, name);
    if (i < 0) {
      *error = "joint '" + name + "' is not in the recorded state";
      return false;
    }
    joints->push_back(i);
  }
  return true;
}

double Quantile(std::vector<double>* values, double q) {
  if (values->empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values->begin(), values->end());
  const double rank = q * static_cast<double>(values->size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values->size() - 1);
  return (*values)[lo] + (rank - static_cast<double>(lo)) * ((*values)[hi] - (*values)[lo]);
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

// Counts a tick: the first one gives t_s and where.
void Count(MetricValue* m, double t, const std::string& where) {
  if (m->counted == 0) {
    m->t_s = t;
    m->where = where;
  }
  ++m->counted;
}

bool RowIn(int8_t row, RowSet rows) {
  switch (rows) {
    case RowSet::kTorque: return row == kRowLower || row == kRowUpper;
    case RowSet::kStatic: return row == kRowStatic;
    case RowSet::kRelaxed: return row == kRowRelaxed;
    case RowSet::kAny:
      return row == kRowLower || row == kRowUpper || row == kRowStatic || row == kRowRelaxed;
  }
  return false;
}

// The first listed joint whose row at s is in `rows`, or -1.
int RowJoint(const Sample& s, const std::vector<int>& joints, RowSet rows) {
  if (!s.has_status) return -1;
  for (int j : joints)
    if (static_cast<std::size_t>(j) < s.torque_row.size() && RowIn(s.torque_row[j], rows)) return j;
  return -1;
}

std::string FaultName(int8_t bits) {
  std::string out;
  if (bits & 1) out = "PREDICTED";
  if (bits & 2) out += std::string(out.empty() ? "" : "+") + "MEASURED";
  return out.empty() ? "?" : out;
}

std::string JointRow(const RunRecord& r, const Sample& s, int j) {
  const int8_t row = static_cast<std::size_t>(j) < s.torque_row.size() ? s.torque_row[j] : kRowOff;
  return r.joint_names[static_cast<std::size_t>(j)] + ":" + TorqueRowName(row);
}

std::string Window(const MetricValue& v) {
  return " over [" + Format("%.3f", v.from_s) + ", " + Format("%.3f", v.to_s) + "] s";
}

std::string Ticks(const MetricValue& v, const std::string& what) {
  return Format("%.0f", v.value) + " of " + std::to_string(v.samples) + " ticks " + what +
         (v.counted > 0 ? " (first at " + Format("%.3f", v.t_s) + " s: " + v.where + ")" : "");
}

std::string Describe(const MetricSpec& spec, const MetricValue& v) {
  if (!v.valid) return v.error.empty() ? "no value" : v.error;
  const std::string at = " (" + v.where + " at " + Format("%.3f", v.t_s) + " s)";
  std::string out;
  switch (spec.metric) {
    case Metric::kPeakAbsTau:
      out = "peak |tau| " + Format("%.3f", v.value) + " N m" + at;
      break;
    case Metric::kPeakAbsQd:
      out = "peak |qd| " + Format("%.3f", v.value) + " rad/s" + at;
      break;
    case Metric::kPeakAbsTaskError:
      out = std::string("peak |") +
            (spec.axis == TaskAxis::kPosition      ? "position"
             : spec.axis == TaskAxis::kOrientation ? "orientation"
                                                   : TaskAxisName(spec.axis)) +
            " error| of " + v.where + " " +
            Format(spec.axis == TaskAxis::kOrientation ? "%.4f rad" : "%.4f m", v.value) +
            " (at " + Format("%.3f", v.t_s) + " s)";
      break;
    case Metric::kMinBaseHeight:
      out = "lowest base height " + Format("%.4f", v.value) + " m (at " + Format("%.3f", v.t_s) +
            " s)";
      break;
    case Metric::kMaxFootSlip:
      out = "largest foot slip " + Format("%.4f", v.value) + " m" + at;
      break;
    case Metric::kSolverFailures:
      out = Format("%.0f", v.value) + " of " + std::to_string(v.samples) +
            " ticks with a missing status or a level not SOLVED" +
            (spec.allow_relaxed ? " or RELAXED" : "") +
            (v.where.empty() ? "" : " (first: " + v.where + ")");
      break;
    case Metric::kTorquePredictionError:
      out = std::string(StatisticName(spec.statistic)) + " |tau_predicted - next tau| " +
            Format("%.3f", v.value) + " N m over " + std::to_string(v.counted) +
            " near-limit joint-ticks (|tau| >= " + Format("%g", spec.near_limit) +
            " of the limit)" + (spec.statistic == Statistic::kMax ? at : "");
      break;
    case Metric::kBindingTicks:
      out = Ticks(v, std::string("with a ") + RowSetName(spec.rows) + " row binding");
      break;
    case Metric::kRowsBindAtPeak:
      out = v.detail + (v.value > 0 ? ", bound by " : ", not bound: ") + v.where;
      break;
    case Metric::kRelaxedTicks:
      out = Ticks(v, "with a RELAXED row");
      break;
    case Metric::kSelfContacts:
      out = Ticks(v, "with a penetrating self-collision pair");
      break;
    case Metric::kMinSelfDistance:
      out = "least self-collision distance " + Format("%.4f", v.value) + " m" + at;
      break;
    case Metric::kPeakOverLimit:
      out = "peak |tau| / nominal limit " + Format("%.3f", v.value) + at;
      break;
    case Metric::kTorqueFaults:
      out = Ticks(v, "with a torque fault");
      break;
    case Metric::kMinTrajectoryRate:
      out = "lowest trajectory_rate " + Format("%.3f", v.value) + " (at " +
            Format("%.3f", v.t_s) + " s)";
      break;
    case Metric::kTrajectorySlowedTicks:
      out = Ticks(v, "with trajectory_rate < 1");
      break;
    case Metric::kConstraintBindingTicks:
      out = Ticks(v, "with " + spec.constraint + " binding");
      break;
    case Metric::kRefusedReferences:
      out = Format("%.0f", v.value) + " reference(s)" + (spec.task.empty() ? "" : " of " + spec.task) +
            " refused" + (v.counted > 0 ? " (first at " + Format("%.3f", v.t_s) + " s: " + v.where + ")" : "");
      break;
  }
  return out + Window(v);
}

// The samples with from <= t <= to, as an index range [begin, end).
std::pair<std::size_t, std::size_t> Range(const RunRecord& r, double from_s, double to_s) {
  std::size_t b = 0;
  while (b < r.samples.size() && r.samples[b].t_s < from_s) ++b;
  std::size_t e = b;
  while (e < r.samples.size() && r.samples[e].t_s <= to_s) ++e;
  return {b, e};
}

// torque_prediction_error: the prediction of tick k against the state of
// tick k + 1 (its successor by seq), counted where k + 1 is in the window.
void PredictionError(const RunRecord& r, const MetricSpec& spec, const std::vector<int>& joints,
                     std::size_t begin, std::size_t end, MetricValue* m) {
  std::vector<double> errors;
  for (std::size_t k = std::max<std::size_t>(begin, 1); k < end; ++k) {
    const Sample& prev = r.samples[k - 1];
    const Sample& next = r.samples[k];
    if (!prev.has_status || next.seq != prev.seq + 1) continue;
    for (int j : joints) {
      const auto u = static_cast<std::size_t>(j);
      if (u >= prev.tau_predicted.size()) continue;
      const double ratio = OverLimit(next.tau[u], prev.tau_limit_min[u], prev.tau_limit_max[u]);
      if (!(ratio >= spec.near_limit)) continue;
      const double e = std::abs(prev.tau_predicted[u] - next.tau[u]);
      if (std::isnan(e)) continue;
      errors.push_back(e);
      Extreme(m, e, next.t_s, r.joint_names[u], false);
    }
  }
  m->counted = static_cast<int>(errors.size());
  if (errors.empty()) {
    m->valid = false;
    m->error = "no tick in the window whose measured |tau| is at least " +
               Format("%g", spec.near_limit) + " of its nominal limit (and whose previous tick "
               "has a status)";
    return;
  }
  if (spec.statistic == Statistic::kMedian) m->value = Quantile(&errors, 0.5);
  if (spec.statistic == Statistic::kP95) m->value = Quantile(&errors, 0.95);
}

// rows_bind_at_peak: the tick of the peak measured |tau| over `joints`, and
// the rows of the status before it (whose command produced that torque).
void RowsBindAtPeak(const RunRecord& r, const MetricSpec& spec, const std::vector<int>& joints,
                    std::size_t begin, std::size_t end, MetricValue* m) {
  double peak = -1.0;
  std::size_t at = 0;
  int joint = -1;
  for (std::size_t k = begin; k < end; ++k)
    for (int j : joints) {
      const double a = std::abs(r.samples[k].tau[static_cast<std::size_t>(j)]);
      if (a > peak) {
        peak = a;
        at = k;
        joint = j;
      }
    }
  if (joint < 0) return;
  const Sample& s = r.samples[at];
  m->t_s = s.t_s;
  m->detail = "peak |tau| " + Format("%.3f", peak) + " N m (" +
              r.joint_names[static_cast<std::size_t>(joint)] + " at " + Format("%.3f", s.t_s) +
              " s)";
  if (at == 0 || !r.samples[at - 1].has_status || r.samples[at - 1].seq != s.seq - 1) {
    m->error = m->detail + ": no status for the tick before it";
    return;
  }
  const Sample& before = r.samples[at - 1];
  std::vector<int> binding;
  for (const auto& b : spec.binding) binding.push_back(IndexOf(r.joint_names, b));
  if (binding.empty()) binding.push_back(joint);
  std::vector<std::string> all_rows, bound_rows;
  for (int b : binding) {
    if (b < 0) continue;
    all_rows.push_back(JointRow(r, before, b));
    if (RowIn(before.torque_row.size() > static_cast<std::size_t>(b) ? before.torque_row[b] : kRowOff,
              RowSet::kTorque))
      bound_rows.push_back(all_rows.back());
  }
  const std::string bound = model::Join(bound_rows), rows = model::Join(all_rows);
  m->valid = true;
  m->value = bound.empty() ? 0.0 : 1.0;
  m->where = bound.empty() ? "none (" + rows + " at " + Format("%.3f", before.t_s) + " s)" : bound;
}

}  // namespace

MetricValue EvaluateMetric(const RunRecord& record, const MetricSpec& spec) {
  MetricValue m;
  if (!ResolveTime(record, spec.from, &m.from_s, &m.error) ||
      !ResolveTime(record, spec.to, &m.to_s, &m.error))
    return m;
  std::vector<int> joints;
  if (!ResolveJoints(record, spec, m.from_s, m.to_s, &joints, &m.error)) return m;
  for (const auto& b : spec.binding)
    if (IndexOf(record.joint_names, b) < 0) {
      m.error = "joint '" + b + "' is not in the recorded state";
      return m;
    }
  const int task =
      spec.metric == Metric::kPeakAbsTaskError ? IndexOf(record.task_names, spec.task) : -1;
  if (spec.metric == Metric::kPeakAbsTaskError && task < 0) {
    m.error = "task '" + spec.task + "' is not recorded";
    return m;
  }
  const int constraint = spec.metric == Metric::kConstraintBindingTicks
                             ? IndexOf(record.constraint_names, spec.constraint)
                             : -1;
  if (spec.metric == Metric::kConstraintBindingTicks && constraint < 0) {
    m.error = "constraint '" + spec.constraint + "' is not recorded";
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
  const auto [begin, end] = Range(record, m.from_s, m.to_s);
  m.samples = static_cast<int>(end - begin);
  const bool count = MetricUnit(spec) == std::string("ticks") || spec.metric == Metric::kRefusedReferences;
  if (spec.metric == Metric::kTorquePredictionError) {
    PredictionError(record, spec, joints, begin, end, &m);
  } else if (spec.metric == Metric::kRowsBindAtPeak) {
    RowsBindAtPeak(record, spec, joints, begin, end, &m);
  }
  for (std::size_t k = begin; k < end; ++k) {
    const Sample& s = record.samples[k];
    switch (spec.metric) {
      case Metric::kPeakAbsTau:
        for (int j : joints) Extreme(&m, std::abs(s.tau[j]), s.t_s, record.joint_names[j], false);
        break;
      case Metric::kPeakAbsQd:
        for (int j : joints) Extreme(&m, std::abs(s.qd[j]), s.t_s, record.joint_names[j], false);
        break;
      case Metric::kPeakAbsTaskError: {
        const TaskSample& ts = s.tasks[static_cast<std::size_t>(task)];
        const Eigen::Vector3d e = PositionError(ts);
        double v = 0.0;
        switch (spec.axis) {
          case TaskAxis::kX: v = std::abs(e.x()); break;
          case TaskAxis::kY: v = std::abs(e.y()); break;
          case TaskAxis::kZ: v = std::abs(e.z()); break;
          case TaskAxis::kPosition: v = e.norm(); break;
          case TaskAxis::kOrientation: v = OrientationError(ts); break;
        }
        Extreme(&m, v, s.t_s, spec.task, false);
        break;
      }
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
          for (std::size_t l = 0; l < s.level_status.size() && why.empty(); ++l) {
            const int8_t st = s.level_status[l];
            if (st == kStatusSolved || (spec.allow_relaxed && st == kStatusRelaxed)) continue;
            why = "level " + std::to_string(l) + " status " + std::to_string(int{st});
          }
        }
        if (!why.empty()) {
          if (m.counted == 0) m.where = why + " at " + Format("%.3f", s.t_s) + " s";
          ++m.counted;
        }
        break;
      }
      case Metric::kBindingTicks:
      case Metric::kRelaxedTicks: {
        const int j = RowJoint(s, joints, spec.metric == Metric::kRelaxedTicks ? RowSet::kRelaxed
                                                                               : spec.rows);
        if (j >= 0) Count(&m, s.t_s, JointRow(record, s, j));
        break;
      }
      case Metric::kSelfContacts:
        if (s.self_contacts > 0)
          Count(&m, s.t_s,
                std::to_string(s.self_contacts) + " pair(s), deepest " +
                    (s.self_pair >= 0 && static_cast<std::size_t>(s.self_pair) < record.self_pairs.size()
                         ? record.self_pairs[static_cast<std::size_t>(s.self_pair)]
                         : std::string("?")) +
                    " " + Format("%.4f", s.self_distance_m) + " m");
        break;
      case Metric::kMinSelfDistance:
        if (std::isfinite(s.self_distance_m))
          Extreme(&m, s.self_distance_m, s.t_s,
                  s.self_pair >= 0 && static_cast<std::size_t>(s.self_pair) < record.self_pairs.size()
                      ? record.self_pairs[static_cast<std::size_t>(s.self_pair)]
                      : "?",
                  true);
        break;
      case Metric::kPeakOverLimit:
        if (!s.has_status) break;
        for (int j : joints) {
          const auto u = static_cast<std::size_t>(j);
          if (u < s.tau_limit_min.size())
            Extreme(&m, OverLimit(s.tau[u], s.tau_limit_min[u], s.tau_limit_max[u]), s.t_s,
                    record.joint_names[u], false);
        }
        break;
      case Metric::kTorqueFaults:
        if (!s.has_status) break;
        for (int j : joints) {
          const auto u = static_cast<std::size_t>(j);
          if (u < s.torque_fault.size() && s.torque_fault[u] != 0) {
            Count(&m, s.t_s, record.joint_names[u] + " " + FaultName(s.torque_fault[u]));
            break;
          }
        }
        break;
      case Metric::kMinTrajectoryRate:
        if (s.has_status) Extreme(&m, s.trajectory_rate, s.t_s, "", true);
        break;
      case Metric::kTrajectorySlowedTicks:
        if (s.has_status && s.trajectory_rate < 1.0)
          Count(&m, s.t_s, "rate " + Format("%.3f", s.trajectory_rate));
        break;
      case Metric::kRefusedReferences:
        for (const RefusedReference& r : s.refused_references)
          if (spec.task.empty() || r.task == spec.task) Count(&m, s.t_s, r.task + ": " + r.reason);
        break;
      case Metric::kConstraintBindingTicks:
        if (s.has_status && static_cast<std::size_t>(constraint) < s.constraint_binding.size() &&
            s.constraint_binding[static_cast<std::size_t>(constraint)] > 0)
          Count(&m, s.t_s,
                std::to_string(s.constraint_binding[static_cast<std::size_t>(constraint)]) +
                    " rows");
        break;
      case Metric::kTorquePredictionError:
      case Metric::kRowsBindAtPeak:
        break;
    }
  }
  if (count) {
    m.valid = m.samples > 0;
    m.value = m.counted;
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
    r.error = true;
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
  const std::string unit = MetricUnit(check.spec);
  r.message = Describe(check.spec, v) + ", expected " + op + " " + Format("%g", b) +
              (unit.empty() ? "" : " " + unit);
  return r;
}

CheckResult EvaluateComparison(const ComparisonConfig& cmp, const RunRecord& greater,
                               const RunRecord& lesser) {
  CheckResult r;
  r.name = cmp.name;
  r.run = greater.name + " vs " + lesser.name;
  for (const RunRecord* rec : {&greater, &lesser}) {
    if (rec->aborted) {
      r.error = true;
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
  const std::string unit = MetricUnit(cmp.spec);
  r.message = greater.name + ": " + Describe(cmp.spec, g) + "; " + lesser.name + ": " +
              Describe(cmp.spec, l) + "; expected " + greater.name + " > " + lesser.name +
              (cmp.margin > 0 ? " + " + Format("%g", cmp.margin) + (unit.empty() ? "" : " " + unit)
                              : std::string());
  return r;
}

}  // namespace wbc::scenario
