#include "ctl/status_table.h"

#include <cstdio>

#include "wbc/joint_command_t.hpp"

namespace wbc::ctl {
namespace {

using S = wbc::controller_status_t;

// printf into a std::string.
template <class... Args>
std::string Format(const char* format, Args... args) {
  char line[512];
  std::snprintf(line, sizeof(line), format, args...);
  return line;
}

template <class Vector>
bool Has(const Vector& v, int i) {
  return i >= 0 && static_cast<std::size_t>(i) < v.size();
}

bool RowBinds(int8_t row) {
  return row == S::TORQUE_ROW_LOWER || row == S::TORQUE_ROW_UPPER ||
         row == S::TORQUE_ROW_STATIC || row == S::TORQUE_ROW_RELAXED;
}

std::string FaultName(int8_t fault) {
  std::string out;
  if (fault & S::TORQUE_FAULT_PREDICTED) out += " predicted";
  if (fault & S::TORQUE_FAULT_MEASURED) out += " measured";
  return out.empty() ? "" : "  fault:" + out;
}

}  // namespace

const char* CommandModeName(int8_t mode) {
  switch (mode) {
    case wbc::joint_command_t::MODE_HOLD: return "hold";
    case wbc::joint_command_t::MODE_TRACK: return "track";
    case wbc::joint_command_t::MODE_DAMP: return "damp";
  }
  return "unknown";
}

const char* LevelStatusName(int8_t status) {
  switch (status) {
    case S::STATUS_SOLVED: return "solved";
    case S::STATUS_RELAXED: return "relaxed";
    case S::STATUS_INFEASIBLE: return "infeasible";
    case S::STATUS_MAX_ITER: return "max-iter";
    case S::STATUS_ERROR: return "error";
    case S::STATUS_STALE_STATE: return "stale";
  }
  return "unknown";
}

const char* TorqueRowName(int8_t row) {
  switch (row) {
    case S::TORQUE_ROW_OFF: return "off";
    case S::TORQUE_ROW_FREE: return "free";
    case S::TORQUE_ROW_LOWER: return "lower";
    case S::TORQUE_ROW_UPPER: return "upper";
    case S::TORQUE_ROW_STATIC: return "static";
    case S::TORQUE_ROW_RELAXED: return "relaxed";
  }
  return "unknown";
}

bool IsLimitedJoint(const S& status, int j, const std::map<std::string, double>& effort) {
  if (!Has(status.joint_name, j) || !Has(status.tau_limit_min, j) || !Has(status.tau_limit_max, j))
    return false;
  const auto it = effort.find(status.joint_name[j]);
  if (it == effort.end()) return false;
  constexpr double kTolerance_Nm = 1e-6;
  return status.tau_limit_max[j] < it->second - kTolerance_Nm ||
         status.tau_limit_min[j] > -it->second + kTolerance_Nm;
}

std::string FormatStatusTable(const S& s, const StatusView& view) {
  std::string out;
  if (view.age_s >= kStaleAge_s) {
    out += Format("no WBC_STATUS for %.1f s: the last one follows\n", view.age_s);
  }
  out += Format("wbcd t = %.3f s  seq %lld (state %lld)  mode %s  tick %.1f us  trajectory rate %.2f\n",
                s.utime * 1e-6, static_cast<long long>(s.seq), static_cast<long long>(s.state_seq),
                CommandModeName(s.mode), s.tick_time_us, s.trajectory_rate);

  out += "\nlevel  status      time_us  iterations\n";
  for (int k = 0; k < s.num_levels; ++k) {
    if (!Has(s.level_status, k) || !Has(s.level_time_us, k) || !Has(s.level_iterations, k)) break;
    out += Format("%5d  %-10s %8.1f  %10d\n", k, LevelStatusName(s.level_status[k]),
                  s.level_time_us[k], s.level_iterations[k]);
  }
  if (s.relaxed) out += "(the stack relaxed this tick)\n";

  out += "\njoint          tau_predicted   tau_min   tau_max   limit              row\n";
  int listed = 0;
  for (int j = 0; j < s.num_joints; ++j) {
    if (!Has(s.joint_name, j) || !Has(s.tau_predicted, j) || !Has(s.tau_min, j) ||
        !Has(s.tau_max, j) || !Has(s.tau_limit_min, j) || !Has(s.tau_limit_max, j) ||
        !Has(s.torque_row, j) || !Has(s.torque_fault, j))
      break;
    if (!IsLimitedJoint(s, j, view.effort) && !RowBinds(s.torque_row[j]) && s.torque_fault[j] == 0)
      continue;
    ++listed;
    const std::string limit = Format("[%.2f, %.2f]", s.tau_limit_min[j], s.tau_limit_max[j]);
    out += Format("%-14s %13.2f %9.2f %9.2f   %-18s %s%s\n", s.joint_name[j].c_str(),
                  s.tau_predicted[j], s.tau_min[j], s.tau_max[j], limit.c_str(),
                  TorqueRowName(s.torque_row[j]), FaultName(s.torque_fault[j]).c_str());
  }
  if (listed == 0) out += "(no limited joint)\n";

  out += "\ntask                     error\n";
  for (int t = 0; t < s.num_tasks; ++t) {
    if (!Has(s.task_name, t) || !Has(s.task_error, t)) break;
    out += Format("%-20s %9.5f\n", s.task_name[t].c_str(), s.task_error[t]);
  }

  out += "\nconstraints:";
  for (int c = 0; c < s.num_constraints; ++c) {
    if (!Has(s.constraint_name, c) || !Has(s.constraint_enabled, c) || !Has(s.constraint_binding, c))
      break;
    out += Format("%s %s %s", c == 0 ? "" : ",", s.constraint_name[c].c_str(),
                  s.constraint_enabled[c] ? "on" : "off");
    if (s.constraint_binding[c] > 0) out += Format(" (%d binding)", s.constraint_binding[c]);
  }
  out += "\n";

  if (!s.fault.empty()) {
    out += "fault: " + s.fault + "\n";
  } else if (!view.last_fault.empty()) {
    // (Not through Format's buffer: a fault may be long.)
    out += "fault: none (last: " + view.last_fault +
           Format(", at t = %.3f s)\n", view.last_fault_utime * 1e-6);
  } else {
    out += "fault: none\n";
  }
  out += Format("references: %lld accepted, %lld refused\n",
                static_cast<long long>(s.references_accepted),
                static_cast<long long>(s.references_refused));
  return out;
}

}  // namespace wbc::ctl
