#pragma once
// Test support: synthetic recorded runs with known extremes.

#include <cmath>
#include <limits>
#include <string>

#include "scenario/run_record.h"

namespace wbc::scenario::test {

// n ticks at dt_s; joints A, B; task T; feet F1, F2. tau_A = amp_a sin(pi t / T_end),
// tau_B = -amp_b t / T_end; base z = 0.5 - 0.1 t / T_end; T's reference z =
// 1 - 0.2 t (NaN for t < ref_from_s), measured z = ref - lag * t; F1 slips
// 0.001 t, F2 stays. Every tick has a SOLVED 2-level status.
inline RunRecord MakeRecord(const std::string& name, int n = 1001, double dt_s = 0.001,
                            double amp_a = 10.0, double amp_b = 5.0, double lag = 0.01,
                            double ref_from_s = 0.0) {
  RunRecord r;
  r.name = name;
  r.joint_names = {"A", "B"};
  r.task_names = {"T"};
  r.foot_frames = {"F1", "F2"};
  const double t_end = (n - 1) * dt_s;
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.t_s = i * dt_s;
    s.utime = 1000000 + static_cast<int64_t>(std::llround(s.t_s * 1e6));
    s.seq = 100 + i;
    s.q = {0.1 * s.t_s, -0.2};
    s.qd = {0.1, 0.0};
    s.tau = {amp_a * std::sin(M_PI * s.t_s / t_end), -amp_b * s.t_s / t_end};
    s.base_position[2] = 0.5 - 0.1 * s.t_s / t_end;
    const double ref = s.t_s < ref_from_s ? std::numeric_limits<double>::quiet_NaN() : 1.0 - 0.2 * s.t_s;
    TaskSample task;
    task.p_ref[2] = ref;
    task.p[2] = 1.0 - 0.2 * s.t_s - lag * s.t_s;
    s.tasks = {task};
    s.foot_slip = {0.001 * s.t_s, 0.0};
    s.has_status = true;
    s.level_status = {kStatusSolved, kStatusSolved};
    r.samples.push_back(s);
  }
  r.marks["mid"] = 0.5 * t_end;
  r.marks["mid.end"] = 0.75 * t_end;
  r.wall_time_s = 2.0;
  return r;
}

}  // namespace wbc::scenario::test
