#include "inject/signal_fuzz.h"

namespace wbc::inject {

void Randomize(FuzzRandom& r, const WireNames&, wbc::state_ack_t* m) {
  m->utime = r.Counter();
  m->state_seq = r.Counter();
  RandomTag(r, m);
}

void Mutate(FuzzRandom& r, wbc::state_ack_t* m) {
  if (r.Chance(0.5)) m->state_seq = SeqBump(r, m->state_seq);
  else m->utime = WrapAdd(m->utime, UtimeLeap(r));
}

// The acknowledgement of the state after `live`'s, ahead of the runner.
void Retime(FuzzRandom& r, const wbc::state_ack_t& live, wbc::state_ack_t* m) {
  m->state_seq = WrapAdd(live.state_seq, 1);
  m->utime = WrapAdd(live.utime, r.Int(500, 2000));
}

void Nudge(FuzzRandom& r, wbc::state_ack_t* m) { m->utime = WrapAdd(m->utime, r.Int(-5, 5)); }

int NegateCount(FuzzRandom&, wbc::state_ack_t*) { return -1; }

void Randomize(FuzzRandom& r, const WireNames&, wbc::estop_t* m) {
  m->utime = r.Counter();
  m->action = static_cast<int8_t>(r.Int(-128, 127));
  m->reason = r.Name({}, 1.0);
}

void Mutate(FuzzRandom& r, wbc::estop_t* m) {
  m->action = static_cast<int8_t>(r.Int(-128, 127));
  m->utime = WrapAdd(m->utime, UtimeLeap(r));
}

void Retime(FuzzRandom& r, const wbc::estop_t& live, wbc::estop_t* m) {
  m->utime = WrapAdd(live.utime, r.Int(1000, 100000));
}

void Nudge(FuzzRandom&, wbc::estop_t* m) { m->reason += "."; }

int NegateCount(FuzzRandom&, wbc::estop_t*) { return -1; }

void Disarm(FuzzRandom& r, wbc::estop_t* m) {
  while (m->action == wbc::estop_t::ACTION_STOP)
    m->action = static_cast<int8_t>(r.Chance(0.5) ? wbc::estop_t::ACTION_RESET : r.Int(-128, 127));
}

}  // namespace wbc::inject
