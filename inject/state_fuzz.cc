#include "inject/state_fuzz.h"

#include <utility>

namespace wbc::inject {
namespace {

void RandomizeWrench(FuzzRandom& r, const WireNames& names, wbc::wrench_t* w) {
  w->frame = r.Name(names.frames);
  for (double& f : w->force) f = r.Value(300.0);
  for (double& t : w->torque) t = r.Value(30.0);
}

void ScaleWrenches(double factor, wbc::robot_state_t* m) {
  for (auto& w : m->wrenches) {
    for (double& f : w.force) f *= factor;
    for (double& t : w.torque) t *= factor;
  }
}

}  // namespace

void Randomize(FuzzRandom& r, const WireNames& names, wbc::robot_state_t* m) {
  m->utime = r.Counter();
  m->seq = r.Counter();
  m->session = r.Chance(0.1) ? 0 : r.Id();
  m->num_joints = JointCount(r, names);
  m->joint_name = JointNames(r, names, m->num_joints);
  m->q = Values(r, m->num_joints, 3.0);
  m->qd = Values(r, m->num_joints, 10.0);
  m->tau = Values(r, m->num_joints, 100.0);
  for (double& p : m->base_position) p = r.Value(2.0);
  for (double& q : m->base_orientation) q = r.Value(1.0);
  for (double& v : m->base_linear_velocity) v = r.Value(5.0);
  for (double& w : m->base_angular_velocity) w = r.Value(10.0);
  m->num_wrenches = static_cast<int32_t>(r.Int(0, 5));
  m->wrenches.assign(static_cast<std::size_t>(m->num_wrenches), wbc::wrench_t{});
  for (auto& w : m->wrenches) RandomizeWrench(r, names, &w);
  RandomTag(r, m);
}

void Mutate(FuzzRandom& r, wbc::robot_state_t* m) {
  for (int64_t k = r.Int(1, 3); k > 0; --k) {
    switch (r.Int(0, 7)) {
      case 0: ScaleWrenches(GrossFactor(r), m); break;
      case 1:  // a joint shifted by 0.05 to 1 rad
        if (m->num_joints > 0)
          m->q[static_cast<std::size_t>(r.Int(0, m->num_joints - 1))] +=
              r.Uniform(0.05, 1.0) * (r.Chance(0.5) ? 1 : -1);
        break;
      case 2: m->utime = WrapAdd(m->utime, UtimeLeap(r)); break;
      case 3: m->seq = SeqBump(r, m->seq); break;
      case 4: m->session = r.Id(); break;
      case 5: m->base_position[static_cast<std::size_t>(r.Int(0, 2))] += r.Uniform(0.05, 1.0); break;
      case 6:  // two joints' names swapped: the same joints in another order
        if (m->num_joints > 1)
          std::swap(m->joint_name[0], m->joint_name[static_cast<std::size_t>(m->num_joints - 1)]);
        break;
      default:
        for (double& v : m->qd) v *= GrossFactor(r);
        break;
    }
  }
}

void Retime(FuzzRandom& r, const wbc::robot_state_t& live, wbc::robot_state_t* m) {
  m->session = live.session;
  m->seq = WrapAdd(live.seq, 1);
  m->utime = WrapAdd(live.utime, r.Int(500, 2000));  // the sim steps 1 ms
}

void Nudge(FuzzRandom& r, wbc::robot_state_t* m) {
  NudgeShift(r, 0.01, &m->q);
  NudgeScale(r, 0.05, &m->qd);
  NudgeScale(r, 0.05, &m->tau);
  for (double& p : m->base_position) p += r.Uniform(-0.002, 0.002);
  for (auto& w : m->wrenches)
    for (double& f : w.force) f *= 1.0 + r.Uniform(-0.05, 0.05);
}

// fingerprint 8, utime, seq, session 8 each: num_joints; then its four
// arrays (empty), the base's 13 doubles: num_wrenches.
int NegateCount(FuzzRandom& r, wbc::robot_state_t* m) {
  m->num_joints = 0;
  m->joint_name.clear();
  m->q.clear();
  m->qd.clear();
  m->tau.clear();
  m->num_wrenches = 0;
  m->wrenches.clear();
  return r.Chance(0.5) ? 32 : 32 + 4 + 13 * 8;
}

}  // namespace wbc::inject
