// The daemon's state gate: what it refuses within a session, that a refusal
// never blocks the stream that follows, and a new session as a new stream.

#include <limits>

#include <catch2/catch.hpp>

#include "daemon/state_gate.h"
#include "tests/support/coman.h"
#include "tests/support/malloc_counter.h"

namespace {

using wbc::daemon::MeasuredState;
using Gate = wbc::daemon::StateGate;
using V = Gate::Verdict;

struct Stream {
  Stream() : robot(wbc::test::LoadComan(true)), gate(*robot) {
    s.Resize(*robot);
    s.q = robot->Keyframe("home");
    s.v.setZero();
    s.utime = 1000000;
    s.seq = 100;
  }
  // The next state, 1 ms later.
  MeasuredState Next() {
    MeasuredState n = s;
    n.utime += 1000;
    n.seq += 1;
    return n;
  }
  V Send(const MeasuredState& state, int64_t session = 7) {
    std::string why;
    const V v = gate.Check(session, state, &why);
    if (v == V::kAccepted || v == V::kNewSession) s = state;
    else last_why = why;
    return v;
  }
  std::unique_ptr<wbc::model::RobotModel> robot;
  Gate gate;
  MeasuredState s;
  std::string last_why;
};

}  // namespace

TEST_CASE("The state gate takes a stream that grows and refuses what does not, without blocking it") {
  Stream st;
  REQUIRE(st.Send(st.s) == V::kNewSession);
  REQUIRE(st.Send(st.Next()) == V::kAccepted);

  MeasuredState echo = st.s;  // the same instant again with a higher seq
  echo.seq += 5;
  CHECK(st.Send(echo) == V::kUtimeNotGrowing);
  MeasuredState old = st.s;  // an old state
  old.seq -= 10;
  old.utime -= 10000;
  CHECK(st.Send(old) == V::kSeqNotGrowing);
  MeasuredState leap = st.Next();  // 1e12 us ahead
  leap.utime += 1000000000000;
  CHECK(st.Send(leap) == V::kUtimeLeap);
  MeasuredState absurd = st.Next();
  absurd.q(st.robot->qpos_address(3)) = 1e308;
  CHECK(st.Send(absurd) == V::kJointOutsideLimits);
  CHECK(st.last_why.find(st.robot->joint_names()[3]) != std::string::npos);
  MeasuredState jump = st.Next();  // 0.3 rad in 1 ms
  jump.q(st.robot->qpos_address(2)) += 0.3;
  CHECK(st.Send(jump) == V::kJointTooFast);
  MeasuredState fast = st.Next();
  fast.v(st.robot->dof_address(2)) = 100.0;
  CHECK(st.Send(fast) == V::kJointTooFast);
  MeasuredState force = st.Next();
  force.wrenches.push_back({"l_leg_ft", Eigen::Vector3d(0, 0, 1e5), Eigen::Vector3d::Zero()});
  CHECK(st.Send(force) == V::kForceTooLarge);
  MeasuredState base = st.Next();
  base.q(0) += 0.5;
  CHECK(st.Send(base) == V::kBaseJump);
  // A seq far ahead in 1 ms of utime (taken, it would refuse every real
  // state after it as not growing).
  MeasuredState ahead = st.Next();
  ahead.seq = std::numeric_limits<int64_t>::max();
  CHECK(st.Send(ahead) == V::kSeqLeap);
  MeasuredState skip = st.Next();  // a few states lost: taken
  skip.seq += 5;
  skip.utime += 5000;
  CHECK(st.Send(skip) == V::kAccepted);

  // None of them moved the stream: the next real state is taken.
  CHECK(st.Send(st.Next()) == V::kAccepted);
  CHECK(st.gate.refused() == 9);
  CHECK(st.gate.count(V::kJointTooFast) == 2);
}

TEST_CASE("Another session is taken once the live one went stale, then the next state may leap in time") {
  Stream st;
  REQUIRE(st.Send(st.s) == V::kNewSession);
  REQUIRE(st.Send(st.Next()) == V::kAccepted);
  // A restarted sim: its clock and seq start over. While session 7 is live
  // another session's state is refused and changes nothing ...
  MeasuredState restart = st.s;
  restart.seq = 0;
  restart.utime = 0;
  CHECK(st.Send(restart, 8) == V::kOtherSession);
  CHECK(st.gate.count(V::kOtherSession) == 1);
  CHECK(st.Send(st.Next()) == V::kAccepted);
  // ... once it went stale, it is a new stream.
  st.gate.Resume();
  CHECK(st.Send(restart, 8) == V::kNewSession);
  CHECK(st.Send(st.Next(), 8) == V::kAccepted);
  // The same session after a pause: a leap is taken once, after Resume.
  MeasuredState later = st.Next();
  later.utime += 5000000;
  CHECK(st.Send(later, 8) == V::kUtimeLeap);
  st.gate.Resume();
  CHECK(st.Send(later, 8) == V::kAccepted);
  MeasuredState leap = st.Next();
  leap.utime += 5000000;
  CHECK(st.Send(leap, 8) == V::kUtimeLeap);
  // After a stale period the stream starts again, even back in time (a
  // forged state taken in a stale moment locks the real one out no longer
  // than the next stale period).
  st.gate.Resume();
  MeasuredState earlier = st.s;
  earlier.seq -= 50;
  earlier.utime -= 50000;
  CHECK(st.Send(earlier, 8) == V::kAccepted);
  // Absolute bounds hold for a new session's first state too.
  st.gate.Resume();
  MeasuredState absurd = st.Next();
  absurd.q(st.robot->qpos_address(0)) = 10.0;
  CHECK(st.Send(absurd, 9) == V::kJointOutsideLimits);
}

TEST_CASE("With only_session every other session is refused, even first") {
  auto robot = wbc::test::LoadComan(true);
  wbc::daemon::StateGateLimits limits;
  limits.only_session = 8;
  Gate gate(*robot, limits);
  MeasuredState s;
  s.Resize(*robot);
  s.q = robot->Keyframe("home");
  s.v.setZero();
  s.utime = 1000;
  s.seq = 1;
  std::string why;
  CHECK(gate.Check(7, s, &why) == V::kOtherSession);
  CHECK_THAT(why, Catch::Contains("--session"));
  gate.Resume();
  CHECK(gate.Check(7, s, &why) == V::kOtherSession);
  CHECK(gate.Check(8, s, &why) == V::kNewSession);
}

TEST_CASE("The state gate takes an accepted state without allocating") {
  Stream st;
  REQUIRE(st.Send(st.s) == V::kNewSession);
  MeasuredState next = st.Next();
  std::string why;
  int accepted = 0;
  const long allocations = wbc::test::CountAllocations([&] {
    for (int k = 0; k < 100; ++k) {
      next.seq += 1;
      next.utime += 1000;
      accepted += st.gate.Check(7, next, &why) == V::kAccepted;
    }
  });
  CHECK(accepted == 100);
  CHECK(allocations == 0);
}
