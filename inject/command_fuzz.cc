#include "inject/command_fuzz.h"

namespace wbc::inject {
namespace {

// A mode: the three valid ones mostly, else any int8.
int8_t Mode(FuzzRandom& r) {
  return static_cast<int8_t>(r.Chance(0.7) ? r.Int(0, 2) : r.Int(-128, 127));
}

}  // namespace

void Randomize(FuzzRandom& r, const WireNames& names, wbc::joint_command_t* m) {
  m->utime = r.Counter();
  m->seq = r.Counter();
  m->state_seq = r.Counter();
  m->sender = r.Id();
  m->num_joints = JointCount(r, names);
  m->joint_name = JointNames(r, names, m->num_joints);
  m->q_ref = Values(r, m->num_joints, 3.0);
  m->qd_ref = Values(r, m->num_joints, 10.0);
  m->tau_ff = Values(r, m->num_joints, 200.0);
  m->kp = Values(r, m->num_joints, 2000.0);
  m->kd = Values(r, m->num_joints, 100.0);
  m->mode = Mode(r);
  RandomTag(r, m);
}

void Mutate(FuzzRandom& r, wbc::joint_command_t* m) {
  for (int64_t k = r.Int(1, 3); k > 0; --k) {
    switch (r.Int(0, 8)) {
      case 0:
        for (double& t : m->tau_ff) t *= GrossFactor(r);
        break;
      case 1: {  // q_ref shifted by 0.05 to 1 rad
        const double shift = r.Uniform(0.05, 1.0) * (r.Chance(0.5) ? 1 : -1);
        for (double& q : m->q_ref) q += shift;
        break;
      }
      case 2:
        for (double& kp : m->kp) kp *= GrossFactor(r);
        break;
      case 3: m->utime = WrapAdd(m->utime, UtimeLeap(r)); break;
      case 4: m->seq = SeqBump(r, m->seq); break;
      case 5: m->state_seq = SeqBump(r, m->state_seq); break;
      case 6: m->sender = r.Id(); break;
      case 7: m->mode = Mode(r); break;
      default: RandomTag(r, m); break;
    }
  }
}

void Retime(FuzzRandom& r, const wbc::joint_command_t& live, wbc::joint_command_t* m) {
  RetimeAnswer(r, live, m);
}

void Nudge(FuzzRandom& r, wbc::joint_command_t* m) {
  NudgeShift(r, 0.01, &m->q_ref);
  NudgeScale(r, 0.05, &m->qd_ref);
  NudgeScale(r, 0.05, &m->tau_ff);
  NudgeScale(r, 0.05, &m->kp);
}

// fingerprint 8, utime, seq, state_seq, sender 8 each: num_joints; then
// its six arrays (empty), mode 1: auth_tag_size.
int NegateCount(FuzzRandom& r, wbc::joint_command_t* m) {
  m->num_joints = 0;
  m->joint_name.clear();
  m->q_ref.clear();
  m->qd_ref.clear();
  m->tau_ff.clear();
  m->kp.clear();
  m->kd.clear();
  m->auth_tag_size = 0;
  m->auth_tag.clear();
  return r.Chance(0.5) ? 40 : 40 + 4 + 1;
}

}  // namespace wbc::inject
