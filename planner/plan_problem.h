#pragma once
// The planner's functions of x = [dv; w]: the configuration q = q_c (+) dv
// (MuJoCo's integration on the configuration manifold from a chart centre
// q_c, dv in velocity coordinates: base linear in the world, base angular
// in the base frame, then the joints) and the contact wrenches w (per
// contact frame [force; torque], world axes, about the frame's origin: what
// the environment applies to the robot). All derivatives are exact
// (analytic), in x:
//
//   d/d dv = (d/dv at q) T(dv),  T = I but for the base rotation block, the
//   right Jacobian of SO(3) at the base rotation increment omega = dv[3:6]
//   (quat = quat_c exp(omega)): J_r = I - (1 - cos t)/t^2 [omega]x +
//   (t - sin t)/t^3 [omega]x^2, t = |omega|.
//
// Hard rows (PlanProblem::HardRows, in this order):
//   pose     per contact 6 = 0: its origin (3), the y and z of the point
//            0.1 m along its x axis, the z of the point 0.1 m along its y
//            axis, each less its start value (six independent rows that fix
//            the pose near it)
//   balance  6 = 0: sum_c f_c + m gamma (forces), sum_c (p_c - c) x f_c + n_c
//            (moments about the CoM c): the base rows of g(q) = sum J_c^T w
//   distribution  (contacts.minimum_norm only) 6 (k - 1) = 0 for k
//            contacts: no internal wrench, N^T W w = 0 for N a basis of the
//            internal wrenches (those with zero resultant, at the contacts'
//            start poses) and W = diag(1, 1/L^2) per contact, L = 0.1 m:
//            the wrenches are the least-norm ones that balance the robot,
//            as StaticTorque::Balance gives, not a squeeze between the feet
//            that a position-controlled robot cannot choose
//   cone     per contact 8 <= 0, in the contact frame's axes at its start
//            pose: |f_x|, |f_y| <= mu f_z (linearised friction cone), the
//            centre of pressure (-n_y / f_z, n_x / f_z) inside the file's box
//   torque   per limited joint in [-sigma L, sigma L]: tau = S (g(q) -
//            sum_c J_c^T w) (model/static_torque.h, which gives d tau / dq)
//   distance per selected self-collision pair >= margin
//            (model/self_collision_geometry.h; SelectPairs; pairs farther
//            than kFarDistance read as kFarDistance, slope 0)
// Variable bounds: the joints within their limits; each contact's world
// f_z >= min_normal_force.
//
// Objectives (per task, PlanTask): Position 0.5 w |p_i(q) - p_i*|^2 over its
// indices, Orientation 0.5 w |r|^2 of three rows that vanish at the start
// orientation (TaskRows), Lowest w p_z(q), Posture 0.5 w |q_j -
// q_j,start|^2.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/robot_model.h"
#include "model/self_collision_geometry.h"
#include "model/static_torque.h"
#include "planner/plan_config.h"

namespace wbc::planner {

// Self-collision pairs farther than this, m, are flat (their row's value).
inline constexpr double kFarDistance = 0.15;
// The distance rows are the pairs nearer than this at a level's start
// (SelectPairs), plus any pair a level's answer brought closer than the
// margin (the planner then solves the level again with it).
inline constexpr double kPairSelectionDistance = 0.05;

struct RowBounds {
  Eigen::VectorXd lo, hi;
};

class PlanProblem {
 public:
  // The start configuration (keyframe plan.start) is the first chart centre
  // and gives the contacts' and the Position offsets' reference poses.
  // Throws std::invalid_argument naming a missing keyframe or frame.
  PlanProblem(model::RobotModel* robot, PlanConfig plan);

  int num_variables() const { return nv_ + 6 * num_contacts(); }
  int num_contacts() const { return static_cast<int>(contact_frames_.size()); }
  int num_hard_rows() const { return static_cast<int>(hard_lo_.size()); }
  const PlanConfig& plan() const { return plan_; }
  const model::RobotModel& robot() const { return *robot_; }
  const Eigen::VectorXd& start() const { return q_start_; }
  // Joint j's torque row (in HardRows), or -1 when it has no limit.
  int torque_row(int joint) const { return torque_row_[joint]; }
  // The joints with a limit, and their bound sigma L.
  const std::vector<int>& limited_joints() const { return limited_; }
  double torque_bound(int joint) const;
  // A limited joint's limit L, N m (before sigma); its row's bounds follow.
  // Throws std::invalid_argument for a joint without a torque row.
  void SetTorqueLimit(int joint, double limit);

  // The distance rows: the pairs within `within` m at q (e.g.
  // kPairSelectionDistance; 0: none), and `also` (pair indices of
  // SelfCollisionGeometry). Changes num_hard_rows(); returns the pairs.
  std::vector<int> SelectPairs(const Eigen::VectorXd& q, double within, const std::vector<int>& also);
  // The pairs nearer than the margin less tolerance at q (empty without
  // self-collision).
  std::vector<int> PenetratingPairs(const Eigen::VectorXd& q, double tolerance);
  const std::vector<int>& pairs() const { return pairs_; }

  // The Position task named `task`'s target (world, m), for the next
  // solves; false when the plan has no such task.
  bool SetPositionTarget(const std::string& task, const Eigen::Vector3d& target);
  // Its target now. Throws std::invalid_argument when there is no such task.
  Eigen::Vector3d PositionTarget(const std::string& task) const;

  void SetChart(const Eigen::VectorXd& q_centre) { q_centre_ = q_centre; }
  const Eigen::VectorXd& chart() const { return q_centre_; }
  Eigen::VectorXd Configuration(const Eigen::VectorXd& x) const;
  // x at q (dv = q (-) q_c) with wrenches w (6 per contact).
  Eigen::VectorXd Variables(const Eigen::VectorXd& q, const Eigen::VectorXd& w) const;
  // The wrenches of the static distribution at q (model::StaticTorque::Balance).
  Eigen::VectorXd BalancedWrenches(const Eigen::VectorXd& q);

  void VariableBounds(Eigen::VectorXd* lo, Eigen::VectorXd* hi) const;
  const Eigen::VectorXd& hard_lo() const { return hard_lo_; }
  const Eigen::VectorXd& hard_hi() const { return hard_hi_; }

  // Evaluates everything at x (the model is updated to Configuration(x)).
  void Evaluate(const Eigen::VectorXd& x);
  const Eigen::VectorXd& hard() const { return hard_; }            // (num_hard_rows)
  const Eigen::MatrixXd& hard_jacobian() const { return hard_J_; } // (rows x n)
  const Eigen::VectorXd& tau() const { return tau_; }              // (num_joints) static torques
  // The level's objective and, when gradient is not null, its gradient (n)
  // at the last Evaluate.
  double Objective(int level, Eigen::VectorXd* gradient = nullptr) const;
  // One task's value (Objective is the sum over the level): 0.5 w |r|^2 of
  // its rows, or for Lowest w r.
  double TaskValue(const PlanTask& task, Eigen::VectorXd* gradient = nullptr) const;
  // A task's rows r and their Jacobian (rows x n) at the last Evaluate:
  // Position the origin's error along its indices, Orientation (R e_x).(R0
  // e_y), (R e_x).(R0 e_z), (R e_y).(R0 e_z), Lowest the height, Posture
  // the joints' errors.
  int TaskRowCount(const PlanTask& task) const;
  void TaskRows(const PlanTask& task, Eigen::VectorXd* r, Eigen::MatrixXd* J) const;
  // Names of the hard rows, for messages ("torque LKneeSag").
  const std::vector<std::string>& hard_row_names() const { return hard_names_; }

 private:
  void AddRow(const std::string& name, double lo, double hi);
  // N^T W of the distribution rows (plan_problem.h's header comment).
  Eigen::MatrixXd MinimumNormRows() const;
  void ChartJacobian(const Eigen::VectorXd& dv);  // chart_rotation_
  // M (velocity coordinates) into x's: M T, T's one block applied.
  void ApplyChart(Eigen::Ref<Eigen::MatrixXd> M) const;

  model::RobotModel* robot_;
  PlanConfig plan_;
  int nv_;
  Eigen::VectorXd q_start_, q_centre_;
  std::vector<int> contact_frames_;
  std::vector<Eigen::Isometry3d> contact_start_;  // X_WC at the start
  std::vector<Eigen::Vector3d> position_target_;  // per Position task (levels flattened)
  std::vector<Eigen::Matrix3d> orientation_target_;  // per task: its frame's start orientation
  std::vector<const PlanTask*> tasks_;            // levels flattened
  std::vector<int> task_frame_;
  std::vector<std::vector<int>> task_joints_;     // per task: a Posture's joint indices
  std::vector<int> limited_, torque_row_;
  std::vector<double> limit_;                     // per joint, 0: none
  std::unique_ptr<model::StaticTorque> static_torque_;
  std::unique_ptr<model::SelfCollisionGeometry> collision_;
  std::vector<int> pairs_;                        // the distance rows' pairs
  int first_pose_row_ = 0, first_balance_row_ = 0, first_distribution_row_ = 0, first_cone_row_ = 0,
      first_torque_row_ = 0, first_distance_row_ = 0;
  Eigen::MatrixXd distribution_;  // (6 k - 6 x 6 k) when contacts.minimum_norm
  Eigen::VectorXd hard_lo_, hard_hi_;
  std::vector<std::string> hard_names_;
  // At the last Evaluate:
  Eigen::Matrix3d chart_rotation_ = Eigen::Matrix3d::Identity();  // T's base rotation block
  Eigen::VectorXd q_, hard_, tau_;
  Eigen::MatrixXd hard_J_, G_;
  std::vector<model::Vector6d> w_W_;
  std::vector<Eigen::MatrixXd> J_contact_;        // (6 x nv) each, velocity coordinates
  Eigen::Vector3d com_;
  Eigen::MatrixXd J_com_;
  std::vector<Eigen::MatrixXd> J_task_;           // (6 x nv) per task frame
};

}  // namespace wbc::planner
