#include "model/robot_model.h"

#include <stdexcept>

#include <mujoco/mujoco.h>

#include "model/join.h"

namespace wbc::model {
namespace {

mjModel* LoadMjcf(const std::string& path) {
  char error[1024] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!model) throw std::runtime_error(path + ": cannot load MJCF: " + error);
  return model;
}

}  // namespace

RobotModel::RobotModel(RobotDescription description, const std::string& mjcf_path)
    : description_(std::move(description)), model_(LoadMjcf(mjcf_path)) {
  data_ = mj_makeData(model_);
  // The same model without geoms, for mj_kinematics only: nothing here reads
  // geom poses, and they are about a third of its cost (93 geoms on COMAN).
  kinematics_model_ = mj_copyModel(nullptr, model_);
  kinematics_model_->ngeom = 0;
  const int nv = model_->nv;
  for (const ActuatedJoint& joint : description_.joints) {
    const int id = mj_name2id(model_, mjOBJ_JOINT, joint.name.c_str());
    if (id < 0) {
      mj_deleteData(data_);
      mj_deleteModel(kinematics_model_);
      mj_deleteModel(model_);
      throw std::runtime_error(mjcf_path + ": joint '" + joint.name + "' of " +
                               description_.urdf_path +
                               " is not in the MJCF; regenerate it with wbc-urdf2mjcf");
    }
    joint_names_.push_back(joint.name);
    qpos_address_.push_back(model_->jnt_qposadr[id]);
    dof_address_.push_back(model_->jnt_dofadr[id]);
  }
  for (int s = 0; s < model_->nsite; ++s) {
    const char* name = mj_id2name(model_, mjOBJ_SITE, s);
    if (!name) continue;
    frames_.push_back({name, model_->site_bodyid[s], true, s});
  }
  for (int b = 1; b < model_->nbody; ++b) {
    const char* name = mj_id2name(model_, mjOBJ_BODY, b);
    if (!name) continue;
    bool taken = false;
    for (const Frame& f : frames_) taken = taken || f.name == name;
    if (!taken) frames_.push_back({name, b, false, b});
  }
  for (const Frame& f : frames_) frame_names_.push_back(f.name);

  q_ = Eigen::VectorXd::Zero(model_->nq);
  v_ = Eigen::VectorXd::Zero(nv);
  h_ = Eigen::VectorXd::Zero(nv);
  g_ = Eigen::VectorXd::Zero(nv);
  M_ = Eigen::MatrixXd::Zero(nv, nv);
  body_acc_.setZero(model_->nbody, 6);
  jac_p_.setZero(3, nv);
  jac_r_.setZero(3, nv);
  J_com_.setZero(3, nv);
  for (int i = 0; i < model_->nq; ++i) q_[i] = model_->qpos0[i];
  Update(q_, v_);
}

RobotModel::~RobotModel() {
  mj_deleteData(data_);
  mj_deleteModel(kinematics_model_);
  mj_deleteModel(model_);
}

int RobotModel::nq() const { return model_->nq; }
int RobotModel::nv() const { return model_->nv; }
int RobotModel::num_joints() const { return static_cast<int>(joint_names_.size()); }
double RobotModel::total_mass() const { return mj_getTotalmass(model_); }

int RobotModel::FrameIndex(const std::string& name) const {
  for (size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].name == name) return static_cast<int>(i);
  }
  throw std::invalid_argument("frame '" + name + "' not found; frames are: " +
                              Join(frame_names_));
}

void RobotModel::Update(const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  const int nv = model_->nv;
  q_ = q;
  v_ = v;
  for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = q[i];
  for (int i = 0; i < nv; ++i) data_->qvel[i] = v[i];
  mj_kinematics(kinematics_model_, data_);
  mj_comPos(model_, data_);
  mj_crb(model_, data_);
  mj_comVel(model_, data_);
  mj_passive(model_, data_);
  mj_rne(model_, data_, 0, data_->qfrc_bias);
  mj_fullM(model_, M_.data(), data_->qM);  // symmetric: storage order is moot
  for (int i = 0; i < nv; ++i) h_[i] = data_->qfrc_bias[i] - data_->qfrc_passive[i];
  body_acc_valid_ = false;
  J_com_valid_ = false;
  g_valid_ = false;
}

void RobotModel::UpdateFramePoses(const Eigen::Ref<const Eigen::VectorXd>& q) {
  for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = q[i];
  mj_kinematics(kinematics_model_, data_);
}

const Eigen::VectorXd& RobotModel::gravity() const {
  if (!g_valid_) {
    // g(q) = dV/dq = -m J_CoM^T gravity, from the whole-tree CoM Jacobian.
    ComputeCenterOfMassJacobian();
    const Eigen::Map<const Eigen::Vector3d> gravity(model_->opt.gravity);
    g_.noalias() = -total_mass() * (J_com_.transpose() * gravity);
    g_valid_ = true;
  }
  return g_;
}

void RobotModel::ComputeCenterOfMassJacobian() const {
  if (J_com_valid_) return;
  const double mass = model_->body_subtreemass[0];
  for (int i = 0; i < model_->nv; ++i) {
    const int b = model_->dof_bodyid[i];
    const mjtNum* cdof = data_->cdof + 6 * i;  // [angular; linear] at o
    const mjtNum* o = data_->subtree_com + 3 * model_->body_rootid[b];
    const mjtNum* c = data_->subtree_com + 3 * b;
    const Eigen::Vector3d w(cdof[0], cdof[1], cdof[2]);
    const Eigen::Vector3d v(cdof[3], cdof[4], cdof[5]);
    const Eigen::Vector3d r(c[0] - o[0], c[1] - o[1], c[2] - o[2]);
    J_com_.col(i) = (model_->body_subtreemass[b] / mass) * (v + w.cross(r));
  }
  J_com_valid_ = true;
}

Eigen::Vector3d RobotModel::FrameOffset(int frame) const {
  const Frame& f = frames_[frame];
  if (!f.is_site) return Eigen::Vector3d::Zero();
  return Eigen::Map<const Eigen::Vector3d>(model_->site_pos + 3 * f.id);
}

Eigen::Isometry3d RobotModel::FramePose(int frame) const {
  const Frame& f = frames_[frame];
  const mjtNum* p = f.is_site ? data_->site_xpos + 3 * f.id : data_->xpos + 3 * f.id;
  const mjtNum* R = f.is_site ? data_->site_xmat + 9 * f.id : data_->xmat + 9 * f.id;
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
  X_WF.translation() = Eigen::Map<const Eigen::Vector3d>(p);
  X_WF.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R);
  return X_WF;
}

void RobotModel::FrameJacobian(int frame, Eigen::Ref<Eigen::MatrixXd> J_WF) const {
  const Frame& f = frames_[frame];
  if (f.is_site) {
    mj_jacSite(model_, data_, jac_p_.data(), jac_r_.data(), f.id);
  } else {
    mj_jacBody(model_, data_, jac_p_.data(), jac_r_.data(), f.id);
  }
  J_WF.topRows<3>() = jac_p_;
  J_WF.bottomRows<3>() = jac_r_;
}

// Spatial accelerations of every body with qdd = 0, in MuJoCo's com-based
// coordinates ([angular; linear] at the subtree CoM of the body's root):
// a_b = a_parent + sum_{dofs of b} cdof_dot * v.
void RobotModel::ComputeBodyBiasAccelerations() const {
  if (body_acc_valid_) return;
  body_acc_.row(0).setZero();
  for (int b = 1; b < model_->nbody; ++b) {
    body_acc_.row(b) = body_acc_.row(model_->body_parentid[b]);
    const int adr = model_->body_dofadr[b];
    for (int j = 0; j < model_->body_dofnum[b]; ++j) {
      body_acc_.row(b) += Eigen::Map<const Eigen::Matrix<double, 1, 6>>(
                              data_->cdof_dot + 6 * (adr + j)) *
                          data_->qvel[adr + j];
    }
  }
  body_acc_valid_ = true;
}

namespace {

// Classical acceleration [linear; angular] of the point p_W fixed to body b.
Vector6d PointBiasAcceleration(const mjModel* m, const mjData* d,
                               const Eigen::Matrix<double, 1, 6>& acc_b, int b,
                               const mjtNum* p_W) {
  mjtNum acc[6], vel[6], acc_p[6];
  for (int i = 0; i < 6; ++i) acc[i] = acc_b[i];
  const mjtNum* origin = d->subtree_com + 3 * m->body_rootid[b];
  mju_transformSpatial(acc_p, acc, 0, p_W, origin, nullptr);
  mju_transformSpatial(vel, d->cvel + 6 * b, 0, p_W, origin, nullptr);
  // Spatial to classical: a_p = a_spatial + w x v_p.
  mjtNum wxv[3];
  mju_cross(wxv, vel, vel + 3);
  Vector6d out;
  out << acc_p[3] + wxv[0], acc_p[4] + wxv[1], acc_p[5] + wxv[2], acc_p[0], acc_p[1], acc_p[2];
  return out;
}

}  // namespace

Vector6d RobotModel::FrameBiasAcceleration(int frame) const {
  ComputeBodyBiasAccelerations();
  const Frame& f = frames_[frame];
  const mjtNum* p = f.is_site ? data_->site_xpos + 3 * f.id : data_->xpos + 3 * f.id;
  return PointBiasAcceleration(model_, data_, body_acc_.row(f.body), f.body, p);
}

Eigen::Vector3d RobotModel::CenterOfMass() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->subtree_com);
}

void RobotModel::CenterOfMassJacobian(Eigen::Ref<Eigen::MatrixXd> J_WCoM) const {
  ComputeCenterOfMassJacobian();
  J_WCoM = J_com_;
}

Eigen::Vector3d RobotModel::CenterOfMassBiasAcceleration() const {
  ComputeBodyBiasAccelerations();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int b = 1; b < model_->nbody; ++b) {
    const double m = model_->body_mass[b];
    if (m == 0.0) continue;
    sum += m * PointBiasAcceleration(model_, data_, body_acc_.row(b), b, data_->xipos + 3 * b)
                   .head<3>();
  }
  return sum / total_mass();
}

void RobotModel::Integrate(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& v, double dt_s,
                           Eigen::Ref<Eigen::VectorXd> q_out) const {
  q_out = q;
  mj_integratePos(model_, q_out.data(), v.data(), dt_s);
}

void RobotModel::Difference(const Eigen::Ref<const Eigen::VectorXd>& q1,
                            const Eigen::Ref<const Eigen::VectorXd>& q2, double dt_s,
                            Eigen::Ref<Eigen::VectorXd> v_out) const {
  mj_differentiatePos(model_, v_out.data(), dt_s, q1.data(), q2.data());
}

Eigen::VectorXd RobotModel::Keyframe(const std::string& name) const {
  const int key = mj_name2id(model_, mjOBJ_KEY, name.c_str());
  if (key < 0) throw std::invalid_argument("the MJCF has no keyframe '" + name + "'");
  return Eigen::Map<const Eigen::VectorXd>(model_->key_qpos + key * model_->nq, model_->nq);
}

}  // namespace wbc::model
