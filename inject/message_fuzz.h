#pragma once
// What every type family of generators (state_fuzz.h, command_fuzz.h,
// reference_fuzz.h, status_fuzz.h, report_fuzz.h, signal_fuzz.h) provides
// for each of its wbc types Msg, as overloads in wbc::inject, and the
// helpers they share:
//
//   void Randomize(FuzzRandom&, const WireNames&, Msg*)
//       a well-typed message (its arrays as long as its counts, so that
//       EncodeMessage takes it) with random values: NaN, inf, huge,
//       negative, invented and real names, out-of-range enums;
//   void Mutate(FuzzRandom&, Msg*)
//       a real message changed grossly in one to three fields: scaled
//       wrenches and torques, shifted joints, utime leaps, seq bumps,
//       another session or sender id, ...;
//   void Retime(FuzzRandom&, const Msg& live, Msg*)
//       the identity of the live stream (session, sender) and the next
//       plausible seq and utime after `live`, the latest real message:
//       what makes a spoof or a replay look like the live sender's next;
//   void Nudge(FuzzRandom&, Msg*)
//       values altered slightly (a few per cent, a few millimetres or
//       milliradians), the rest kept;
//   int NegateCount(FuzzRandom&, Msg*)
//       the message made one whose encoding has a count at the offset
//       returned (bytes from the start of the encoding, fingerprint
//       included) with that count 0 and every array before it empty, so
//       that the caller can write a negative count there
//       (garbage_payloads.h); -1 for a type without counts.
//
// A spoof is Retime + Nudge of a copy of the live message; a replay is a
// logged message retimed, mutated or nudged (TypedChannel::EncodeReplayed).

#include <cstdint>
#include <string>
#include <vector>

#include "inject/fuzz_random.h"
#include "inject/wire_names.h"

namespace wbc::inject {

// A joint count: the real one mostly, else anything in [0, 40].
int32_t JointCount(FuzzRandom& r, const WireNames& names);
// n joint names: the real ones in order, shuffled, or partly invented.
std::vector<std::string> JointNames(FuzzRandom& r, const WireNames& names, int32_t n);
// n values from r.Value(scale).
std::vector<double> Values(FuzzRandom& r, int32_t n, double scale);
// A gross factor: 0, -1, 10, 1000, 1e9 or Hostile().
double GrossFactor(FuzzRandom& r);
// A utime leap, microseconds: +-0.2 s to +-100 s, or far into the past.
int64_t UtimeLeap(FuzzRandom& r);
// A seq bump: back by 1 to 10, forward by 2 to 1e6, or to 0 or INT64_MAX.
int64_t SeqBump(FuzzRandom& r, int64_t seq);
// Each entry times (1 + e), |e| <= fraction, or plus |e| <= absolute.
void NudgeScale(FuzzRandom& r, double fraction, std::vector<double>* values);
void NudgeShift(FuzzRandom& r, double absolute, std::vector<double>* values);
// a + b wrapping around (a forged seq or utime may sit at the int64 limits).
// No tag, a tag of the right size with random bytes (a forgery: no key
// makes it), or one of another size; for every type with auth_tag fields.
template <class Msg>
void RandomTag(FuzzRandom& r, Msg* m) {
  m->auth_tag_size = static_cast<int32_t>(r.Chance(0.5) ? 0 : r.Chance(0.7) ? 32 : r.Int(1, 64));
  m->auth_tag.clear();
  for (int32_t i = 0; i < m->auth_tag_size; ++i) m->auth_tag.push_back(static_cast<uint8_t>(r.Bits()));
}

inline int64_t WrapAdd(int64_t a, int64_t b) {
  return static_cast<int64_t>(static_cast<uint64_t>(a) + static_cast<uint64_t>(b));
}

// Retime of an answer to a state (a command, a status): the live sender's
// next seq, answering the live one's state or the next, 0.5 to 2 ms later.
template <class Msg>
void RetimeAnswer(FuzzRandom& r, const Msg& live, Msg* m) {
  m->sender = live.sender;
  m->seq = WrapAdd(live.seq, 1);
  m->state_seq = WrapAdd(live.state_seq, r.Int(0, 1));
  m->utime = WrapAdd(live.utime, r.Int(500, 2000));
}

}  // namespace wbc::inject
