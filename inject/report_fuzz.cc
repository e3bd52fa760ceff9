#include "inject/report_fuzz.h"

#include <array>

namespace wbc::inject {
namespace {

// The supervisor's counters, in the message's order.
std::array<int64_t*, 11> Counters(wbc::supervisor_status_t* m) {
  return {&m->commands,         &m->rejected,       &m->foreign,       &m->ignored,
          &m->unauthenticated,  &m->replayed,       &m->clamped_commands,
          &m->clamped_joints,   &m->clamped_gains,  &m->expired_periods, &m->estops};
}

}  // namespace

void Randomize(FuzzRandom& r, const WireNames&, wbc::supervisor_status_t* m) {
  m->utime = r.Counter();
  m->mode = static_cast<int8_t>(r.Int(-1, 9));
  for (int64_t* counter : Counters(m)) *counter = r.Counter();
}

void Mutate(FuzzRandom& r, wbc::supervisor_status_t* m) {
  if (r.Chance(0.5)) m->mode = static_cast<int8_t>(r.Int(-1, 9));
  else m->utime = WrapAdd(m->utime, UtimeLeap(r));
  const auto counters = Counters(m);
  *counters[static_cast<std::size_t>(r.Int(0, counters.size() - 1))] = r.Counter();
}

void Retime(FuzzRandom& r, const wbc::supervisor_status_t& live, wbc::supervisor_status_t* m) {
  m->utime = WrapAdd(live.utime, r.Int(1000, 100000));  // published every 100 ms
}

void Nudge(FuzzRandom& r, wbc::supervisor_status_t* m) { m->commands += r.Int(-2, 2); }

int NegateCount(FuzzRandom&, wbc::supervisor_status_t*) { return -1; }

void Randomize(FuzzRandom& r, const WireNames&, wbc::bridge_status_t* m) {
  m->utime = r.Counter();
  m->driver = r.Name({"udp"});
  m->link_up = static_cast<int8_t>(r.Int(-1, 2));
  m->frames_received = r.Counter();
  m->frames_lost = r.Counter();
  m->frames_rejected = r.Counter();
  m->targets_sent = r.Counter();
  m->link_downs = r.Counter();
  m->loss_fraction = r.Value(1.0);
  m->latency_ms = r.Value(100.0);
  m->max_latency_ms = r.Value(1000.0);
  m->feet_in_contact = static_cast<int32_t>(r.Int(-1, 3));
  m->frames_without_contact = r.Counter();
}

void Mutate(FuzzRandom& r, wbc::bridge_status_t* m) {
  switch (r.Int(0, 3)) {
    case 0: m->link_up = static_cast<int8_t>(!m->link_up); break;
    case 1: m->loss_fraction *= GrossFactor(r); break;
    case 2: m->frames_lost = r.Counter(); break;
    default: m->utime = WrapAdd(m->utime, UtimeLeap(r)); break;
  }
}

void Retime(FuzzRandom& r, const wbc::bridge_status_t& live, wbc::bridge_status_t* m) {
  m->utime = WrapAdd(live.utime, r.Int(1000, 100000));
}

void Nudge(FuzzRandom& r, wbc::bridge_status_t* m) {
  m->latency_ms *= 1.0 + r.Uniform(-0.05, 0.05);
  m->frames_received += r.Int(0, 5);
}

int NegateCount(FuzzRandom&, wbc::bridge_status_t*) { return -1; }

void Randomize(FuzzRandom& r, const WireNames& names, wbc::plan_check_t* m) {
  m->reference_utime = r.Counter();
  m->task = r.Name(names.tasks);
  m->feasible = r.Chance(0.5);
  m->solved = r.Chance(0.5);
  m->max_residual = r.Value(1.0);
  m->num_binding = static_cast<int32_t>(r.Int(0, 8));
  m->binding = JointNames(r, names, m->num_binding);
  m->solve_time_ms = r.Value(1000.0);
  m->iterations = static_cast<int32_t>(r.Int(-10, 10000));
  m->status = r.Name({"Solve_Succeeded", "Infeasible_Problem_Detected"});
}

void Mutate(FuzzRandom& r, wbc::plan_check_t* m) {
  switch (r.Int(0, 2)) {
    case 0: m->feasible = !m->feasible; break;
    case 1: m->max_residual *= GrossFactor(r); break;
    default: m->reference_utime = WrapAdd(m->reference_utime, UtimeLeap(r)); break;
  }
}

void Retime(FuzzRandom&, const wbc::plan_check_t& live, wbc::plan_check_t* m) {
  m->reference_utime = live.reference_utime;  // an answer to the same reference
}

void Nudge(FuzzRandom& r, wbc::plan_check_t* m) {
  m->max_residual *= 1.0 + r.Uniform(-0.05, 0.05);
  m->solve_time_ms *= 1.0 + r.Uniform(-0.05, 0.05);
}

// fingerprint 8, reference_utime 8, task "" 5, feasible 1, solved 1,
// max_residual 8: num_binding.
int NegateCount(FuzzRandom&, wbc::plan_check_t* m) {
  m->task.clear();
  m->num_binding = 0;
  m->binding.clear();
  return 8 + 8 + 5 + 1 + 1 + 8;
}

}  // namespace wbc::inject
