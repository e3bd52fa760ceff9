#pragma once
// Kinematics and dynamics of a floating-base robot, computed by MuJoCo.
//
//   M(q) qdd + h(q, v) = S^T tau + sum_c J_c(q)^T w_c
//
// q (nq) and v (nv) are MuJoCo's generalised coordinates: free joint
// [p_WB (3), quat_WB (4, w x y z)] then joints; v = [v_WB world-aligned (3),
// w_B in the base frame (3), joint rates]. h is MuJoCo's bias (Coriolis,
// centrifugal, gravity) minus its passive forces (joint damping), so that
// M qdd + h - sum J_c^T w_c is exactly the actuator torque (mj_inverse).
// Jacobians are 6 x nv, rows [linear; angular], world-aligned, taken at the
// frame's origin; a wrench w = [force; torque] is world-aligned and taken
// about the same point, so J^T w is its generalised force.
//
// Usage: Update(q, v) once per tick, then query. No heap allocation after
// construction. Update computes what the queries need (kinematics without
// geom poses, CoM quantities, the composite inertia, bias, velocities of the
// bodies), not MuJoCo's whole forward pipeline: no collisions, no geoms.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/robot_description.h"

struct mjModel_;
struct mjData_;

namespace wbc::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;

class RobotModel {
 public:
  // Loads the MJCF (normally the output of wbc-urdf2mjcf for this URDF) and
  // checks that every actuated URDF joint and named frame exists in it.
  // Throws std::runtime_error naming the file and the missing item.
  RobotModel(RobotDescription description, const std::string& mjcf_path);
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  int nq() const;
  int nv() const;
  int num_joints() const;  // actuated joints, URDF order
  const RobotDescription& description() const { return description_; }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const mjModel_* mj_model() const { return model_; }
  // MuJoCo's data at the last Update (kinematics, com quantities, cdof,
  // inertia; no geom poses, no contacts): for model/ algorithms that read
  // MuJoCo's tree quantities directly (static_torque.h).
  const mjData_* mj_data() const { return data_; }

  // Maps between URDF joint order and MuJoCo addresses.
  int qpos_address(int joint) const { return qpos_address_[joint]; }
  int dof_address(int joint) const { return dof_address_[joint]; }
  // Index of a named frame (a site in the MJCF, or a body); throws
  // std::invalid_argument listing the known frames.
  int FrameIndex(const std::string& name) const;
  const std::vector<std::string>& frame_names() const { return frame_names_; }
  // The MuJoCo body a frame is fixed to.
  int FrameBody(int frame) const { return frames_[frame].body; }
  // The frame's origin in that body's frame (zero for a body's own frame).
  Eigen::Vector3d FrameOffset(int frame) const;

  // Sets the state; every query below refers to the last Update.
  // q (nq x 1), v (nv x 1).
  void Update(const Eigen::Ref<const Eigen::VectorXd>& q,
              const Eigen::Ref<const Eigen::VectorXd>& v);
  // The frames' poses alone at q (nq x 1; MuJoCo's kinematics, a fraction
  // of Update's cost): FramePose refers to q from then on, every other
  // query (q(), v(), the dynamics, Jacobians, CoM) still to the last Update.
  // For kinematics-only users such as the base estimator. No allocation.
  void UpdateFramePoses(const Eigen::Ref<const Eigen::VectorXd>& q);
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }

  const Eigen::MatrixXd& mass_matrix() const { return M_; }  // (nv x nv)
  const Eigen::VectorXd& bias() const { return h_; }         // h (nv x 1)
  // g(q) (nv x 1) = -m J_CoM^T gravity, computed on the first call after
  // an Update (no allocation).
  const Eigen::VectorXd& gravity() const;

  Eigen::Isometry3d FramePose(int frame) const;  // X_WF
  // J_WF (6 x nv): [v_WF; w_WF] = J v, at the frame origin, world-aligned.
  void FrameJacobian(int frame, Eigen::Ref<Eigen::MatrixXd> J_WF) const;
  // Jdot v (6 x 1): the frame's classical acceleration when qdd = 0.
  Vector6d FrameBiasAcceleration(int frame) const;

  Eigen::Vector3d CenterOfMass() const;                               // p_WCoM
  // J_WCoM (3 x nv), from MuJoCo's cdof in O(nv): the column of dof i on
  // body b is (m_sub(b) / m) (cdof_lin_i + cdof_ang_i x (c_sub(b) - o)), o
  // the point cdof refers to, c_sub / m_sub the CoM / mass of b's subtree
  // (what mj_jacSubtreeCom gives, without a Jacobian per body). Computed
  // once per Update and cached.
  void CenterOfMassJacobian(Eigen::Ref<Eigen::MatrixXd> J_WCoM) const;
  Eigen::Vector3d CenterOfMassBiasAcceleration() const;               // Jdot v
  double total_mass() const;

  // q_out = q (+) v dt on the configuration manifold (mj_integratePos).
  void Integrate(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v, double dt_s,
                 Eigen::Ref<Eigen::VectorXd> q_out) const;
  // v such that q2 = q1 (+) v dt (mj_differentiatePos).
  void Difference(const Eigen::Ref<const Eigen::VectorXd>& q1,
                  const Eigen::Ref<const Eigen::VectorXd>& q2, double dt_s,
                  Eigen::Ref<Eigen::VectorXd> v_out) const;

  // The MJCF keyframe `name` as q (nq); throws if there is none.
  Eigen::VectorXd Keyframe(const std::string& name) const;

 private:
  struct Frame {
    std::string name;
    int body;  // MuJoCo body id
    bool is_site;
    int id;    // site or body id
  };
  void ComputeBodyBiasAccelerations() const;
  void ComputeCenterOfMassJacobian() const;

  RobotDescription description_;
  mjModel_* model_ = nullptr;
  mjModel_* kinematics_model_ = nullptr;  // model_ with ngeom = 0 (Update's mj_kinematics)
  mjData_* data_ = nullptr;
  std::vector<std::string> joint_names_;
  std::vector<int> qpos_address_, dof_address_;
  std::vector<Frame> frames_;
  std::vector<std::string> frame_names_;
  Eigen::VectorXd q_, v_, h_;
  Eigen::MatrixXd M_;
  mutable Eigen::VectorXd g_;  // (nv) valid when g_valid_
  mutable bool g_valid_ = false;
  mutable Eigen::Matrix3Xd J_com_;  // (3 x nv) valid when J_com_valid_
  mutable bool J_com_valid_ = false;
  // Scratch, sized at construction.
  mutable Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> body_acc_;  // (nbody x 6) com-based
  mutable Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jac_p_, jac_r_;
  mutable bool body_acc_valid_ = false;
};

}  // namespace wbc::model
