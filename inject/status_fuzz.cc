#include "inject/status_fuzz.h"

namespace wbc::inject {
namespace {

template <class T>
std::vector<T> Small(FuzzRandom& r, int32_t n, int64_t lo, int64_t hi) {
  std::vector<T> out;
  for (int32_t i = 0; i < n; ++i) out.push_back(static_cast<T>(r.Int(lo, hi)));
  return out;
}

std::vector<std::string> Names(FuzzRandom& r, const std::vector<std::string>& real, int32_t n) {
  std::vector<std::string> out;
  for (int32_t i = 0; i < n; ++i) out.push_back(r.Name(real));
  return out;
}

}  // namespace

void Randomize(FuzzRandom& r, const WireNames& names, wbc::controller_status_t* m) {
  m->utime = r.Counter();
  m->seq = r.Counter();
  m->sender = r.Id();
  m->state_seq = r.Counter();
  m->mode = static_cast<int8_t>(r.Int(-1, 3));
  m->fault = r.Name({}, 1.0);
  m->tick_time_us = r.Value(1e5);
  m->num_levels = static_cast<int32_t>(r.Int(0, 6));
  m->level_time_us = Values(r, m->num_levels, 1e5);
  m->level_status = Small<int8_t>(r, m->num_levels, -1, 6);
  m->level_iterations = Small<int32_t>(r, m->num_levels, -10, 1000);
  m->relaxed = r.Chance(0.5);
  m->num_joints = JointCount(r, names);
  m->joint_name = JointNames(r, names, m->num_joints);
  m->tau_predicted = Values(r, m->num_joints, 100.0);
  m->tau_limit_min = Values(r, m->num_joints, 100.0);
  m->tau_limit_max = Values(r, m->num_joints, 100.0);
  m->tau_min = Values(r, m->num_joints, 100.0);
  m->tau_max = Values(r, m->num_joints, 100.0);
  m->torque_row = Small<int8_t>(r, m->num_joints, -1, 6);
  m->torque_fault = Small<int8_t>(r, m->num_joints, 0, 3);
  m->trajectory_rate = r.Value(2.0);
  m->num_constraints = static_cast<int32_t>(r.Int(0, 6));
  m->constraint_name = Names(r, names.tasks, m->num_constraints);
  m->constraint_enabled = Small<int8_t>(r, m->num_constraints, 0, 1);
  m->constraint_binding = Small<int32_t>(r, m->num_constraints, -5, 100);
  m->num_tasks = static_cast<int32_t>(r.Int(0, 6));
  m->task_name = Names(r, names.tasks, m->num_tasks);
  m->task_error = Values(r, m->num_tasks, 1.0);
  m->num_references = static_cast<int32_t>(r.Int(0, 20));  // MAX_REFERENCES is 16
  m->reference_utime = Small<int64_t>(r, m->num_references, -1000, int64_t{1} << 40);
  m->reference_task = Names(r, names.tasks, m->num_references);
  m->reference_accepted = Small<int8_t>(r, m->num_references, 0, 1);
  m->reference_error = Names(r, {}, m->num_references);
  m->references_unreported = static_cast<int32_t>(r.Int(-10, 100));
  m->references_accepted = r.Counter();
  m->references_refused = r.Counter();
  m->num_fault_kinds = static_cast<int32_t>(r.Int(0, 40));  // MAX_FAULT_KINDS is 32
  m->fault_kind = Names(r, {}, m->num_fault_kinds);
  m->fault_count = Small<int64_t>(r, m->num_fault_kinds, -10, 1000000);
  m->num_recent_faults = static_cast<int32_t>(r.Int(0, 10));  // MAX_RECENT_FAULTS is 8
  m->recent_fault = Names(r, {}, m->num_recent_faults);
  RandomTag(r, m);
}

void Mutate(FuzzRandom& r, wbc::controller_status_t* m) {
  for (int64_t k = r.Int(1, 3); k > 0; --k) {
    switch (r.Int(0, 6)) {
      case 0:
        for (double& t : m->tau_predicted) t *= GrossFactor(r);
        break;
      case 1:  // limits widened or inverted
        for (double& t : m->tau_limit_max) t *= GrossFactor(r);
        break;
      case 2:
        for (auto& s : m->level_status) s = wbc::controller_status_t::STATUS_ERROR;
        break;
      case 3: m->utime = WrapAdd(m->utime, UtimeLeap(r)); break;
      case 4: m->seq = SeqBump(r, m->seq); break;
      case 5: m->sender = r.Id(); break;
      default: m->state_seq = SeqBump(r, m->state_seq); break;
    }
  }
}

void Retime(FuzzRandom& r, const wbc::controller_status_t& live, wbc::controller_status_t* m) {
  RetimeAnswer(r, live, m);
}

void Nudge(FuzzRandom& r, wbc::controller_status_t* m) {
  NudgeScale(r, 0.05, &m->tau_predicted);
  NudgeScale(r, 0.05, &m->tau_min);
  NudgeScale(r, 0.05, &m->tau_max);
  NudgeScale(r, 0.05, &m->task_error);
}

// An empty status: fingerprint 8, utime, seq, sender, state_seq 8 each,
// mode 1, fault "" 5, tick_time_us 8: num_levels; its three arrays
// (empty), relaxed 1: num_joints.
int NegateCount(FuzzRandom& r, wbc::controller_status_t* m) {
  *m = wbc::controller_status_t{};
  constexpr int kNumLevels = 8 + 4 * 8 + 1 + 5 + 8;
  return r.Chance(0.5) ? kNumLevels : kNumLevels + 4 + 1;
}

}  // namespace wbc::inject
