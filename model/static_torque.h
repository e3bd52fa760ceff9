#pragma once
// The actuated torques that hold the robot still against gravity and given
// external wrenches, and how they change with the posture.
//
//   tau_s(q) = S (g(q) - sum_c J_c(q)^T w_c)                     (num_joints)
//
// the robot dynamics M qdd + h = S^T tau + sum_c J_c^T w_c at qd = 0,
// qdd = 0, with g the gravity part of h. For a hinge joint i (axis z_i
// through o_i, world), summing over everything distal to it,
//
//   tau_s,i = -z_i . W_i,   W_i = (C_i - o_i) x m_i gamma
//                                + sum_{c distal} ((p_c - o_i) x f_c + n_c)
//
// (C_i, m_i the CoM and mass of the subtree, gamma the gravity vector, w_c =
// [f_c; n_c] applied at p_c). Its posture Jacobian G = d tau_s / dq (num_joints
// x nv, in velocity coordinates: tau_s(q (+) v dt) = tau_s + G v dt + O(dt^2)),
// with the wrenches held fixed in the world, has for dof j with rotation
// axis w_j (world; zero for a translation):
//   j proximal to i:        G_ij = -w_j . (z_i x W_i + P_i^T z_i - (tr P_i) z_i),
//                           P_i = sum_k (p_k - o_i) F_k^T over i's forces
//   j distal to i (or i):   G_ij = -z_i . sum_{k distal to j} v_j(p_k) x F_k
//   otherwise:              G_ij = 0
// where v_j(p) is the velocity of point p when dof j moves at unit rate
// (MuJoCo's cdof). Checked against finite differences and mj_inverse in
// tests/model/static_torque_test.cc.
//
// A robot standing on its contacts does not keep its wrenches fixed when its
// posture changes: in static equilibrium the centre of pressure follows the
// CoM's ground projection (a squat whose CoM drifts 4 cm back loads the
// knees by several N m through the feet alone). With cop_follows_com, each
// wrench's line of action moves with the CoM's horizontal displacement,
// n_c += (P J_CoM dq) x f_c (P: projection orthogonal to gravity), which
// adds to every row i with contact c distal to it
//   G_i += z_i^T [f_c]_x P J_CoM.
//
// Precondition: every actuated joint is a hinge (COMAN's are; slide joints
// throw at construction).

#include <vector>

#include <Eigen/Core>

#include "model/robot_model.h"

namespace wbc::model {

class StaticTorque {
 public:
  // The wrenches w_W (world, one per frame) made statically consistent: the
  // closest ones, in the weighted norm sum_c |f_c|^2 + |n_c|^2 / L^2 (L =
  // moment_length_m, a contact patch's size), whose generalised force
  // balances gravity on the floating base, (sum_c J_c^T w_c)_base = g_base.
  // From zero wrenches this is the posture's own static distribution: the
  // weight shared between the contacts, a foot's moment only what its
  // position cannot carry (lateral balance by shifting weight, sagittal by
  // the ankles when the feet are side by side). In place; no allocation.
  // Without frames, or with a fixed base, nothing changes.
  void Balance(const RobotModel& robot, double moment_length_m, std::vector<Vector6d>& w_W);

  // `frames` (RobotModel frame indices) are where the wrenches of Compute
  // act. Throws std::invalid_argument for a non-hinge actuated joint.
  StaticTorque(const RobotModel& robot, std::vector<int> frames, bool cop_follows_com = false);

  // For the state of robot's last Update and world wrenches w_W (one per
  // frame, [force; torque] about the frame origin): tau_s (num_joints) and,
  // for the joints j with rows[j] true, row j of G (num_joints x nv; the
  // other rows are left as they are). No allocation.
  void Compute(const RobotModel& robot, const std::vector<Vector6d>& w_W,
               const std::vector<bool>& rows, Eigen::Ref<Eigen::VectorXd> tau_s,
               Eigen::Ref<Eigen::MatrixXd> G);

 private:
  std::vector<int> frames_;
  bool cop_follows_com_;
  Eigen::MatrixXd J_com_, PJ_com_;  // (3 x nv) CoM Jacobian, its horizontal part
  Eigen::RowVectorXd vertical_J_com_;  // (1 x nv) scratch
  std::vector<int> frame_body_;   // MuJoCo body of each frame
  std::vector<Eigen::Vector3d> p_frame_;  // frame origins, world (scratch)
  std::vector<int> joint_body_;   // MuJoCo body of each actuated joint
  std::vector<int> joint_mj_;     // MuJoCo joint id of each actuated joint
  std::vector<int> dof_body_;     // (nv) MuJoCo body of each dof
  std::vector<char> in_subtree_;  // (nbody x nbody) [b * nbody + root]: b distal to or root
  // Per dof j (nv): sum over the forces distal to its body of v_j(p) x F
  // (gravity at the subtree CoM, the wrenches' forces); scratch.
  Eigen::Matrix3Xd distal_moment_;
  Eigen::Matrix3Xd w_dof_;        // (3 x nv) rotation axis of each dof, world
  // Balance's scratch: A = base rows of [J_1^T .. J_k^T] (6 x 6k), J (6 x nv).
  Eigen::MatrixXd A_, J_;
  Eigen::VectorXd w_, residual_;
};

}  // namespace wbc::model
