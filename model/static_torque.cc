#include "model/static_torque.h"

#include <stdexcept>

#include <Eigen/Cholesky>
#include <mujoco/mujoco.h>

namespace wbc::model {
namespace {

Eigen::Map<const Eigen::Vector3d> Vec3(const mjtNum* p) { return Eigen::Map<const Eigen::Vector3d>(p); }

}  // namespace

StaticTorque::StaticTorque(const RobotModel& robot, std::vector<int> frames, bool cop_follows_com)
    : frames_(std::move(frames)), cop_follows_com_(cop_follows_com) {
  const mjModel* m = robot.mj_model();
  for (int f : frames_) frame_body_.push_back(robot.FrameBody(f));
  for (int j = 0; j < robot.num_joints(); ++j) {
    const int dof = robot.dof_address(j);
    const int jnt = m->dof_jntid[dof];
    if (m->jnt_type[jnt] != mjJNT_HINGE) {
      throw std::invalid_argument("StaticTorque: joint '" + robot.joint_names()[j] +
                                  "' is not a hinge; only hinge joints are supported");
    }
    joint_mj_.push_back(jnt);
    joint_body_.push_back(m->jnt_bodyid[jnt]);
  }
  for (int i = 0; i < m->nv; ++i) dof_body_.push_back(m->dof_bodyid[i]);
  const int nb = m->nbody;
  in_subtree_.assign(static_cast<std::size_t>(nb) * nb, 0);
  for (int b = 0; b < nb; ++b) {
    for (int a = b;; a = m->body_parentid[a]) {
      in_subtree_[static_cast<std::size_t>(b) * nb + a] = 1;
      if (a == 0) break;
    }
  }
  p_frame_.assign(frames_.size(), Eigen::Vector3d::Zero());
  J_com_.setZero(3, m->nv);
  vertical_J_com_.setZero(1, m->nv);
  PJ_com_.setZero(3, m->nv);
  A_.setZero(6, 6 * static_cast<int>(frames_.size()));
  J_.setZero(6, m->nv);
  w_.setZero(6 * static_cast<int>(frames_.size()));
  residual_.setZero(6);
  distal_moment_.setZero(3, m->nv);
  w_dof_.setZero(3, m->nv);
}

void StaticTorque::Balance(const RobotModel& robot, double moment_length_m,
                           std::vector<Vector6d>& w_W) {
  const mjModel* m = robot.mj_model();
  if (frames_.empty() || m->njnt == 0 || m->jnt_type[0] != mjJNT_FREE) return;
  const int k = static_cast<int>(frames_.size());
  for (int c = 0; c < k; ++c) {
    robot.FrameJacobian(frames_[c], J_);
    A_.middleCols<6>(6 * c) = J_.leftCols<6>().transpose();
    w_.segment<6>(6 * c) = w_W[c];
  }
  // w <- w - W^-1 A^T (A W^-1 A^T)^-1 (A w - g_base), W^-1 = diag(1, L^2) per contact.
  residual_.noalias() = A_ * w_;
  residual_ -= robot.gravity().head<6>();
  Eigen::Matrix<double, 6, 1> W_inv;
  const double L2 = moment_length_m * moment_length_m;
  W_inv << 1, 1, 1, L2, L2, L2;
  Eigen::Matrix<double, 6, 6> AWAt = Eigen::Matrix<double, 6, 6>::Zero();
  for (int c = 0; c < k; ++c) {
    const Eigen::Matrix<double, 6, 6> A_c = A_.middleCols<6>(6 * c);
    AWAt.noalias() += A_c * W_inv.asDiagonal() * A_c.transpose();
  }
  const Eigen::Matrix<double, 6, 1> y = AWAt.ldlt().solve(Eigen::Matrix<double, 6, 1>(residual_));
  for (int c = 0; c < k; ++c) {
    const Eigen::Matrix<double, 6, 6> A_c = A_.middleCols<6>(6 * c);
    w_W[c] = w_.segment<6>(6 * c) - W_inv.asDiagonal() * (A_c.transpose() * y);
  }
}

void StaticTorque::Compute(const RobotModel& robot, const std::vector<Vector6d>& w_W,
                           const std::vector<bool>& rows, Eigen::Ref<Eigen::VectorXd> tau_s,
                           Eigen::Ref<Eigen::MatrixXd> G) {
  const mjModel* m = robot.mj_model();
  const mjData* d = robot.mj_data();
  const int nb = m->nbody;
  const int nv = m->nv;
  const Eigen::Vector3d gamma = Vec3(m->opt.gravity);
  auto distal = [&](int body, int root) {
    return in_subtree_[static_cast<std::size_t>(body) * nb + root] != 0;
  };
  for (std::size_t c = 0; c < frames_.size(); ++c) {
    p_frame_[c] = robot.FramePose(frames_[c]).translation();
  }
  const bool follow = cop_follows_com_ && !frames_.empty() && gamma.squaredNorm() > 0.0;
  if (follow) {
    robot.CenterOfMassJacobian(J_com_);
    const Eigen::Vector3d vertical = gamma.normalized();
    vertical_J_com_.noalias() = vertical.transpose() * J_com_;
    PJ_com_ = J_com_;
    PJ_com_.noalias() -= vertical * vertical_J_com_;
  }
  // Per dof: its rotation axis and the moment change of everything distal to
  // it when it moves at unit rate.
  for (int j = 0; j < nv; ++j) {
    const int b = dof_body_[j];
    const Eigen::Vector3d w = Vec3(d->cdof + 6 * j);
    const Eigen::Vector3d v = Vec3(d->cdof + 6 * j + 3);
    const Eigen::Vector3d origin = Vec3(d->subtree_com + 3 * m->body_rootid[b]);
    auto velocity = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return v + w.cross(p - origin); };
    w_dof_.col(j) = w;
    Eigen::Vector3d sum =
        velocity(Vec3(d->subtree_com + 3 * b)).cross(m->body_subtreemass[b] * gamma);
    for (std::size_t c = 0; c < frames_.size(); ++c) {
      if (!distal(frame_body_[c], b)) continue;
      sum += velocity(p_frame_[c]).cross(w_W[c].head<3>());
    }
    distal_moment_.col(j) = sum;
  }
  for (int i = 0; i < static_cast<int>(joint_body_.size()); ++i) {
    const int b = joint_body_[i];
    const int dof_i = m->jnt_dofadr[joint_mj_[i]];
    const Eigen::Vector3d z = Vec3(d->xaxis + 3 * joint_mj_[i]);
    const Eigen::Vector3d o = Vec3(d->xanchor + 3 * joint_mj_[i]);
    // W = sum r x F + n over the joint's distal forces, P = sum r F^T.
    const Eigen::Vector3d r_g = Vec3(d->subtree_com + 3 * b) - o;
    const Eigen::Vector3d F_g = m->body_subtreemass[b] * gamma;
    Eigen::Vector3d W = r_g.cross(F_g);
    Eigen::Matrix3d P = r_g * F_g.transpose();
    for (std::size_t c = 0; c < frames_.size(); ++c) {
      if (!distal(frame_body_[c], b)) continue;
      const Eigen::Vector3d r = p_frame_[c] - o;
      const Eigen::Vector3d f = w_W[c].head<3>();
      W += r.cross(f) + w_W[c].tail<3>();
      P += r * f.transpose();
    }
    tau_s[i] = -z.dot(W);
    if (!rows[i]) continue;
    const Eigen::Vector3d u = z.cross(W) + P.transpose() * z - P.trace() * z;
    for (int j = 0; j < nv; ++j) {
      const int bj = dof_body_[j];
      const bool proximal = bj == b ? j < dof_i : distal(b, bj);
      if (proximal) {
        G(i, j) = -w_dof_.col(j).dot(u);
      } else if (distal(bj, b)) {
        G(i, j) = -z.dot(distal_moment_.col(j));
      } else {
        G(i, j) = 0.0;
      }
    }
    if (!follow) continue;
    for (std::size_t c = 0; c < frames_.size(); ++c) {
      if (!distal(frame_body_[c], b)) continue;
      // d tau = -z . (dp x f) = (z x f) . dp, dp = P J_CoM dq.
      const Eigen::Vector3d zxf = z.cross(w_W[c].head<3>());
      G.row(i).noalias() += zxf.transpose() * PJ_com_;
    }
  }
}

}  // namespace wbc::model
