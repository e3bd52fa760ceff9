#pragma once
// Test support: synthetic recorded runs with known extremes.

#include <cmath>
#include <limits>
#include <string>

#include "scenario/run_record.h"

namespace wbc::scenario::test {

// n ticks at dt_s; joints A, B (URDF effort 20 and 50 N m); task T; feet
// F1, F2; constraint torque_limits; one self-collision pair "L/R".
// tau_A = amp_a sin(pi t / T_end), tau_B = -amp_b t / T_end; base z =
// 0.5 - 0.1 t / T_end; T's reference (from ref_from_s on, NaN before):
// p = (0.3, -0.1, 1 - 0.2 t), identity orientation; measured: x = 0.3 + lag
// t / 2, y = -0.1, z = 1 - 0.2 t - lag t, rotated by lag t rad about x;
// F1 slips 0.001 t, F2 stays; the least self distance 0.01 m, no contact.
// Every tick has a SOLVED 2-level status: nominal limits A +-8 N m (limited:
// below its effort), B +-50 (its effort: not limited), bounds in force 0.85
// of them, rows FREE, no faults, trajectory_rate 1, torque_limits binding 0,
// and tau_predicted the next tick's measured tau exactly.
inline RunRecord MakeRecord(const std::string& name, int n = 1001, double dt_s = 0.001,
                            double amp_a = 10.0, double amp_b = 5.0, double lag = 0.01,
                            double ref_from_s = 0.0) {
  RunRecord r;
  r.name = name;
  r.joint_names = {"A", "B"};
  r.task_names = {"T"};
  r.foot_frames = {"F1", "F2"};
  r.joint_effort = {20.0, 50.0};
  r.constraint_names = {"torque_limits"};
  r.self_pairs = {"L/R"};
  const double t_end = (n - 1) * dt_s;
  auto tau_at = [&](double t) {
    return std::vector<double>{amp_a * std::sin(M_PI * t / t_end), -amp_b * t / t_end};
  };
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.t_s = i * dt_s;
    s.utime = 1000000 + static_cast<int64_t>(std::llround(s.t_s * 1e6));
    s.seq = 100 + i;
    s.q = {0.1 * s.t_s, -0.2};
    s.qd = {0.1, 0.0};
    s.tau = tau_at(s.t_s);
    s.base_position[2] = 0.5 - 0.1 * s.t_s / t_end;
    const double ref = s.t_s < ref_from_s ? std::numeric_limits<double>::quiet_NaN() : 1.0 - 0.2 * s.t_s;
    TaskSample task;
    const bool has_ref = !std::isnan(ref);
    task.p_ref[0] = has_ref ? 0.3 : ref;
    task.p_ref[1] = has_ref ? -0.1 : ref;
    task.p_ref[2] = ref;
    for (int k = 0; k < 4; ++k) task.quat_ref[k] = has_ref ? (k == 0 ? 1.0 : 0.0) : ref;
    task.p[0] = 0.3 + 0.5 * lag * s.t_s;
    task.p[1] = -0.1;
    task.p[2] = 1.0 - 0.2 * s.t_s - lag * s.t_s;
    task.quat[0] = std::cos(0.5 * lag * s.t_s);
    task.quat[1] = std::sin(0.5 * lag * s.t_s);
    task.quat[2] = task.quat[3] = 0.0;
    s.tasks = {task};
    s.self_contacts = 0;
    s.self_distance_m = 0.01;
    s.self_pair = 0;
    s.foot_slip = {0.001 * s.t_s, 0.0};
    s.has_status = true;
    s.level_status = {kStatusSolved, kStatusSolved};
    s.trajectory_rate = 1.0;
    s.tau_predicted = tau_at(s.t_s + dt_s);
    s.tau_limit_min = {-8.0, -50.0};
    s.tau_limit_max = {8.0, 50.0};
    s.tau_min = {-6.8, -42.5};
    s.tau_max = {6.8, 42.5};
    s.torque_row = {kRowFree, kRowFree};
    s.torque_fault = {0, 0};
    s.constraint_binding = {0};
    r.samples.push_back(s);
  }
  r.marks["mid"] = 0.5 * t_end;
  r.marks["mid.end"] = 0.75 * t_end;
  r.wall_time_s = 2.0;
  return r;
}

}  // namespace wbc::scenario::test
