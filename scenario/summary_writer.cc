#include "scenario/summary_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace wbc::scenario {
namespace {

std::string Num(double v, const char* fmt = "%.4f") {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

std::string Json(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void Pairs(std::ostream& out, const std::vector<std::pair<std::string, double>>& v) {
  out << "{";
  for (std::size_t i = 0; i < v.size(); ++i)
    out << (i ? ", " : "") << JsonString(v[i].first) << ": " << Json(v[i].second);
  out << "}";
}

// "40 (other_session 20, utime_leap 20)", "0".
std::string IgnoredText(const std::vector<IgnoredCount>& counts) {
  std::string out = std::to_string(Total(counts));
  for (std::size_t i = 0; i < counts.size(); ++i)
    out += (i ? ", " : " (") + counts[i].kind + " " + std::to_string(counts[i].count);
  return counts.empty() ? out : out + ")";
}

void IgnoredJson(std::ostream& out, const std::vector<IgnoredCount>& counts) {
  out << "{";
  for (std::size_t i = 0; i < counts.size(); ++i)
    out << (i ? ", " : "") << JsonString(counts[i].kind) << ": " << counts[i].count;
  out << "}";
}

const char* Outcome(const CheckResult& c) {
  return c.passed ? "PASS" : c.skipped ? "SKIP" : c.error ? "ERROR" : "FAIL";
}

void Check(std::ostream& out, const CheckResult& c) {
  out << "{\"name\": " << JsonString(c.name) << ", \"run\": " << JsonString(c.run)
      << ", \"passed\": " << (c.passed ? "true" : "false")
      << ", \"outcome\": \"" << Outcome(c) << "\", \"measured\": "
      << Json(c.measured) << ", \"message\": " << JsonString(c.message) << "}";
}

void Torques(std::ostream& out, const std::vector<JointTorqueSummary>& torques) {
  out << "[";
  for (std::size_t i = 0; i < torques.size(); ++i) {
    const auto& t = torques[i];
    out << (i ? ",\n        " : "\n        ") << "{\"joint\": " << JsonString(t.joint)
        << ", \"peak_abs_tau_nm\": " << Json(t.peak_abs_tau) << ", \"t_s\": " << Json(t.t_s)
        << ", \"limit_nm\": " << Json(t.limit) << ", \"over_limit\": " << Json(t.over_limit)
        << ", \"rows_known\": " << (t.rows_known ? "true" : "false") << ", \"bound_by\": [";
    for (std::size_t b = 0; b < t.bound_by.size(); ++b)
      out << (b ? ", " : "") << JsonString(t.bound_by[b]);
    out << "], \"prediction_error_nm\": {\"near_limit\": " << Json(t.near_limit)
        << ", \"ticks\": " << t.prediction_ticks << ", \"median\": " << Json(t.prediction_median)
        << ", \"p95\": " << Json(t.prediction_p95) << ", \"max\": " << Json(t.prediction_max)
        << "}}";
  }
  out << (torques.empty() ? "]" : "\n      ]");
}

}  // namespace

void WriteSummaryTable(const ScenarioReport& report, std::ostream& out) {
  std::vector<std::string> labels;
  std::vector<std::vector<std::string>> cells;  // [row][run]
  auto row = [&](const std::string& label, auto value) {
    labels.push_back(label);
    std::vector<std::string> r;
    for (const auto& s : report.summaries) r.push_back(value(s));
    cells.push_back(r);
  };
  row("ticks", [](const RunSummary& s) { return std::to_string(s.ticks); });
  row("sim time [s]", [](const RunSummary& s) { return Num(s.duration_s, "%.3f"); });
  if (!report.summaries.empty()) {
    const auto& first = report.summaries.front();
    for (std::size_t j = 0; j < first.peak_abs_tau.size(); ++j)
      row("peak |tau| " + first.peak_abs_tau[j].first + " [Nm]",
          [j](const RunSummary& s) { return Num(s.peak_abs_tau[j].second, "%.2f"); });
    for (std::size_t j = 0; j < first.peak_abs_qd.size(); ++j)
      row("peak |qd| " + first.peak_abs_qd[j].first + " [rad/s]",
          [j](const RunSummary& s) { return Num(s.peak_abs_qd[j].second, "%.3f"); });
    for (std::size_t t = 0; t < first.peak_abs_task_z_error.size(); ++t)
      row("peak |z err| " + first.peak_abs_task_z_error[t].first + " [m]",
          [t](const RunSummary& s) { return Num(s.peak_abs_task_z_error[t].second); });
    row("lowest base z [m]", [](const RunSummary& s) { return Num(s.min_base_height); });
    for (std::size_t f = 0; f < first.max_foot_slip.size(); ++f)
      row("slip " + first.max_foot_slip[f].first + " [m]",
          [f](const RunSummary& s) { return Num(s.max_foot_slip[f].second); });
  }
  row("solver failures", [](const RunSummary& s) { return std::to_string(s.solver_failures); });
  row("relaxed ticks", [](const RunSummary& s) { return std::to_string(s.relaxed_ticks); });
  row("missing status", [](const RunSummary& s) { return std::to_string(s.missing_status); });
  row("torque-row binding ticks", [](const RunSummary& s) { return std::to_string(s.binding_ticks); });
  row("relaxed-row ticks", [](const RunSummary& s) { return std::to_string(s.relaxed_row_ticks); });
  row("torque-fault ticks", [](const RunSummary& s) { return std::to_string(s.fault_ticks); });
  row("self-contact ticks", [](const RunSummary& s) { return std::to_string(s.self_contact_ticks); });
  row("least self distance [m]", [](const RunSummary& s) { return Num(s.min_self_distance_m); });
  row("lowest trajectory rate", [](const RunSummary& s) { return Num(s.min_trajectory_rate, "%.3f"); });
  row("slowed ticks", [](const RunSummary& s) { return std::to_string(s.trajectory_slowed_ticks); });
  row("ignored states", [](const RunSummary& s) { return std::to_string(Total(s.ignored_states)); });
  row("ignored statuses", [](const RunSummary& s) { return std::to_string(Total(s.ignored_statuses)); });
  std::size_t w0 = 0;
  for (const auto& l : labels) w0 = std::max(w0, l.size());
  std::vector<std::size_t> w;
  for (const auto& s : report.summaries) w.push_back(std::max<std::size_t>(s.name.size(), 8));
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%-*s", static_cast<int>(w0), "");
  out << buf;
  for (std::size_t r = 0; r < report.summaries.size(); ++r) {
    std::snprintf(buf, sizeof(buf), "  %*s", static_cast<int>(w[r]), report.summaries[r].name.c_str());
    out << buf;
  }
  out << "\n";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%-*s", static_cast<int>(w0), labels[i].c_str());
    out << buf;
    for (std::size_t r = 0; r < cells[i].size(); ++r) {
      std::snprintf(buf, sizeof(buf), "  %*s", static_cast<int>(w[r]), cells[i][r].c_str());
      out << buf;
    }
    out << "\n";
  }
}

namespace {

std::string TorqueLine(const JointTorqueSummary& t) {
  std::string out = t.joint + " " + Num(t.peak_abs_tau, "%.2f") + " N m at " + Num(t.t_s, "%.3f") +
                    " s";
  if (!std::isnan(t.over_limit))
    out += " (" + Num(t.over_limit, "%.3f") + " of " + Num(t.limit, "%g") + " N m)";
  if (!t.rows_known) {
    out += ", rows unknown (no status before it)";
  } else if (t.bound_by.empty()) {
    out += ", no row binding";
  } else {
    out += ", bound by";
    for (std::size_t i = 0; i < t.bound_by.size(); ++i) out += (i ? ", " : " ") + t.bound_by[i];
  }
  out += "; predicted vs next measured at >= " + Num(t.near_limit, "%g") + " of the limit: ";
  if (t.prediction_ticks == 0) return out + "no such tick";
  return out + "median " + Num(t.prediction_median, "%.3f") + ", p95 " +
         Num(t.prediction_p95, "%.3f") + ", max " + Num(t.prediction_max, "%.3f") + " N m over " +
         std::to_string(t.prediction_ticks) + " ticks";
}

}  // namespace

void WriteSummaryText(const ScenarioReport& report, std::ostream& out) {
  out << "scenario " << report.scenario << ": " << (report.Passed() ? "PASSED" : "FAILED") << "\n";
  for (const auto& s : report.summaries) {
    out << "run " << s.name << ": " << s.ticks << " ticks, " << Num(s.duration_s, "%.3f")
        << " s simulated, " << Num(s.wall_time_s, "%.1f") << " s wall";
    if (s.aborted) out << ", ABORTED: " << s.abort_reason;
    out << "\n";
    if (!s.torques.empty())
      out << "  peak torques (" << (s.torques_are_limited ? "limited joints" : "summary_joints")
          << "):\n";
    for (const auto& t : s.torques) out << "    " << TorqueLine(t) << "\n";
    out << "  self-contact ticks " << s.self_contact_ticks << " (least distance "
        << Num(s.min_self_distance_m) << " m" << (s.min_self_pair.empty() ? "" : ", " + s.min_self_pair)
        << "), relaxed-row ticks " << s.relaxed_row_ticks << ", torque-fault ticks " << s.fault_ticks
        << ", lowest trajectory rate " << Num(s.min_trajectory_rate, "%.3f") << " ("
        << s.trajectory_slowed_ticks << " ticks slowed)\n";
    if (Total(s.ignored_states) + Total(s.ignored_statuses) > 0)
      out << "  ignored (not from the run's children, or not continuing their stream): states "
          << IgnoredText(s.ignored_states) << ", statuses " << IgnoredText(s.ignored_statuses)
          << "\n";
    for (const auto& f : s.faults)
      out << "  fault in " << f.ticks << " ticks from " << Num(f.first_t_s, "%.3f") << " to "
          << Num(f.last_t_s, "%.3f") << " s, first: " << f.fault << "\n";
  }
  for (const auto* list : {&report.checks, &report.comparisons})
    for (const auto& c : *list)
      out << "  " << Outcome(c) << " " << c.run << " / " << c.name << ": " << c.message << "\n";
  out << "\n";
  WriteSummaryTable(report, out);
}

void WriteSummaryJson(const ScenarioReport& report, std::ostream& out) {
  out << "{\n  \"scenario\": " << JsonString(report.scenario)
      << ",\n  \"passed\": " << (report.Passed() ? "true" : "false") << ",\n  \"runs\": {";
  for (std::size_t r = 0; r < report.summaries.size(); ++r) {
    const auto& s = report.summaries[r];
    out << (r ? ",\n" : "\n") << "    " << JsonString(s.name) << ": {\n";
    out << "      \"ticks\": " << s.ticks << ",\n";
    out << "      \"duration_s\": " << Json(s.duration_s) << ",\n";
    out << "      \"wall_time_s\": " << Json(s.wall_time_s) << ",\n";
    out << "      \"aborted\": " << (s.aborted ? "true" : "false") << ",\n";
    out << "      \"abort_reason\": " << JsonString(s.abort_reason) << ",\n";
    out << "      \"peak_abs_tau_nm\": ";
    Pairs(out, s.peak_abs_tau);
    out << ",\n      \"peak_abs_qd_rad_s\": ";
    Pairs(out, s.peak_abs_qd);
    out << ",\n      \"peak_abs_task_z_error_m\": ";
    Pairs(out, s.peak_abs_task_z_error);
    out << ",\n      \"min_base_height_m\": " << Json(s.min_base_height);
    out << ",\n      \"max_foot_slip_m\": ";
    Pairs(out, s.max_foot_slip);
    out << ",\n      \"solver_failures\": " << s.solver_failures;
    out << ",\n      \"relaxed_ticks\": " << s.relaxed_ticks;
    out << ",\n      \"missing_status\": " << s.missing_status;
    out << ",\n      \"torques_of\": " << (s.torques_are_limited ? "\"limited\"" : "\"summary_joints\"");
    out << ",\n      \"torques\": ";
    Torques(out, s.torques);
    out << ",\n      \"binding_ticks\": " << s.binding_ticks;
    out << ",\n      \"relaxed_row_ticks\": " << s.relaxed_row_ticks;
    out << ",\n      \"torque_fault_ticks\": " << s.fault_ticks;
    out << ",\n      \"self_contact_ticks\": " << s.self_contact_ticks;
    out << ",\n      \"min_self_distance_m\": " << Json(s.min_self_distance_m);
    out << ",\n      \"min_self_pair\": " << JsonString(s.min_self_pair);
    out << ",\n      \"min_trajectory_rate\": " << Json(s.min_trajectory_rate);
    out << ",\n      \"trajectory_slowed_ticks\": " << s.trajectory_slowed_ticks;
    out << ",\n      \"faults\": [";
    for (std::size_t f = 0; f < s.faults.size(); ++f)
      out << (f ? ", " : "") << "{\"fault\": " << JsonString(s.faults[f].fault)
          << ", \"first_t_s\": " << Json(s.faults[f].first_t_s)
          << ", \"last_t_s\": " << Json(s.faults[f].last_t_s)
          << ", \"ticks\": " << s.faults[f].ticks << "}";
    out << "],\n      \"ignored_states\": ";
    IgnoredJson(out, s.ignored_states);
    out << ",\n      \"ignored_statuses\": ";
    IgnoredJson(out, s.ignored_statuses);
    out << "\n    }";
  }
  out << "\n  },\n  \"checks\": [";
  for (std::size_t i = 0; i < report.checks.size(); ++i) {
    out << (i ? ",\n    " : "\n    ");
    Check(out, report.checks[i]);
  }
  out << "\n  ],\n  \"comparisons\": [";
  for (std::size_t i = 0; i < report.comparisons.size(); ++i) {
    out << (i ? ",\n    " : "\n    ");
    Check(out, report.comparisons[i]);
  }
  out << "\n  ]\n}\n";
}

}  // namespace wbc::scenario
