#include "inject/reference_fuzz.h"

namespace wbc::inject {

void Randomize(FuzzRandom& r, const WireNames& names, wbc::task_reference_t* m) {
  m->utime = r.Counter();
  m->task = r.Name(names.tasks);
  m->kind = static_cast<int8_t>(r.Int(-2, 8));  // the six kinds and some that are none
  for (double& p : m->position) p = r.Value(2.0);
  for (double& q : m->orientation) q = r.Value(1.0);
  m->duration_s = r.Value(10.0);
  m->profile = static_cast<int8_t>(r.Int(-1, 3));
  m->num_joints = static_cast<int32_t>(r.Int(0, 8));
  m->joint_name = JointNames(r, names, m->num_joints);
  m->value = Values(r, m->num_joints, 100.0);
  m->active = r.Chance(0.5);
  m->lambda = r.Value(2.0);
  m->weight = r.Value(100.0);
  RandomTag(r, m);
}

void Mutate(FuzzRandom& r, wbc::task_reference_t* m) {
  for (int64_t k = r.Int(1, 3); k > 0; --k) {
    switch (r.Int(0, 7)) {
      case 0: {  // the goal moved by 0.1 to 1 m
        const double shift = r.Uniform(0.1, 1.0) * (r.Chance(0.5) ? 1 : -1);
        m->position[static_cast<std::size_t>(r.Int(0, 2))] += shift;
        break;
      }
      case 1: m->duration_s = r.Chance(0.5) ? -m->duration_s : m->duration_s * GrossFactor(r); break;
      case 2: m->orientation[0] *= GrossFactor(r); break;  // no longer a unit quaternion
      case 3: m->kind = static_cast<int8_t>(r.Int(-2, 8)); break;
      case 4: m->task += "_x"; break;
      case 5:
        for (double& v : m->value) v *= GrossFactor(r);
        break;
      case 6: m->utime = WrapAdd(m->utime, UtimeLeap(r)); break;
      default: m->lambda *= GrossFactor(r); break;
    }
  }
}

void Retime(FuzzRandom& r, const wbc::task_reference_t& live, wbc::task_reference_t* m) {
  m->utime = WrapAdd(live.utime, r.Int(1, 2000));  // a new reference's own utime
}

void Nudge(FuzzRandom& r, wbc::task_reference_t* m) {
  for (double& p : m->position) p += r.Uniform(-0.005, 0.005);
  m->duration_s *= 1.0 + r.Uniform(-0.05, 0.05);
  NudgeScale(r, 0.05, &m->value);
  m->weight *= 1.0 + r.Uniform(-0.05, 0.05);
}

// fingerprint 8, utime 8, task "" (length 4, NUL 1), kind 1, position 24,
// orientation 32, duration_s 8, profile 1: num_joints.
int NegateCount(FuzzRandom&, wbc::task_reference_t* m) {
  m->task.clear();
  m->num_joints = 0;
  m->joint_name.clear();
  m->value.clear();
  return 8 + 8 + 5 + 1 + 24 + 32 + 8 + 1;
}

}  // namespace wbc::inject
