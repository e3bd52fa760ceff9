#include "scenario/csv_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wbc::scenario {

std::vector<std::string> CsvColumns(const std::vector<std::string>& joint_names,
                                    const std::vector<std::string>& task_names,
                                    const std::vector<std::string>& foot_frames,
                                    const std::vector<std::string>& constraint_names,
                                    int num_levels) {
  std::vector<std::string> c{"t_s", "utime", "seq", "base_x", "base_y", "base_z"};
  for (const auto& t : task_names) {
    for (const char* suffix :
         {"_x_ref", "_y_ref", "_z_ref", "_x", "_y", "_z", "_x_err", "_y_err", "_z_err", "_pos_err",
          "_qw_ref", "_qx_ref", "_qy_ref", "_qz_ref", "_qw", "_qx", "_qy", "_qz", "_rot_err"})
      c.push_back(t + suffix);
  }
  for (const auto& f : foot_frames) c.push_back(f + "_slip");
  c.push_back("self_contacts");
  c.push_back("self_distance");
  for (const char* prefix : {"q_", "qd_", "tau_"})
    for (const auto& j : joint_names) c.push_back(prefix + j);
  for (const char* s : {"status_ok", "relaxed", "mode", "trajectory_rate"}) c.push_back(s);
  for (const char* prefix : {"tau_pred_", "tau_lo_", "tau_hi_", "row_", "fault_"})
    for (const auto& j : joint_names) c.push_back(prefix + j);
  for (const auto& k : constraint_names) c.push_back("binding_" + k);
  for (int k = 0; k < num_levels; ++k) c.push_back("level" + std::to_string(k) + "_status");
  return c;
}

int CsvNumLevels(const RunRecord& record) {
  int n = 0;
  for (const auto& s : record.samples)
    if (s.has_status) n = std::max(n, static_cast<int>(s.level_status.size()));
  return n;
}

namespace {
void Number(std::ostream& out, double v) {
  if (!std::isfinite(v)) {
    out << ",nan";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof(buf), ",%.9g", v);
  out << buf;
}
}  // namespace

void WriteCsv(const RunRecord& record, std::ostream& out) {
  const int levels = CsvNumLevels(record);
  const auto columns = CsvColumns(record.joint_names, record.task_names, record.foot_frames,
                                  record.constraint_names, levels);
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  const std::size_t n = record.joint_names.size();
  const std::size_t n_status = 4 + 5 * n + record.constraint_names.size();
  for (const auto& s : record.samples) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.6f", s.t_s);
    out << buf << "," << s.utime << "," << s.seq;
    for (double p : s.base_position) Number(out, p);
    for (std::size_t t = 0; t < record.task_names.size(); ++t) {
      const TaskSample& task = s.tasks[t];
      const Eigen::Vector3d e = PositionError(task);
      for (double v : task.p_ref) Number(out, v);
      for (double v : task.p) Number(out, v);
      for (int k = 0; k < 3; ++k) Number(out, e[k]);
      Number(out, e.norm());
      for (double v : task.quat_ref) Number(out, v);
      for (double v : task.quat) Number(out, v);
      Number(out, OrientationError(task));
    }
    for (double slip : s.foot_slip) Number(out, slip);
    out << "," << s.self_contacts;
    Number(out, s.self_distance_m);
    for (const auto* v : {&s.q, &s.qd, &s.tau})
      for (double x : *v) Number(out, x);
    if (s.has_status) {
      bool ok = true;
      for (int8_t l : s.level_status) ok = ok && l == kStatusSolved;
      out << "," << (ok ? 1 : 0) << "," << (s.relaxed ? 1 : 0) << "," << int{s.mode};
      Number(out, s.trajectory_rate);
      for (const auto* v : {&s.tau_predicted, &s.tau_min, &s.tau_max})
        for (std::size_t j = 0; j < n; ++j) Number(out, j < v->size() ? (*v)[j] : kNaN);
      for (const auto* v : {&s.torque_row, &s.torque_fault})
        for (std::size_t j = 0; j < n; ++j) out << "," << (j < v->size() ? int{(*v)[j]} : 0);
      for (std::size_t k = 0; k < record.constraint_names.size(); ++k) {
        const int b = k < s.constraint_binding.size() ? s.constraint_binding[k] : -1;
        out << ",";
        if (b >= 0) out << b;
      }
      for (int k = 0; k < levels; ++k) {
        out << ",";
        if (k < static_cast<int>(s.level_status.size())) out << int{s.level_status[k]};
      }
    } else {
      for (std::size_t k = 0; k < n_status + static_cast<std::size_t>(levels); ++k) out << ",";
    }
    out << "\n";
  }
  if (!out) throw std::runtime_error("writing the CSV failed (disk full or closed stream?)");
}

}  // namespace wbc::scenario
