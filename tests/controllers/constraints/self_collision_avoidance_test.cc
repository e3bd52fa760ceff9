// SelfCollisionAvoidance: its rows are the velocity damper (a step that
// meets a row keeps the pair where the damper predicts, to first order),
// inactive rows are free, rows stay with their pairs, the tick allocates
// nothing, and in closed loop (MuJoCo scene + daemon::Controller, no LCM) a
// posture that drives the right arm into the legs stops short of contact.

#include "controllers/constraints/self_collision_avoidance.h"

#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "controllers/config/stack_loader.h"
#include "controllers/constraints/joint_position_limits.h"
#include "controllers/constraints/joint_velocity_limits.h"
#include "controllers/stack/stack.h"
#include "controllers/tasks/postural_task.h"
#include "daemon/controller.h"
#include "supervisor/command_supervisor.h"
#include "sim/joint_servo.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"
#include "tests/support/coman.h"
#include "tests/support/malloc_counter.h"

namespace wbc::controllers {
namespace {

const ControlContext kVelocity{0.001, ControlLevel::kVelocity};
const ControlContext kAcceleration{0.001, ControlLevel::kAcceleration};

// COMAN crouching with the arms down: forearms into the thighs, hands into
// the ankles; at `depth` in [0, 1] between home (0) and that pose (1).
Eigen::VectorXd Crouch(const model::RobotModel& robot, double depth) {
  const Eigen::VectorXd home = robot.Keyframe("home");
  Eigen::VectorXd q = home;
  auto set = [&](const std::string& joint, double value) {
    const int i = robot.qpos_address(robot.description().JointIndex(joint));
    q[i] = home[i] + depth * (value - home[i]);
  };
  for (const std::string side : {"R", "L"}) {
    set(side + "HipSag", -1.6);
    set(side + "KneeSag", 1.9);
    set(side + "AnkSag", -0.3);
    set(side + "ShSag", -0.2);
    set(side + "ShLat", 0.0);
    set(side + "ShYaw", 0.0);
    set(side + "Elbj", 0.0);
  }
  return q;
}

TEST_CASE("rows for the close pairs only, the others free", "[constraints][self_collision]") {
  auto robot = test::LoadComan();
  SelfCollisionAvoidance::Config config;
  config.max_pairs = 40;
  SelfCollisionAvoidance sca("sca", config, *robot);
  REQUIRE(sca.C().rows() == 40);
  REQUIRE(sca.C().cols() == robot->nv());
  CHECK_FALSE(sca.relaxable());
  for (double depth : {0.0, 0.6, 0.9}) {
    robot->Update(Crouch(*robot, depth), Eigen::VectorXd::Zero(robot->nv()));
    sca.Update(*robot, kVelocity);
    const auto& geometry = sca.geometry();
    int close = 0;
    for (int k = 0; k < geometry.num_pairs(); ++k) {
      close += geometry.distances()[k].distance_m < config.detection_distance_m;
    }
    INFO("depth " << depth);
    CHECK(sca.num_close_pairs() == close);
    CHECK(sca.num_dropped_pairs() == 0);
    std::set<int> in_rows;
    for (int i = 0; i < config.max_pairs; ++i) {
      const int k = sca.row_pair(i);
      if (k < 0) {
        CHECK(sca.C().row(i).isZero(0.0));
        CHECK(sca.l()[i] == -std::numeric_limits<double>::infinity());
        CHECK(sca.u()[i] == std::numeric_limits<double>::infinity());
        continue;
      }
      in_rows.insert(k);
      const double d = geometry.distances()[k].distance_m;
      CHECK(d < config.detection_distance_m);
      CHECK(sca.l()[i] == Approx(std::min(-config.gain * (d - config.safety_distance_m) / 0.001,
                                          config.recovery_velocity)));
      CHECK(sca.u()[i] == std::numeric_limits<double>::infinity());
    }
    CHECK(static_cast<int>(in_rows.size()) == close);
    CHECK(std::isinf(sca.lb()[0]));
    CHECK(std::isinf(sca.ub()[robot->nv() - 1]));
  }
  CHECK(sca.num_close_pairs() > 10);  // the deep crouch has many
}

TEST_CASE("with more close pairs than rows, the closest get them", "[constraints][self_collision]") {
  auto robot = test::LoadComan();
  SelfCollisionAvoidance::Config config;
  config.max_pairs = 3;
  SelfCollisionAvoidance sca("sca", config, *robot);
  robot->Update(Crouch(*robot, 0.9), Eigen::VectorXd::Zero(robot->nv()));
  sca.Update(*robot, kVelocity);
  REQUIRE(sca.num_close_pairs() > 3);
  CHECK(sca.num_dropped_pairs() == sca.num_close_pairs() - 3);
  double worst_kept = -1e9;
  std::set<int> kept;
  for (int i = 0; i < 3; ++i) {
    REQUIRE(sca.row_pair(i) >= 0);
    kept.insert(sca.row_pair(i));
    worst_kept = std::max(worst_kept, sca.geometry().distances()[sca.row_pair(i)].distance_m);
  }
  for (int k = 0; k < sca.geometry().num_pairs(); ++k) {
    if (!kept.count(k)) CHECK(sca.geometry().distances()[k].distance_m >= worst_kept);
  }
}

// The damper, velocity level: for x on a row's boundary (C_i x = l_i), one
// step q (+) x dT brings the pair to d + l_i dT = d_safe + (1 - gain)(d -
// d_safe) up to second order; anything that meets the row ends no lower.
TEST_CASE("a step that meets a row keeps the pair where the damper predicts",
          "[constraints][self_collision]") {
  auto robot = test::LoadComan();
  const int nv = robot->nv();
  SelfCollisionAvoidance::Config config;
  config.max_pairs = 40;
  config.recovery_velocity = 0.5;  // let the penetrating rows of the crouch be checked too
  SelfCollisionAvoidance sca("sca", config, *robot);
  model::SelfCollisionGeometry after(*robot);
  std::mt19937 rng(7);
  Eigen::VectorXd q_next(robot->nq());
  int checked = 0;
  for (double depth : {0.3, 0.6, 0.8, 0.9, 1.0}) {
    const Eigen::VectorXd q = Crouch(*robot, depth);
    robot->Update(q, Eigen::VectorXd::Zero(nv));
    sca.Update(*robot, kVelocity);
    for (int i = 0; i < config.max_pairs; ++i) {
      const int k = sca.row_pair(i);
      if (k < 0) continue;
      const double d = sca.geometry().distances()[k].distance_m;
      const Eigen::RowVectorXd c = sca.C().row(i);
      // A random velocity moved onto the boundary along c.
      Eigen::VectorXd x = test::RandomVector(nv, rng, 0.2);
      x += (sca.l()[i] - c.dot(x)) / c.squaredNorm() * c.transpose();
      robot->Integrate(q, x, kVelocity.dt_s, q_next);
      robot->Update(q_next, Eigen::VectorXd::Zero(nv));
      after.Update(*robot, 1.0);
      const double d_next = after.distances()[k].distance_m;
      const double predicted = d + sca.l()[i] * kVelocity.dt_s;
      // Second order: point accelerations (lever arms up to 0.5 m) and the
      // turning of the normal (radii down to 0.05 m): ~ 0.5^2 / 0.05 = 5
      // m per rad^2 of step.
      const double step = (x * kVelocity.dt_s).norm();
      INFO(sca.geometry().PairName(k) << ": d " << d << ", predicted " << predicted << ", got " << d_next);
      CHECK(std::abs(d_next - predicted) <= 5.0 * step * step + 1e-12);
      // And the error is of second order: a quarter of the step, a
      // sixteenth of the error (an eighth, and a little for the next order).
      robot->Integrate(q, x, kVelocity.dt_s / 4, q_next);
      robot->Update(q_next, Eigen::VectorXd::Zero(nv));
      after.Update(*robot, 1.0);
      const double error_quarter =
          after.distances()[k].distance_m - (d + sca.l()[i] * kVelocity.dt_s / 4);
      CHECK(std::abs(error_quarter) <= std::abs(d_next - predicted) / 8 + 0.01 * step * step);
      if (d >= config.safety_distance_m) {
        CHECK(predicted == Approx(config.safety_distance_m +
                                  (1 - config.gain) * (d - config.safety_distance_m)));
      }
      // Further into the feasible side: no closer than predicted.
      x += 0.5 * c.transpose() / c.norm();
      robot->Integrate(q, x, kVelocity.dt_s, q_next);
      robot->Update(q_next, Eigen::VectorXd::Zero(nv));
      after.Update(*robot, 1.0);
      CHECK(after.distances()[k].distance_m >= predicted - 5.0 * step * step);
      ++checked;
      robot->Update(q, Eigen::VectorXd::Zero(nv));
      sca.Update(*robot, kVelocity);
    }
  }
  CHECK(checked > 20);
}

TEST_CASE("acceleration rows are the velocity damper one step ahead", "[constraints][self_collision]") {
  auto robot = test::LoadComan();
  const int nv = robot->nv();
  SelfCollisionAvoidance::Config config;
  config.max_pairs = 40;
  SelfCollisionAvoidance velocity("v", config, *robot), acceleration("a", config, *robot);
  std::mt19937 rng(8);
  Eigen::RowVectorXd row(nv);
  for (double depth : {0.5, 0.9}) {
    const Eigen::VectorXd v = test::RandomVector(nv, rng, 0.5);
    robot->Update(Crouch(*robot, depth), v);
    velocity.Update(*robot, kVelocity);
    acceleration.Update(*robot, kAcceleration);
    for (int i = 0; i < config.max_pairs; ++i) {
      const int k = velocity.row_pair(i);
      REQUIRE(acceleration.row_pair(i) == k);
      if (k < 0) continue;
      CHECK(acceleration.C().row(i) == velocity.C().row(i));
      double bias = 0.0;
      velocity.geometry().DistanceJacobian(*robot, k, row, &bias);
      // C (v + qdd dT) + bias dT = l_velocity at qdd on the boundary.
      const double d_dot = velocity.C().row(i).dot(v);
      CHECK(d_dot + (acceleration.l()[i] + bias) * kAcceleration.dt_s ==
            Approx(velocity.l()[i]).margin(1e-9));
    }
  }
}

TEST_CASE("penetrating pairs separate at the recovery speed at most", "[constraints][self_collision]") {
  auto robot = test::LoadComan();
  robot->Update(Crouch(*robot, 1.0), Eigen::VectorXd::Zero(robot->nv()));
  for (double v_rec : {0.0, 0.02}) {
    SelfCollisionAvoidance::Config config;
    config.max_pairs = 40;
    config.recovery_velocity = v_rec;
    SelfCollisionAvoidance sca("sca", config, *robot);
    sca.Update(*robot, kVelocity);
    int penetrating = 0;
    for (int i = 0; i < config.max_pairs; ++i) {
      const int k = sca.row_pair(i);
      if (k < 0) continue;
      CHECK(sca.l()[i] <= v_rec);
      if (sca.geometry().distances()[k].distance_m < config.safety_distance_m - v_rec * 0.001 / 0.1) {
        CHECK(sca.l()[i] == v_rec);
        ++penetrating;
      }
    }
    CHECK(penetrating > 3);
  }
}

TEST_CASE("a pair keeps its row while it stays close", "[constraints][self_collision]") {
  auto robot = test::LoadComan();
  SelfCollisionAvoidance::Config config;
  config.max_pairs = 40;
  SelfCollisionAvoidance sca("sca", config, *robot);
  std::vector<int> previous(config.max_pairs, -1);
  int kept = 0, entered = 0, left = 0;
  for (int t = 0; t <= 100; ++t) {  // home -> crouch -> half way back
    const double depth = t <= 70 ? t / 70.0 : 1.0 - (t - 70) / 60.0;
    robot->Update(Crouch(*robot, depth), Eigen::VectorXd::Zero(robot->nv()));
    sca.Update(*robot, kVelocity);
    std::vector<int> rows(config.max_pairs);
    for (int i = 0; i < config.max_pairs; ++i) rows[i] = sca.row_pair(i);
    for (int i = 0; i < config.max_pairs; ++i) {
      const int k = previous[i];
      if (k < 0) {
        entered += rows[i] >= 0;
        continue;
      }
      const bool still_close = sca.geometry().distances()[k].distance_m < config.detection_distance_m;
      CHECK(still_close == (rows[i] == k));  // stays in its row, or leaves it
      kept += still_close;
      left += !still_close;
    }
    previous = rows;
  }
  CHECK(kept > 100);
  CHECK(entered > 10);
  CHECK(left > 3);
}

TEST_CASE("bad configs are refused", "[constraints][self_collision]") {
  auto robot = test::LoadComan();
  auto make = [&](auto change) {
    SelfCollisionAvoidance::Config c;
    change(c);
    return SelfCollisionAvoidance("sca", c, *robot);
  };
  using Config = SelfCollisionAvoidance::Config;
  CHECK_THROWS_WITH(make([](Config& c) { c.safety_distance_m = -0.01; }), Catch::Contains("d_safe"));
  CHECK_THROWS_WITH(make([](Config& c) { c.detection_distance_m = c.safety_distance_m; }),
                    Catch::Contains("d_detect must be a distance > d_safe"));
  CHECK_THROWS_WITH(make([](Config& c) { c.gain = 0.0; }), Catch::Contains("gain must be in (0, 1]"));
  CHECK_THROWS_WITH(make([](Config& c) { c.gain = 1.5; }), Catch::Contains("gain"));
  CHECK_THROWS_WITH(make([](Config& c) { c.recovery_velocity = -1; }), Catch::Contains("recovery_velocity"));
  CHECK_THROWS_WITH(make([](Config& c) { c.max_pairs = 0; }), Catch::Contains("max_pairs"));
  CHECK_THROWS_WITH(make([](Config& c) { c.pairs = {{"RForearm", "RThigh"}}; }),
                    Catch::Contains("self-collision avoidance 'sca': body 'RThigh'") &&
                        Catch::Contains("RThighLowLeg"));
  CHECK_NOTHROW(make([](Config& c) { c.exclude = {{"RThighUpLeg", "LThighUpLeg"}}; }));
}

TEST_CASE("updates allocate nothing while pairs come and go", "[constraints][self_collision]") {
  auto robot = test::LoadComan();
  SelfCollisionAvoidance::Config config;
  config.max_pairs = 8;  // the deep crouch drops some
  SelfCollisionAvoidance sca("sca", config, *robot);
  std::vector<Eigen::VectorXd> poses;
  for (int t = 0; t <= 40; ++t) poses.push_back(Crouch(*robot, t / 40.0));
  std::mt19937 rng(9);
  const Eigen::VectorXd v = test::RandomVector(robot->nv(), rng);
  robot->Update(poses.back(), v);
  sca.Update(*robot, kAcceleration);
  int dropped = 0;
  for (const ControlContext& context : {kVelocity, kAcceleration}) {
    const long n = test::CountAllocations([&] {
      for (const auto& q : poses) {
        robot->Update(q, v);
        sca.Update(*robot, context);
        dropped += sca.num_dropped_pairs() > 0;
      }
    });
    CHECK(n == 0);
  }
  CHECK(dropped > 0);
}

// --- In closed loop. ---

// The stack integrating its own answer (no simulation), a posture into the
// deep crouch as its one task: x = qd* (q += qd* dT) or x = qdd (v += qdd dT,
// then q += v dT). Returns the least pair distance over the run and the
// penetrating pairs at the end.
struct KinematicRun {
  double min_distance_m = 1e9;
  int penetrating_at_end = 0;
  int unsolved_ticks = 0;
};

KinematicRun RunKinematicLoop(ControlLevel level, bool avoid, int ticks) {
  auto robot = test::LoadComan();
  const int nv = robot->nv();
  StackOptions options;
  options.solver.back_end = "active-set";
  options.regularisation = 1e-2;
  Stack stack(options, nv);
  TaskConfig posture_config;
  posture_config.name = "posture";
  posture_config.lambda = 0.05;
  auto posture = std::make_unique<PosturalTask>(posture_config, *robot);
  const Eigen::VectorXd crouch = Crouch(*robot, 1.0);
  Eigen::VectorXd target(robot->num_joints());
  for (int j = 0; j < robot->num_joints(); ++j) target[j] = crouch[robot->qpos_address(j)];
  posture->SetTarget(target);
  std::vector<std::unique_ptr<Task>> tasks;
  tasks.push_back(std::move(posture));
  stack.AddLevel(std::move(tasks));
  stack.AddConstraint(std::make_unique<JointPositionLimits>("joint_limits", JointPositionLimits::Config{}, *robot));
  stack.AddConstraint(std::make_unique<JointVelocityLimits>("velocity_limits", JointVelocityLimits::Config{1.0}, *robot));
  auto owned = std::make_unique<SelfCollisionAvoidance>("sca", SelfCollisionAvoidance::Config{}, *robot);
  SelfCollisionAvoidance* sca = owned.get();
  if (avoid) stack.AddConstraint(std::move(owned));
  model::SelfCollisionGeometry geometry(*robot);
  const ControlContext context{0.001, level};
  Eigen::VectorXd q = robot->Keyframe("home"), v = Eigen::VectorXd::Zero(nv);
  KinematicRun r;
  for (int k = 0; k < ticks; ++k) {
    robot->Update(q, v);
    const StackResult& result = stack.Solve(*robot, context);
    r.unsolved_ticks += result.status != StackStatus::kSolved;
    if (avoid) {
      for (int p : sca->geometry().computed_pairs()) {
        r.min_distance_m = std::min(r.min_distance_m, sca->geometry().distances()[p].distance_m);
      }
    }
    if (level == ControlLevel::kAcceleration) {
      v += result.x * context.dt_s;
    } else {
      v = result.x;
    }
    robot->Integrate(q, v, context.dt_s, q);
  }
  robot->Update(q, v);
  r.penetrating_at_end = geometry.CountPenetrating(*robot);
  return r;
}

TEST_CASE("kinematic closed loop: a posture into the crouch stops at d_safe, at both levels",
          "[constraints][self_collision]") {
  const double d_safe = SelfCollisionAvoidance::Config{}.safety_distance_m;
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    INFO((level == ControlLevel::kVelocity ? "velocity" : "acceleration") << " level");
    const KinematicRun without = RunKinematicLoop(level, false, 3000);
    const KinematicRun with = RunKinematicLoop(level, true, 3000);
    INFO("without: " << without.penetrating_at_end << " penetrating; with: min distance "
                     << with.min_distance_m << ", " << with.penetrating_at_end << " penetrating");
    CHECK(without.unsolved_ticks == 0);
    CHECK(without.penetrating_at_end > 4);  // forearms into thighs, hands into the ankles
    CHECK(with.unsolved_ticks == 0);
    CHECK(with.penetrating_at_end == 0);
    CHECK(with.min_distance_m >= d_safe - 2e-4);
  }
}

// --- In closed loop: MuJoCo scene + daemon::Controller, no LCM. ---

// A stack: feet on the floor, then a posture; joint position and velocity
// limits, and the self-collision constraint when `avoid`.
std::string PostureStack(const std::vector<double>& target, bool avoid) {
  std::ostringstream s;
  s << "solver_options: {back_end: active-set, regularisation: 1.0e-2, control_dt: 0.001}\n"
       "stack:\n  - [left_foot, right_foot]\n  - [posture]\n"
    << "constraints: [joint_limits, velocity_limits" << (avoid ? ", self_collision" : "") << "]\n"
    << "left_foot: {type: Contact, distal_link: l_sole, lambda: 0.1}\n"
       "right_foot: {type: Contact, distal_link: r_sole, lambda: 0.1}\n"
       "velocity_limits: {type: JointVelocityLimits, limit: 0.6}\n"
    << (avoid ? "self_collision: {type: SelfCollisionAvoidance}\n" : "")
    << "posture: {type: Postural, lambda: 0.05, target: [";
  s.precision(17);
  for (size_t j = 0; j < target.size(); ++j) s << (j ? ", " : "") << target[j];
  s << "]}\n";
  return s.str();
}

struct LoopResult {
  double min_distance_m = 1e9;  // least pair distance at the controller's q_d (avoid only)
  int contact_ticks = 0;        // ticks with a robot-robot MuJoCo contact in the scene
  int penetrating_ticks = 0;    // ticks with a penetrating pair at the measured state
  int hold_ticks = 0;
  double final_shoulder_error = 0.0;  // |RShLat target - commanded (q_d)|, rad
  long tick_allocations = 0;          // in Controller::Tick, after the first 100 ticks
  int max_close_pairs = 0;            // rows in use (avoid only)
};

LoopResult RunPostureLoop(bool avoid, int ticks) {
  auto robot = test::LoadComan(false);  // as the daemon loads it: no floor
  sim::SimScene scene(test::SourcePath("mjcf/coman_scene.xml"), robot->joint_names());
  sim::JointServo servo(&scene, sim::kDefaultServoSubsteps);
  // The right arm straightened and swung in across the legs: its hand into
  // the left thigh, its wrist into the right one.
  std::vector<double> target = scene.home_q();
  auto joint = [&](const char* name) { return robot->description().JointIndex(name); };
  const int shoulder = joint("RShLat");
  target[joint("RShSag")] = 0.0;
  target[shoulder] = 0.3;
  target[joint("RShYaw")] = 0.0;
  target[joint("RElbj")] = 0.0;
  LoadedStack stack = LoadStackFromString(PostureStack(target, avoid), "posture", *robot);
  model::RobotModel measured(robot->description(), test::SourcePath("mjcf/coman.xml"));
  model::SelfCollisionGeometry geometry(measured);
  daemon::Controller controller(std::move(robot), std::move(stack));
  const auto* sca = controller.stack().constraint<SelfCollisionAvoidance>("self_collision");
  scene.ResetToHome();
  wbc::robot_state_t msg{};
  sim::InitRobotState(scene, &msg);
  daemon::MeasuredState state;
  state.Resize(controller.robot());
  wbc::joint_command_t command{};
  wbc::controller_status_t status{};
  supervisor::JointReference reference;
  reference.Resize(scene.num_joints());
  const mjModel* m = scene.model();
  LoopResult r;
  for (int k = 0; k < ticks; ++k) {
    sim::FillRobotState(scene, k, &msg);
    REQUIRE(daemon::DecodeState(msg, controller.robot(), state).empty());
    const long allocations = test::CountAllocations([&] { controller.Tick(state, command, status); });
    if (k >= 100) r.tick_allocations += allocations;
    r.hold_ticks += command.mode != wbc::joint_command_t::MODE_TRACK;
    if (sca != nullptr) {
      r.max_close_pairs = std::max(r.max_close_pairs, sca->num_close_pairs());
      for (int p : sca->geometry().computed_pairs()) {
        r.min_distance_m = std::min(r.min_distance_m, sca->geometry().distances()[p].distance_m);
      }
    }
    measured.Update(state.q, state.v);
    r.penetrating_ticks += geometry.CountPenetrating(measured) > 0;
    supervisor::CopyCommandToReference(command, &reference);
    servo.Advance(reference);
    const mjData* d = scene.data();
    bool contact = false;
    for (int c = 0; c < d->ncon; ++c) {
      contact = contact || (m->body_weldid[m->geom_bodyid[d->contact[c].geom1]] != 0 &&
                            m->body_weldid[m->geom_bodyid[d->contact[c].geom2]] != 0);
    }
    r.contact_ticks += contact;
  }
  r.final_shoulder_error =
      std::abs(target[shoulder] - controller.robot().q()[controller.robot().qpos_address(shoulder)]);
  return r;
}

TEST_CASE("closed loop: a posture into the legs stops short of contact", "[constraints][self_collision]") {
  const LoopResult without = RunPostureLoop(false, 2500);
  const LoopResult with = RunPostureLoop(true, 2500);
  INFO("without: contact ticks " << without.contact_ticks << ", penetrating " << without.penetrating_ticks
       << ", shoulder error " << without.final_shoulder_error << "; with: min distance "
       << with.min_distance_m << ", contact ticks " << with.contact_ticks << ", shoulder error "
       << with.final_shoulder_error << ", close pairs " << with.max_close_pairs);
  // Without the constraint the command goes through the legs (the
  // simulated arm is stopped by the contact) ...
  CHECK(without.hold_ticks == 0);
  CHECK(without.contact_ticks > 100);
  CHECK(without.penetrating_ticks > 100);
  CHECK(without.final_shoulder_error < 0.02);
  // ... with it the arm stops short: no contact in the simulation, and the
  // commanded motion never below d_safe (to the damper's accuracy).
  CHECK(with.hold_ticks == 0);
  CHECK(with.contact_ticks == 0);
  CHECK(with.penetrating_ticks == 0);
  CHECK(with.min_distance_m >= SelfCollisionAvoidance::Config{}.safety_distance_m - 1e-4);
  CHECK(with.final_shoulder_error > 0.1);
  // Rows come into use as the arm closes in, and the tick allocates nothing.
  CHECK(with.max_close_pairs > 5);
  CHECK(with.tick_allocations == 0);
  CHECK(without.tick_allocations == 0);
}

}  // namespace
}  // namespace wbc::controllers
