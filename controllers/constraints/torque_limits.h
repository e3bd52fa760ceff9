#pragma once
// The robot dynamics constraint: the torque of every actuated joint stays in
// its limits [tau_min, tau_max] (default +-URDF effort; Config::limits
// overrides them by joint or SRDF group, in order; SetLimit at run time).
//
// Three parts, each per joint j:
//
// 1. The torque the next command makes the robot apply, affine in x:
//    prediction: servo (default) -- what the position servos will apply, as
//      the next state reports it (servo_torque_prediction.h): eq. (5) at the
//      acceleration the servos produce. The rows are bounds on x_{dof j}.
//    prediction: dynamics -- the paper's eq. (5) / (6)-(7)
//      (dynamics_torque_prediction.h), rows S M / dT on x.
//
// 2. The bounds in force [lo_j, hi_j], in torque:
//    form: tighten (default) -- the limits shrunk about their centre c by
//      sigma: c +- sigma (tau_max - tau_min) / 2. For every sigma in (0, 1]
//      they lie inside the limits: sigma only tightens.
//    form: paper -- eq. (8) as printed, sigma (dT (D + tau_lim) + M qd) <=
//      M qd* <= ..., which in torque is
//        lo = sigma tau_min - (1 - sigma) (S D + S M qd / dT)   (hi alike):
//      limits scaled by sigma and shifted by (1 - sigma) (S D + S M qd / dT).
//      At small dT the shift is dominated by S M qd / dT, 1000 times the
//      momentum of the joint's row at 1 ms: on a squatting humanoid it
//      moves the torso's bounds by tens of N m, past the limits. Only with
//      prediction: dynamics at the velocity level (for reproducing the paper).
//
// 3. Static rows (static_gain > 0). tau_s (model/static_torque.h) is the
//    torque that holds the current posture still against gravity and the
//    measured wrenches made statically consistent (StaticTorque::Balance:
//    their dynamic part, a bounce, is not the posture's); the one-tick prediction cannot see that it grows
//    with the posture (a squatting knee, a reaching shoulder), so the motion
//    could walk into a posture the joint cannot hold. With G = d tau_s / dq,
//      static_gain (lo_s - tau_s) <= dT G x <= static_gain (hi_s - tau_s)
//    (acceleration level: dT^2 G x + dT G v in place of dT G x, the posture
//    after one semi-implicit Euler step), as rows divided by dT (N m/s)
//    lets tau_s approach [lo_s, hi_s] by at most static_gain of the
//    remaining distance per tick, with [lo_s, hi_s] the tighten form's
//    bounds [lo_t, hi_t] shrunk by static_margin about their centre: the
//    reserve left for braking, and for what moves tau_s besides the
//    commanded motion (the wrenches' distribution between the feet).
//
// Relaxation (no motion inside the limits exists): a joint whose tau_s
// (through a 20 ms low-pass, so that a contact transient or the stance's
// rocking does not count) is outside [lo_t, hi_t] cannot hold its posture
// within its bounds. Its torque bounds widen to tau_s plus a reserve of 20 %
// of tau_s and 5 % of the bound (to stop a sag and hold; never beyond the
// effort), it is reported
// relaxed, and its static row keeps only "no worse" (dT G x <= 0 on the side
// exceeded): the robot holds rather than sinks, and is not driven harder
// than holding needs. It is in force again once tau_s is back inside by 2 %
// of the bounds' width.
//
// Rows as the stack sees them: servo: the torque rows are the bounds lb, ub
// of the joints' dofs and C holds the static rows (num_joints, or none when
// static_gain = 0); dynamics: C = [torque rows (num_joints); static rows].
// Inputs of each Update: the context's Measurements (control_context.h):
// the wrench of each contact (the F/T frames, found among the measured
// frames once; contact_wrenches.h: filter alpha), and for the servo
// prediction the measured joint state and what the servos were last sent
// (it reads the reported torque against it). Without Measurements in the
// context (tools, tests), the setters below give the same inputs.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "controllers/constraints/constraint.h"
#include "controllers/constraints/contact_wrenches.h"
#include "controllers/constraints/dynamics_torque_prediction.h"
#include "controllers/constraints/servo_torque_prediction.h"
#include "model/servo_model.h"
#include "model/static_torque.h"

namespace wbc::controllers {

enum class TorquePrediction { kServo, kDynamics };
enum class TorqueForm { kTighten, kPaper };
const char* ToString(TorquePrediction prediction);
const char* ToString(TorqueForm form);

// A joint's torque rows in a solution (TorqueLimits::RowStates).
enum class TorqueRowState : int8_t {
  kFree = 0,     // in force, not binding
  kLower = 1,    // the torque row binds at its lower bound
  kUpper = 2,    // the torque row binds at its upper bound
  kStatic = 3,   // the static row binds (the posture's holding torque at its bound)
  kRelaxed = 4,  // widened to hold: its posture cannot be held within the bounds
};

class TorqueLimits : public Constraint {
 public:
  struct Config {
    TorquePrediction prediction = TorquePrediction::kServo;
    TorqueForm form = TorqueForm::kTighten;
    double sigma = 1.0;           // in (0, 1]
    double alpha = 1.0;           // wrench filter, in (0, 1]; 1 = no filter
    double horizon_s = 0.0;       // dynamics: dT of eq. (6)-(8), s; 0 = control period
    double velocity_alpha = 1.0;  // dynamics: filter of qd in eq. (7)-(8), in (0, 1]
    double static_gain = 0.1;     // static rows, in [0, 1]; 0 = none
    // Static rows keep the holding torque this fraction of the bounds'
    // half-width inside them, in [0, 1): the reserve for braking, for the
    // stance's rocking and for what moves the holding torque besides the
    // commanded motion (too small a reserve lets the stance's rocking drive a
    // squatting knee into its bounds, where it conflicts with the velocity
    // limits).
    double static_margin = 0.3;
    // A measured torque outside the nominal limits by more than this is a
    // fault (reported by the daemon), N m, > 0.
    double measured_tolerance_Nm = 1.0;
    std::vector<std::string> contacts;  // F/T sensor frames (RobotModel frames)
    // (joint or SRDF group name, symmetric limit in N m > 0), applied in order.
    std::vector<std::pair<std::string, double>> limits;
    model::ServoModel servo;  // servo: the robot's servos (empty kp: DefaultServoModel)
  };

  // Throws std::invalid_argument for an unknown frame, joint or group
  // (listing the known ones), a number outside its range, form paper with
  // prediction servo, or a joint without URDF effort and no override.
  TorqueLimits(std::string name, Config config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;
  int relaxation_stage() const override { return 2; }  // after the velocity limits
  const Config& config() const { return cfg_; }

  int num_contacts() const { return wrenches_.size(); }
  const std::vector<std::string>& contact_frames() const { return wrenches_.names(); }
  const std::vector<std::string>& contact_names() const { return wrenches_.names(); }
  // Index of a configured contact frame, -1 if it is not one. No allocation.
  int ContactIndex(const std::string& frame) const { return wrenches_.Index(frame); }
  // A new measurement (force N, torque N m, sensor axes, wrench on the robot
  // at the sensor origin); filtered here. No allocation. The string form
  // throws std::invalid_argument for a frame that is not a contact.
  void SetMeasuredWrench(int contact, const Eigen::Vector3d& force_S,
                         const Eigen::Vector3d& torque_S);
  void SetMeasuredWrench(const std::string& frame, const Eigen::Vector3d& force_S,
                         const Eigen::Vector3d& torque_S);
  // The measured configuration (nq), velocity (nv) and joint torques
  // (num_joints) the servos act from, and when they were measured (s), for
  // use without Measurements in the context (which take precedence). No
  // allocation. Until it is first called the model's state is used.
  void SetMeasuredJointState(const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& v,
                             const Eigen::Ref<const Eigen::VectorXd>& tau, double t_s);
  // The joint references (num_joints, URDF order) the servos were sent
  // after the last Update, hold commands included. No allocation.
  void SetSentReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                        const Eigen::Ref<const Eigen::VectorXd>& qd_ref);
  void ResetFilter();
  const model::Vector6d& filtered_wrench(int contact) const { return wrenches_.filtered(contact); }
  const model::Vector6d& contact_wrench_world(int contact) const { return wrenches_.world()[contact]; }

  // Symmetric limit +-tau (N m, > 0) for a joint or an SRDF group. Throws
  // std::invalid_argument listing joints and groups for an unknown name.
  void SetLimit(const model::RobotModel& robot, const std::string& joint_or_group, double tau);
  const Eigen::VectorXd& tau_min() const { return tau_min_; }  // (num_joints) N m, nominal
  const Eigen::VectorXd& tau_max() const { return tau_max_; }  // (num_joints) N m, nominal
  double sigma() const { return cfg_.sigma; }
  double alpha() const { return wrenches_.alpha(); }

  // The last Update's bounds in force on the predicted torque (num_joints,
  // N m): part 2's [lo, hi], widened to hold a relaxed joint.
  const Eigen::VectorXd& bound_min() const { return lo_; }
  const Eigen::VectorXd& bound_max() const { return hi_; }
  const Eigen::VectorXd& static_torque() const { return tau_s_; }  // (num_joints) N m
  bool relaxed(int joint) const { return relaxed_[joint] != 0; }

  // The torques (num_joints) that the candidate x implies, for the state of
  // the last Update. No allocation.
  void PredictedTorques(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> tau) const;
  // Each joint's rows in the solution x (num_joints entries): binding when
  // within tol_Nm of a bound; the torque row before the static one. No
  // allocation when `states` has the size.
  void RowStates(const Eigen::Ref<const Eigen::VectorXd>& x, double tol_Nm,
                 std::vector<TorqueRowState>& states) const;

 private:
  void UpdateRelaxation();
  void FillRows(const model::RobotModel& robot, const ControlContext& context);

  Config cfg_;
  ContactWrenches wrenches_;
  model::StaticTorque statics_;
  ServoTorquePrediction servo_;
  DynamicsTorquePrediction dynamics_;
  std::vector<int> dof_;
  Eigen::VectorXd effort_;             // (num_joints)
  Eigen::VectorXd tau_min_, tau_max_;  // (num_joints) nominal
  Eigen::VectorXd lo_t_, hi_t_;        // (num_joints) tighten form's bounds
  Eigen::VectorXd lo_, hi_;            // (num_joints) in force
  Eigen::VectorXd tau_s_;              // (num_joints) static torque
  Eigen::VectorXd tau_s_f_;            // (num_joints) filtered, for the relaxation
  bool has_static_filter_ = false;
  Eigen::MatrixXd G_;                  // (num_joints x nv) d tau_s / dq
  std::vector<model::Vector6d> w_static_;  // the posture's static wrenches (StaticTorque::Balance)
  std::vector<bool> static_rows_;      // which rows of G to compute
  std::vector<char> relaxed_;          // (num_joints)
  // Reads the context's Measurements (resolving the contacts among its
  // wrench frames the first time). Throws std::invalid_argument if a contact
  // is not among them.
  void ReadMeasurements(const Measurements& m);
  const Measurements* resolved_for_ = nullptr;  // whose wrench frames wrench_slot_ indexes
  std::vector<int> wrench_slot_;                // per contact
  Eigen::VectorXd q_meas_, v_meas_, tau_meas_;  // (nq), (nv), (num_joints)
  double t_meas_s_ = 0.0;
  bool has_measured_state_ = false;
  int static_row0_ = 0;                // first static row of C
  double dt_s_ = 0.001;
  ControlLevel level_ = ControlLevel::kVelocity;
  mutable Eigen::VectorXd tau_scratch_;  // (num_joints)
};

}  // namespace wbc::controllers
