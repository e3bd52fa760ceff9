// The stack on the real COMAN with the project's tasks and constraints:
// feet held still above a posture, under joint velocity and torque limits.

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "controllers/constraints/joint_velocity_limits.h"
#include "controllers/constraints/torque_limits.h"
#include "controllers/stack/stack.h"
#include "controllers/stack/task_rows.h"
#include "controllers/tasks/contact_task.h"
#include "controllers/tasks/postural_task.h"
#include "tests/controllers/stack/constant_items.h"
#include "tests/support/coman.h"

namespace wbc::controllers {
namespace {

struct ComanStack {
  std::unique_ptr<model::RobotModel> robot = test::LoadComan(true);
  std::unique_ptr<Stack> stack;
  TorqueLimits* torque = nullptr;
  JointVelocityLimits* speed = nullptr;
  ControlContext context;

  explicit ComanStack(double vmax) {
    const int nv = robot->nv();
    robot->Update(robot->Keyframe("home"), Eigen::VectorXd::Zero(nv));
    context.dt_s = 0.005;
    context.level = ControlLevel::kVelocity;
    stack = std::make_unique<Stack>(StackOptions(), nv);

    std::vector<std::unique_ptr<Task>> feet;
    for (const char* sole : {"l_sole", "r_sole"}) {
      TaskConfig c;
      c.name = std::string(sole) + "_contact";
      ContactTask::Config cc;
      cc.distal_link = sole;
      feet.push_back(std::make_unique<ContactTask>(c, cc, *robot));
    }
    stack->AddLevel(std::move(feet));

    TaskConfig pc;
    pc.name = "posture";
    pc.lambda = 0.1;
    auto posture = std::make_unique<PosturalTask>(pc, *robot);
    Eigen::VectorXd q_target(robot->num_joints());
    for (int j = 0; j < robot->num_joints(); ++j) {
      q_target(j) = robot->q()(robot->qpos_address(j)) + 0.2;
    }
    posture->SetTarget(q_target);
    std::vector<std::unique_ptr<Task>> level1;
    level1.push_back(std::move(posture));
    stack->AddLevel(std::move(level1));

    JointVelocityLimits::Config vc;
    vc.limit = vmax;
    auto v = std::make_unique<JointVelocityLimits>("joint_velocity", vc, *robot);
    speed = v.get();
    stack->AddConstraint(std::move(v));
    TorqueLimits::Config tc;
    tc.contacts = {"l_leg_ft", "r_leg_ft"};
    auto t = std::make_unique<TorqueLimits>("torque", tc, *robot);
    torque = t.get();
    stack->AddConstraint(std::move(t));
    // Standing: the measured state is the model's, each foot carries half the weight.
    torque->SetMeasuredJointState(robot->q(), robot->v(), Eigen::VectorXd(), 0.0);
    for (const char* ft : {"l_leg_ft", "r_leg_ft"}) {
      torque->SetMeasuredWrench(ft, Eigen::Vector3d(0, 0, 0.5 * robot->total_mass() * 9.81),
                                Eigen::Vector3d::Zero());
    }
  }
};

// The largest amount by which x violates the constraint's rows or bounds.
double Violation(const Constraint& c, const Eigen::VectorXd& x) {
  double v = 0.0;
  if (c.C().rows() > 0) {
    const Eigen::VectorXd Cx = c.C() * x;
    v = std::max({v, (c.l() - Cx).maxCoeff(), (Cx - c.u()).maxCoeff()});
  }
  return std::max({v, (c.lb() - x).maxCoeff(), (x - c.ub()).maxCoeff()});
}

// No level's weighted residual is worse at the final x than at its own
// solution (rows rebuilt from the tasks as updated by the last Solve).
void CheckHierarchy(const ComanStack& s, const StackResult& result) {
  for (int k = 0; k < s.stack->num_levels(); ++k) {
    INFO("level " << k);
    REQUIRE_FALSE(result.levels[k].skipped);
    double at_own = 0.0, at_final = 0.0;
    for (const auto& task : s.stack->levels()[k]) {
      TaskRows rows;
      BuildTaskRows(*task, *s.robot, s.context, rows);
      at_own += rows.Residual(result.levels[k].x);
      at_final += rows.Residual(result.x);
    }
    CHECK(at_final <= at_own + 1e-6 * std::max(1.0, at_own));
    CHECK(result.levels[k].residual == Approx(at_final).epsilon(1e-9).margin(1e-12));
  }
}

TEST_CASE("COMAN: feet above posture under speed and torque limits solves") {
  ComanStack s(0.6);
  const StackResult& result = s.stack->Solve(*s.robot, s.context);
  REQUIRE(result.status == StackStatus::kSolved);
  REQUIRE(result.x.allFinite());
  CheckHierarchy(s, result);
  // The constraints hold at x.
  const Eigen::VectorXd& x = result.x;
  for (int i = 0; i < x.size(); ++i) {
    CHECK(x(i) >= s.speed->lb()(i) - 1e-6);
    CHECK(x(i) <= s.speed->ub()(i) + 1e-6);
  }
  CHECK(Violation(*s.torque, x) < 1e-6);
  // The predicted torques are within the limits.
  Eigen::VectorXd tau(s.robot->num_joints());
  s.torque->PredictedTorques(x, tau);
  for (int j = 0; j < tau.size(); ++j) {
    CHECK(tau(j) >= s.torque->tau_min()(j) - 1e-3);
    CHECK(tau(j) <= s.torque->tau_max()(j) + 1e-3);
  }
  // The posture moves towards its target (all joints +0.2 rad).
  int towards = 0;
  for (int j = 0; j < s.robot->num_joints(); ++j) towards += x(s.robot->dof_address(j)) > 0.0;
  CHECK(towards > s.robot->num_joints() / 2);
}

TEST_CASE("COMAN: torque limits out of reach are relaxed, speed limits still hold") {
  // Base held (a hard, non-relaxable constraint), joints almost frozen
  // (1e-4 rad/s), 0.01 N m on the legs, and the legs' servos 0.05 rad behind
  // their reference: the torque they will apply (some 50 N m) cannot be
  // brought inside the limits at 1e-4 rad/s.
  ComanStack s(1e-4);
  Eigen::VectorXd q_meas = s.robot->q();
  for (const auto& joint : s.robot->description().GroupJoints("legs")) {
    q_meas[s.robot->qpos_address(s.robot->description().JointIndex(joint))] -= 0.05;
  }
  s.torque->SetMeasuredJointState(q_meas, s.robot->v(), Eigen::VectorXd(), 0.0);
  const int nv = s.robot->nv();
  auto base = std::make_unique<test::ConstantConstraint>("base_held", false, nv);
  Eigen::VectorXd lb = Eigen::VectorXd::Constant(nv, -std::numeric_limits<double>::infinity());
  Eigen::VectorXd ub = -lb;
  lb.head(6).setZero();
  ub.head(6).setZero();
  base->SetBounds(lb, ub);
  s.stack->AddConstraint(std::move(base));
  s.torque->SetLimit(*s.robot, "left_leg", 0.01);
  s.torque->SetLimit(*s.robot, "right_leg", 0.01);
  const StackResult& result = s.stack->Solve(*s.robot, s.context);
  REQUIRE(result.status == StackStatus::kRelaxed);
  // Relaxing the speed limits (stage 1, by at most half) is not enough: the torque rows relax.
  REQUIRE(result.relaxed_constraints == std::vector<std::string>{"torque"});
  REQUIRE(result.x.allFinite());
  CHECK(result.x.head(6).cwiseAbs().maxCoeff() <= 1e-6);
  for (int i = 0; i < result.x.size(); ++i) {
    CHECK(result.x(i) >= s.speed->lb()(i) - 1e-6);
    CHECK(result.x(i) <= s.speed->ub()(i) + 1e-6);
  }
  // The relaxation really was needed: some torque row is violated at x.
  CHECK(Violation(*s.torque, result.x) > 1e-6);

  CheckHierarchy(s, result);
}

TEST_CASE("COMAN: inactive tasks are updated, so a contact switched back on re-captures") {
  ComanStack s(0.6);
  s.stack->Solve(*s.robot, s.context);
  auto* contact = dynamic_cast<ContactTask*>(s.stack->FindTask("l_sole_contact"));
  REQUIRE(contact != nullptr);
  contact->mutable_config().active = false;
  s.stack->Solve(*s.robot, s.context);
  // The robot moves 5 cm up while the contact is off ...
  Eigen::VectorXd q = s.robot->Keyframe("home");
  q(2) += 0.05;
  s.robot->Update(q, Eigen::VectorXd::Zero(s.robot->nv()));
  s.stack->Solve(*s.robot, s.context);
  // ... and the contact, switched on again, holds the new pose, not the old.
  contact->mutable_config().active = true;
  const StackResult& result = s.stack->Solve(*s.robot, s.context);
  CHECK(result.x.allFinite());
  CHECK(contact->error().norm() < 1e-9);
  CHECK((contact->reference().translation() -
         s.robot->FramePose(contact->frame()).translation()).norm() < 1e-12);
}

}  // namespace
}  // namespace wbc::controllers
