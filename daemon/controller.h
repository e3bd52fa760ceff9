#pragma once
// The daemon's control loop, without any transport: one Tick per measured
// state turns the stack's solution into a joint command and a status.
//
// Open loop (the paper, eq. 10; the only kinematic state the stack loader
// accepts): q_d <- q_d (+) v_d dT, and the model, with the torque
// constraint's M qd of eq. 7-8, is evaluated at (q_d, v_d), the last
// command's state; the measured joint state and wrenches reach the torque
// constraint through the stack's per-tick Measurements (its servo
// prediction starts from the measured state). q_d starts at (and, after a
// stale or faulty period, restarts from) the measured q, so a resumed
// stream never makes the command jump.
//
// Trouble never produces a jump: a solver failure or a non-finite solution
// gives a hold command (the last reference, zero velocity) and a status that
// says why.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/config/stack_loader.h"
#include "daemon/measured_state.h"
#include "daemon/reference_policy.h"
#include "daemon/trajectory_sequence.h"
#include "model/robot_model.h"
#include "wbc/controller_status_t.hpp"
#include "wbc/joint_command_t.hpp"
#include "wbc/task_reference_t.hpp"
#include "controllers/constraints/torque_limits.h"

namespace wbc::controllers {
class CartesianTask;
}  // namespace wbc::controllers

namespace wbc::daemon {

// The status fault of a tick whose one trouble is a relaxed stack: this,
// then the names of the constraints relaxed ("stack relaxed velocity_limits").
inline constexpr char kRelaxedFault[] = "stack relaxed";

// The command carries the stack's servo gains (LoadedStack::servo) and a
// zero tau_ff: as in the paper, the joints are position controlled and the
// torque constraint shapes the motion they track. (A feed-forward of the
// model torques at the measured velocities and wrenches would close a loop
// through the contact sensors, which shakes a standing robot.)
class Controller {
 public:
  Controller(std::unique_ptr<model::RobotModel> robot, controllers::LoadedStack stack);
  ~Controller();

  // Solves one tick for `state` and fills `command` and `status` (both sized
  // by the constructor; the tick allocates nothing).
  void Tick(const MeasuredState& state, wbc::joint_command_t& command,
            wbc::controller_status_t& status);

  // Applies a WBC_REFERENCE message at time now_s (s, the state clock: the
  // time of the latest tick). KIND_POSE and KIND_TRAJECTORY start a segment
  // of the task's TrajectorySequence (trajectory_sequence.h: a move that
  // arrives as the task's previous move ends joins it in time and space).
  // A reference outside the stack file's `references` bounds is refused
  // (reference_policy.h). Returns an empty string, or one line saying why
  // it was refused.
  std::string ApplyReference(const wbc::task_reference_t& reference, double now_s);

  // The sender id every command and status carries (joint_command_t.sender,
  // controller_status_t.sender; wbcd draws one at start, or takes --sender).
  // 0 until set.
  void SetSender(int64_t sender) { sender_ = sender; }

  // Marks the state stream as interrupted: the next Tick restarts q_d from
  // the measured q.
  void Resynchronise() { synchronised_ = false; }
  // A new stream (another sender session: a restarted sim or bridge): as
  // Resynchronise, and the Cartesian, contact and CoM tasks capture their
  // targets again from the measured state at the next Tick, the running
  // trajectories are dropped and their clock restarts, and a hold is at the
  // measured state until a new command. (A postural task keeps its target:
  // the stack file's, or the last reference's.)
  void StartOver();

  // A hold command at the last reference (or at `state` if none was sent).
  void FillHold(const MeasuredState& state, wbc::joint_command_t& command) const;

  const model::RobotModel& robot() const { return *robot_; }
  const controllers::LoadedStack& stack() const { return stack_; }
  double dt_s() const { return stack_.context.dt_s; }
  // The last tick's solution x (nv): qd* or qdd; zero before the first good tick.
  const Eigen::VectorXd& solution() const { return x_; }

 private:
  // One per Cartesian task that has had a pose or trajectory reference
  // (kept when idle: the hand-over reads the segment before).
  struct Motion {
    controllers::CartesianTask* task;
    TrajectorySequence sequence;
  };
  void SizeMessages(wbc::joint_command_t& command, wbc::controller_status_t& status) const;
  // The trajectory clock for the tick at t_s, and the targets it gives.
  void AdvanceTrajectories(double t_s);
  // The governor's rate for the next tick, from this tick's torque rows.
  void UpdateGovernor(const wbc::controller_status_t& status);
  void FillStatus(const MeasuredState& state, const controllers::StackResult& result,
                  wbc::controller_status_t& status);
  void FillTorqueStatus(const MeasuredState& state, wbc::controller_status_t& status);
  void FillConstraintStatus(const controllers::StackResult& result,
                            wbc::controller_status_t& status) const;
  // tau(x) from the torque constraint's model (updated by the stack).
  void PredictTorques();
  // The state into the stack's per-tick Measurements; false if a wrench the
  // torque limits need is missing.
  bool ReadMeasurements(const MeasuredState& state, double t_s);
  // What the servos were sent, for the next tick's Measurements (the servo
  // prediction reads the next reported torque against it).
  void NoteSentReference(const wbc::joint_command_t& command);

  std::unique_ptr<model::RobotModel> robot_;
  controllers::LoadedStack stack_;
  controllers::TorqueLimits* torque_limits_;  // stack_'s, nullptr if none
  ReferencePolicy reference_policy_;          // stack_'s references bounds
  controllers::Measurements measurements_;  // the stack's per-tick input
  std::vector<int> wrench_slot_;  // per wrench of the state: its Measurements slot (-1: unused)
  std::vector<controllers::TorqueRowState> row_states_;  // (num_joints) scratch
  std::vector<Motion> motions_;

  int64_t sender_ = 0;
  bool synchronised_ = false;
  Eigen::VectorXd q_d_;      // (nq) kinematic state: configuration
  // (nv) kinematic state: velocity, the last command's qd* (0 while
  // holding). The model (and so the torque constraint's M qd of eq. 7-8) is
  // evaluated at (q_d, v_d).
  Eigen::VectorXd v_d_;
  Eigen::VectorXd q_model_;  // (nq) where the model was evaluated
  Eigen::VectorXd x_;        // (nv) last solution
  Eigen::VectorXd q_ref_;    // (num_joints) last commanded position
  Eigen::VectorXd tau_predicted_;  // (num_joints) tau(x) of the last solution
  bool has_reference_ = false;
  // The trajectories' clock, s, its rate in [0, 1] and the last tick's time.
  double trajectory_time_s_ = 0.0;
  double trajectory_rate_ = 1.0;
  double last_tick_s_ = 0.0;
  bool has_clock_ = false;
};

}  // namespace wbc::daemon
