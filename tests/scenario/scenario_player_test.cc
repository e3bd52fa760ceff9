// The step player: references sent at the right ticks with the right
// targets, straight-line references, marks, settle and immediate steps.

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "scenario/scenario_player.h"

namespace wbc::scenario {
namespace {

using Ref = wbc::task_reference_t;

std::vector<TrackedTask> Tasks() {
  return {{"left", "l_wrist", "world"}, {"right", "r_wrist", "world"}};
}

Observation Obs(double t, double speed = 0.0) {
  Observation o;
  o.t_s = t;
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity();
  left.translation() << 0.2, 0.1, 0.8;
  Eigen::Isometry3d right = Eigen::Isometry3d::Identity();
  right.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  right.translation() << 0.2, -0.1, 0.7;
  o.task_pose = {left, right};
  o.max_joint_speed = speed;
  o.base_speed = speed;
  return o;
}

Step Move(std::vector<std::string> tasks, double dz, double duration, const std::string& mark) {
  Step s;
  s.kind = StepKind::kMove;
  s.tasks = std::move(tasks);
  s.offset[2] = dz;
  s.duration_s = duration;
  s.mark = mark;
  return s;
}

// Plays ticks of dt until done or t_end; returns every reference with the
// tick time it was emitted at.
std::vector<std::pair<double, Ref>> Play(ScenarioPlayer* p, double dt, double t_end,
                                         double speed = 0.0) {
  std::vector<std::pair<double, Ref>> sent;
  for (int i = 0; i * dt <= t_end + 1e-12; ++i) {
    std::vector<Ref> out;
    const bool done = p->Advance(Obs(i * dt, speed), &out);
    for (const auto& r : out) sent.emplace_back(i * dt, r);
    if (done) break;
  }
  return sent;
}

}  // namespace

TEST_CASE("moves go down from the measured pose and back up from the reference") {
  Step activate;
  activate.kind = StepKind::kActivate;
  activate.tasks = {"torque_limits"};
  activate.active = false;
  Step wait;
  wait.kind = StepKind::kWait;
  wait.duration_s = 0.1;
  ScenarioPlayer p(Tasks(), {activate, wait, Move({"left", "right"}, -0.18, 1.0, "down"),
                             Move({"left", "right"}, 0.18, 1.0, "up")});
  const auto sent = Play(&p, 0.001, 5.0);
  CHECK(p.done());
  REQUIRE(sent.size() == 5);
  // The activation at t = 0.
  CHECK(sent[0].first == 0.0);
  CHECK(sent[0].second.kind == Ref::KIND_ACTIVATION);
  CHECK(sent[0].second.task == "torque_limits");
  CHECK_FALSE(sent[0].second.active);
  // Down at 0.1 s: measured + offset, the measured orientation.
  CHECK(sent[1].first == Approx(0.1));
  CHECK(sent[1].second.kind == Ref::KIND_TRAJECTORY);
  CHECK(sent[1].second.task == "left");
  CHECK(sent[1].second.position[0] == Approx(0.2));
  CHECK(sent[1].second.position[2] == Approx(0.8 - 0.18));
  CHECK(sent[1].second.duration_s == 1.0);
  CHECK(sent[2].second.task == "right");
  CHECK(sent[2].second.position[2] == Approx(0.7 - 0.18));
  const Eigen::Quaterniond q_right(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  CHECK(std::abs(sent[2].second.orientation[0] * q_right.w() +
                 sent[2].second.orientation[3] * q_right.z()) == Approx(1.0));
  // Up at 1.1 s returns exactly to the start.
  CHECK(sent[3].first == Approx(1.1));
  CHECK(sent[3].second.position[2] == Approx(0.8));
  CHECK(sent[4].second.position[2] == Approx(0.7));
  // Marks at step start and completion.
  CHECK(p.marks().at("down") == Approx(0.1));
  CHECK(p.marks().at("down.end") == Approx(1.1));
  CHECK(p.marks().at("up.end") == Approx(2.1));
  // The runner's reference is the straight line of the latest move.
  CHECK(p.ReferencePosition(0, 1.1).z() == Approx(0.8 - 0.18));
  CHECK(p.ReferencePosition(0, 1.6).z() == Approx(0.8 - 0.09));
  CHECK(p.ReferencePosition(0, 9.0).z() == Approx(0.8));
  CHECK(p.ReferencePosition(1, 1.1).x() == Approx(0.2));
}

TEST_CASE("a move's profile reaches its message and shapes the runner's reference") {
  Step jerk = Move({"left"}, -0.1, 1.0, "");
  jerk.profile = lcmtypes::TrajectoryProfile::kMinimumJerk;
  ScenarioPlayer p(Tasks(), {jerk, Move({"right"}, -0.1, 1.0, "")});
  std::vector<Ref> out;
  p.Advance(Obs(0.0), &out);
  REQUIRE(out.size() == 1);
  CHECK(out[0].profile == Ref::PROFILE_MINIMUM_JERK);
  // s(1/4) = 10/64 - 15/256 + 6/1024; s(1/2) = 1/2; at rest at both ends.
  CHECK(p.ReferencePosition(0, 0.25).z() == Approx(0.8 - 0.1 * 0.103515625));
  CHECK(p.ReferencePosition(0, 0.5).z() == Approx(0.75));
  CHECK(p.ReferencePosition(0, 1.0).z() == Approx(0.7));
  CHECK(p.ReferencePosition(0, 0.001).z() == Approx(0.8).margin(1e-7));
  out.clear();
  p.Advance(Obs(1.0), &out);  // the next move: linear by default
  REQUIRE(out.size() == 1);
  CHECK(out[0].profile == Ref::PROFILE_LINEAR);
  CHECK(p.ReferencePosition(1, 1.25).z() == Approx(0.7 - 0.025));
}

TEST_CASE("a move following a move that just ended starts at its end, as the daemon's does") {
  // 19.5 ms moves on 1 ms ticks: the first ends between ticks 19 and 20,
  // the second is sent at tick 20 and, like the daemon's hand-over, starts
  // at 19.5 ms from the first one's target. After a wait it starts now.
  Step wait;
  wait.kind = StepKind::kWait;
  wait.duration_s = 0.01;
  ScenarioPlayer p(Tasks(), {Move({"left"}, -0.01, 0.0195, "a"), Move({"left"}, 0.005, 0.0195, "b"),
                             wait, Move({"left"}, -0.005, 0.02, "c")});
  const auto sent = Play(&p, 0.001, 1.0);
  REQUIRE(sent.size() == 3);
  CHECK(sent[1].first == Approx(0.020));
  CHECK(sent[1].second.position[2] == Approx(0.8 - 0.005));
  CHECK(p.marks().at("b") == Approx(0.020));
  CHECK(p.marks().at("c") == Approx(0.050));
  CHECK(p.ReferencePosition(0, 0.050).z() == Approx(0.795));
  CHECK(p.ReferencePosition(0, 0.060).z() == Approx(0.795 - 0.0025));  // c began at 50 ms

  ScenarioPlayer q(Tasks(), {Move({"left"}, -0.01, 0.0195, ""), Move({"left"}, 0.005, 0.0195, "")});
  std::vector<Ref> out;
  for (int i = 0; i <= 20; ++i) q.Advance(Obs(i * 0.001), &out);
  REQUIRE(out.size() == 2);
  // At tick 20 the second move is 0.5 ms along: 0.5 / 19.5 of its 5 mm.
  CHECK(q.ReferencePosition(0, 0.020).z() == Approx(0.79 + 0.005 * 0.5 / 19.5));
  CHECK(q.ReferencePosition(0, 0.039).z() == Approx(0.795));
}

TEST_CASE("the reference orientation turns along a move_to as the daemon's slerp") {
  Step to;
  to.kind = StepKind::kMoveTo;
  to.tasks = {"right"};
  to.position[2] = 0.6;
  to.duration_s = 1.0;
  const Eigen::Quaterniond goal(Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitX()));
  to.orientation[0] = goal.w();
  to.orientation[1] = goal.x();
  to.orientation[2] = goal.y();
  to.orientation[3] = goal.z();
  to.has_orientation = true;
  Step keep = Move({"right"}, 0.1, 1.0, "");
  ScenarioPlayer p(Tasks(), {to, keep});
  CHECK(std::isnan(p.ReferenceOrientation(1, 0.0).w()));
  std::vector<Ref> out;
  p.Advance(Obs(0.0), &out);
  // From the measured 0.3 rad about z to the goal, by the linear s = tau.
  const Eigen::Quaterniond start(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  for (double t : {0.0, 0.25, 0.5, 1.0}) {
    const Eigen::Quaterniond q = p.ReferenceOrientation(1, t);
    CHECK(q.angularDistance(start.slerp(t, goal)) < 1e-9);
  }
  // The next move keeps the orientation reached.
  p.Advance(Obs(1.0), &out);
  CHECK(p.ReferenceOrientation(1, 1.5).angularDistance(goal) < 1e-9);
  CHECK(std::isnan(p.ReferenceOrientation(0, 1.5).w()));  // left never moved
}

TEST_CASE("no reference before the first move") {
  ScenarioPlayer p(Tasks(), {Move({"left"}, -0.1, 1.0, "")});
  CHECK(std::isnan(p.ReferencePosition(0, 0.0).z()));
  std::vector<Ref> out;
  p.Advance(Obs(0.0), &out);
  CHECK(out.size() == 1);
  CHECK(p.ReferencePosition(0, 0.0).z() == Approx(0.8));
  CHECK(p.ReferencePosition(0, 0.25).z() == Approx(0.8 - 0.025));
  CHECK(p.ReferencePosition(0, 1.0).z() == Approx(0.7));
  CHECK(std::isnan(p.ReferencePosition(1, 0.0).z()));  // right never moved
}

// Plays a settle step with joint speed speed(t) at joint "J" (base still)
// on 1 ms ticks until done, aborted or 3 s; returns the player.
template <class F>
ScenarioPlayer PlaySettle(const Step& settle, F speed) {
  ScenarioPlayer p(Tasks(), {settle});
  for (int i = 0; i <= 3000; ++i) {
    Observation o = Obs(i * 0.001, 0.0);
    o.max_joint_speed = speed(i * 0.001);
    o.fastest_joint = "J";
    std::vector<Ref> out;
    if (p.Advance(o, &out) || p.aborted()) break;
  }
  return p;
}

TEST_CASE("settle completes once still for a whole window after min_s, and aborts at max_s") {
  Step settle;
  settle.kind = StepKind::kSettle;
  settle.key = "setup[0]";
  settle.min_s = 0.2;
  settle.window_s = 0.3;
  settle.duration_s = 1.0;
  settle.speed_tol = 0.01;
  settle.mark = "settled";
  SECTION("still from the start: the window begins at min_s") {
    const ScenarioPlayer p = PlaySettle(settle, [](double) { return 0.0; });
    CHECK(p.done());
    CHECK_FALSE(p.aborted());
    CHECK(p.marks().at("settled.end") == Approx(0.5));
  }
  SECTION("a tick above speed_tol restarts the window") {
    const ScenarioPlayer p = PlaySettle(settle, [](double t) { return std::abs(t - 0.4) < 1e-9 ? 0.02 : 0.0; });
    CHECK(p.marks().at("settled.end") == Approx(0.401 + 0.3));
  }
  SECTION("speed_tol is strict: a speed at it is not still") {
    const ScenarioPlayer p = PlaySettle(settle, [](double t) { return t < 0.6 ? 0.01 : 0.0; });
    CHECK(p.marks().at("settled.end") == Approx(0.9));
  }
  SECTION("the base must be still too") {
    ScenarioPlayer p(Tasks(), {settle});
    int i = 0;
    for (; i <= 3000; ++i) {
      Observation o = Obs(i * 0.001, 0.0);
      o.base_speed = i * 0.001 < 0.7 ? 0.05 : 0.0;
      std::vector<Ref> out;
      if (p.Advance(o, &out)) break;
    }
    CHECK(p.marks().at("settled.end") == Approx(1.0));
    CHECK_FALSE(p.aborted());
  }
  SECTION("window_s 0: the first still tick after min_s") {
    Step s = settle;
    s.window_s = 0.0;
    const ScenarioPlayer p = PlaySettle(s, [](double t) { return t < 0.3 ? 1.0 : 0.0; });
    CHECK(p.marks().at("settled.end") == Approx(0.3));
  }
  SECTION("never still: the run aborts at max_s with the largest speed of the last window") {
    // 0.5 rad/s until 0.6 s, then 0.02 rad/s falling to 0.011 by 1 s.
    const ScenarioPlayer p = PlaySettle(settle, [](double t) { return t < 0.6 ? 0.5 : 0.02 - 0.0225 * (t - 0.6); });
    CHECK_FALSE(p.done());
    REQUIRE(p.aborted());
    CHECK(p.marks().count("settled.end") == 0);
    CHECK(p.marks().at("settled") == 0.0);
    CHECK(p.abort_reason() ==
          "setup[0] (settle): did not settle within max_s = 1 s: the largest speed over the last "
          "0.3 s was 0.01775 rad/s at J (speed_tol 0.01)");
  }
  SECTION("an abort stops the script") {
    Step wait;
    wait.kind = StepKind::kWait;
    wait.duration_s = 0.1;
    wait.mark = "after";
    ScenarioPlayer p(Tasks(), {settle, wait});
    std::vector<Ref> out;
    for (int i = 0; i <= 1500; ++i) {
      Observation o = Obs(i * 0.001, 1.0);
      o.fastest_joint = "J";
      CHECK_FALSE(p.Advance(o, &out));
    }
    CHECK(p.aborted());
    CHECK(p.current_step() == 0);
    CHECK(p.marks().count("after") == 0);
    CHECK_THAT(p.abort_reason(), Catch::Contains("1 rad/s at J"));
  }
  SECTION("the base's speed is named when it is the largest") {
    ScenarioPlayer p(Tasks(), {settle});
    std::vector<Ref> out;
    for (int i = 0; i <= 1000; ++i) {
      Observation o = Obs(i * 0.001, 0.0);
      o.base_speed = 0.03;
      o.max_joint_speed = 0.001;
      p.Advance(o, &out);
    }
    CHECK_THAT(p.abort_reason(), Catch::Contains("0.03 m/s at the base"));
  }
}

TEST_CASE("torque limits, postures and gains become one message each") {
  Step limit;
  limit.kind = StepKind::kTorqueLimit;
  limit.tasks = {"torque_limits"};
  limit.joints = {"LKneeSag", "RKneeSag"};
  limit.values = {20.0, 20.0};
  Step gains;
  gains.kind = StepKind::kGains;
  gains.tasks = {"left"};
  gains.lambda = 0.5;
  gains.weight = 2.0;
  Step pose;
  pose.kind = StepKind::kSetPose;
  pose.tasks = {"left"};
  pose.position[2] = 0.5;
  ScenarioPlayer p(Tasks(), {limit, gains, pose});
  std::vector<Ref> out;
  CHECK(p.Advance(Obs(0.0), &out));  // all immediate: done in one tick
  REQUIRE(out.size() == 3);
  CHECK(out[0].kind == Ref::KIND_TORQUE_LIMIT);
  CHECK(out[0].num_joints == 2);
  CHECK(out[0].joint_name[1] == "RKneeSag");
  CHECK(out[0].value[1] == 20.0);
  CHECK(out[1].kind == Ref::KIND_GAINS);
  CHECK(out[1].lambda == 0.5);
  CHECK(out[2].kind == Ref::KIND_POSE);
  CHECK(out[2].position[2] == 0.5);
  CHECK(p.ReferencePosition(0, 0.0).z() == 0.5);
  CHECK_THROWS_AS(p.Advance(Observation{}, &out), std::invalid_argument);
}

}  // namespace wbc::scenario
