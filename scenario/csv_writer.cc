#include "scenario/csv_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wbc::scenario {

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::vector<std::string> CsvColumns(const std::vector<std::string>& joint_names,
                                    const std::vector<std::string>& task_names,
                                    const std::vector<std::string>& foot_frames,
                                    int num_levels) {
  std::vector<std::string> c{"t_s", "utime", "seq", "base_x", "base_y", "base_z"};
  for (const auto& t : task_names) {
    c.push_back(t + "_z_ref");
    c.push_back(t + "_z");
    c.push_back(t + "_z_err");
  }
  for (const auto& f : foot_frames) c.push_back(f + "_slip");
  for (const char* prefix : {"q_", "qd_", "tau_"})
    for (const auto& j : joint_names) c.push_back(prefix + j);
  c.push_back("status_ok");
  c.push_back("relaxed");
  c.push_back("mode");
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
  if (std::isnan(v)) {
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
  const auto columns =
      CsvColumns(record.joint_names, record.task_names, record.foot_frames, levels);
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  for (const auto& s : record.samples) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.6f", s.t_s);
    out << buf << "," << s.utime << "," << s.seq;
    for (double p : s.base_position) Number(out, p);
    for (std::size_t t = 0; t < record.task_names.size(); ++t) {
      Number(out, s.task_z_ref[t]);
      Number(out, s.task_z[t]);
      Number(out, s.task_z_ref[t] - s.task_z[t]);
    }
    for (double slip : s.foot_slip) Number(out, slip);
    for (const auto* v : {&s.q, &s.qd, &s.tau})
      for (double x : *v) Number(out, x);
    if (s.has_status) {
      bool ok = true;
      for (int8_t l : s.level_status) ok = ok && l == kStatusSolved;
      out << "," << (ok ? 1 : 0) << "," << (s.relaxed ? 1 : 0) << "," << int{s.mode};
      for (int k = 0; k < levels; ++k) {
        out << ",";
        if (k < static_cast<int>(s.level_status.size())) out << int{s.level_status[k]};
      }
    } else {
      out << ",,,";
      for (int k = 0; k < levels; ++k) out << ",";
    }
    out << "\n";
  }
  if (!out) throw std::runtime_error("writing the CSV failed (disk full or closed stream?)");
}

}  // namespace wbc::scenario
