#pragma once
// The robot dynamics constraint of the reference paper (section 3): the
// joint torques implied by the commanded motion stay in [tau_min, tau_max].
//
// Dynamics (project sign, see contact_generalized_force.h):
//   M qdd + h = S^T tau + sum_c J_c^T w_c
//   => tau = S (M qdd - D),  D = -h + sum_c J_c^T w_c            (nv)
// (the paper's D = -(C qd + G) - J_c^T f_c with f_c = -w_c).
// Only the actuated rows are bounded, each with its full row of M (the
// floating-base columns included): C = S M (num_joints x nv).
//
//   acceleration level, eq. (5):  S D + tau_min <= S M qdd <= S D + tau_max
//   velocity level, eq. (8), with qdd ~ (qd* - qd)/dT (eq. 6):
//     sigma (dT (S D + tau_min) + S M qd) <= S M qd*
//                                        <= sigma (dT (S D + tau_max) + S M qd)
//   sigma in (0, 1] (1 gives eq. 7); qd = robot.v(), the measured velocity.
//
// Contact term: measured F/T wrenches at the configured sensor frames
// (e.g. l_leg_ft, r_leg_ft), given with SetMeasuredWrench in the sensor's
// axes, as the wrench the distal side (foot and floor) applies to the robot
// at the sensor origin; rotated to world with the sensor's FramePose at each
// Update. The sensor frame's Jacobian carries it: the mass distal to the
// sensor (on COMAN, the part of the foot below the ankle sensor) is then
// counted both in h and in the measured wrench -- the paper's approximation.
//
// Filter (paper eq. 9). Printed as "w_t += (w_t - w_{t-1}) 0.9", which read
// literally adds 0.9 times the latest change to the latest sample: a lead
// (extrapolating) filter with gain 1.9 on every step, amplifying noise, not
// a smoother. We implement the evident intent, a first-order low-pass
// (exponential moving average) on each measured wrench:
//   w_f,t = w_f,t-1 + alpha (w_meas,t - w_f,t-1),  alpha in (0, 1]
// (alpha = 1: no filtering; the paper's 0.9 weights the newest sample by
// 0.9). The first sample after construction or ResetFilter() initialises
// w_f. Filtering happens once per SetMeasuredWrench call, in sensor axes.
//
// Limits: per joint, default +-URDF effort; Config::limits overrides them
// by joint name or SRDF group (paper: legs 50 -> 20 Nm), in order, later
// entries winning; SetLimit changes them at run time.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "controllers/constraints/constraint.h"

namespace wbc::controllers {

class TorqueLimits : public Constraint {
 public:
  struct Config {
    double sigma = 1.0;  // scaling of the velocity-level bounds, in (0, 1]
    double alpha = 1.0;  // wrench filter factor, in (0, 1]; 1 = no filter
    // dT of eq. (6)-(8), s: the time over which qd is taken to reach qd*.
    // 0 = the control period. A position-controlled joint does not reach
    // its velocity reference within one 1 ms tick but within its servo's
    // time constant (sqrt(M/kp), ~10 ms for COMAN's knee at kp 1000), so a
    // horizon of that order predicts the torques the servo will apply.
    double horizon_s = 0.0;
    // First-order filter factor, in (0, 1], for the measured velocity qd of
    // eq. (7)-(8), like alpha for the wrenches (1 = no filter). Measured
    // velocities carry the contact's vibration; through the (1 - sigma) M qd
    // term of eq. (8) it reaches the bounds amplified by 1/dT.
    double velocity_alpha = 1.0;
    std::vector<std::string> contacts;  // F/T sensor frames (RobotModel frames)
    // (joint or SRDF group name, symmetric limit in N m > 0), applied in order.
    std::vector<std::pair<std::string, double>> limits;
  };

  // Throws std::invalid_argument for an unknown frame, joint or group
  // (listing the known ones), sigma/alpha outside (0, 1], a limit <= 0, or a
  // joint without URDF effort and no override.
  TorqueLimits(std::string name, Config config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;
  bool relaxable() const override { return true; }

  int num_contacts() const { return static_cast<int>(frames_.size()); }
  const std::vector<std::string>& contact_names() const { return cfg_.contacts; }
  // Index of a configured contact frame, -1 if it is not one. No allocation.
  int ContactIndex(const std::string& frame) const;
  // A new measurement (force N, torque N m, sensor axes, wrench on the
  // robot at the sensor origin); filtered here. No allocation. The string
  // form throws std::invalid_argument for a frame that is not a contact.
  void SetMeasuredWrench(int contact, const Eigen::Vector3d& force_S,
                         const Eigen::Vector3d& torque_S);
  void SetMeasuredWrench(const std::string& frame, const Eigen::Vector3d& force_S,
                         const Eigen::Vector3d& torque_S);
  void ResetFilter();
  const model::Vector6d& filtered_wrench(int contact) const { return w_S_[contact]; }  // sensor axes
  const model::Vector6d& contact_wrench_world(int contact) const { return w_W_[contact]; }

  // Symmetric limit +-tau (N m, > 0) for a joint or an SRDF group. Throws
  // std::invalid_argument listing joints and groups for an unknown name.
  void SetLimit(const model::RobotModel& robot, const std::string& joint_or_group, double tau);
  const Eigen::VectorXd& tau_min() const { return tau_min_; }  // (num_joints) N m
  const Eigen::VectorXd& tau_max() const { return tau_max_; }  // (num_joints) N m
  double sigma() const { return cfg_.sigma; }
  double alpha() const { return cfg_.alpha; }

  // The torques (num_joints) the candidate x implies, for the state and
  // wrenches of the last Update:
  //   velocity:      S (M (x - qd)/dT + h - sum J^T w) = (C x - S M qd)/dT - S D
  //   acceleration:  S (M x + h - sum J^T w)           =  C x - S D
  // Precondition: Update was called. No allocation.
  void PredictedTorques(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> tau) const;
  // sum_c J_c^T w_c (nv) and D = -h + sum_c J_c^T w_c (nv), last Update.
  const Eigen::VectorXd& contact_generalized_force() const { return tau_c_; }
  const Eigen::VectorXd& D() const { return D_; }

 private:
  Config cfg_;
  std::vector<int> frames_;
  std::vector<int> dof_;
  std::vector<model::Vector6d> w_S_, w_W_;
  std::vector<bool> has_measurement_;
  Eigen::VectorXd tau_min_, tau_max_;  // (num_joints)
  Eigen::VectorXd tau_c_, D_;          // (nv)
  Eigen::VectorXd D_a_, Mqd_a_;        // (num_joints)
  Eigen::VectorXd qd_f_;               // (nv) filtered measured velocity
  bool has_velocity_ = false;
  Eigen::MatrixXd J_;                  // (6 x nv) scratch
  double dt_s_ = 0.001;
  ControlLevel level_ = ControlLevel::kVelocity;
};

}  // namespace wbc::controllers
