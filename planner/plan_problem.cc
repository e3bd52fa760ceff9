#include "planner/plan_problem.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <mujoco/mujoco.h>

namespace wbc::planner {
namespace {

constexpr double kInfinity = 1e20;  // Ipopt's "no bound"
// The points 0.1 m along a contact frame's x and y axes pin its orientation.
constexpr double kPinLength = 0.1;
// StaticTorque::Balance's moment length (a foot's size), m.
constexpr double kMomentLength = 0.1;

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// The right Jacobian of SO(3) at omega (see the header).
Eigen::Matrix3d RightJacobian(const Eigen::Vector3d& omega) {
  const double t = omega.norm();
  const Eigen::Matrix3d W = Skew(omega);
  double a, b;  // (1 - cos t) / t^2, (t - sin t) / t^3
  if (t < 1e-4) {
    a = 0.5 - t * t / 24.0;
    b = 1.0 / 6.0 - t * t / 120.0;
  } else {
    a = (1.0 - std::cos(t)) / (t * t);
    b = (t - std::sin(t)) / (t * t * t);
  }
  return Eigen::Matrix3d::Identity() - a * W + b * W * W;
}

// The Jacobian (3 x nv) of the point p (world) fixed to a frame with origin
// o and Jacobian J (6 x nv).
Eigen::MatrixXd PointJacobian(const Eigen::MatrixXd& J, const Eigen::Vector3d& p, const Eigen::Vector3d& o) {
  return J.topRows<3>() - Skew(p - o) * J.bottomRows<3>();
}

}  // namespace

PlanProblem::PlanProblem(model::RobotModel* robot, PlanConfig plan)
    : robot_(robot), plan_(std::move(plan)), nv_(robot->nv()) {
  const mjModel* m = robot->mj_model();
  if (m->njnt == 0 || m->jnt_type[0] != mjJNT_FREE || m->jnt_dofadr[0] != 0)
    throw std::invalid_argument("the planner needs a floating base (a free joint first)");
  q_start_ = robot->Keyframe(plan_.start);
  q_centre_ = q_start_;
  robot->Update(q_start_, Eigen::VectorXd::Zero(nv_));
  for (const std::string& f : plan_.contacts.frames) {
    contact_frames_.push_back(robot->FrameIndex(f));
    contact_start_.push_back(robot->FramePose(contact_frames_.back()));
  }
  for (const auto& level : plan_.levels) {
    for (const PlanTask& t : level) {
      tasks_.push_back(&t);
      task_frame_.push_back(t.frame.empty() ? -1 : robot->FrameIndex(t.frame));
      std::vector<int> joints;
      for (const std::string& name : t.joints)
        joints.push_back(robot->description().JointIndex(name));
      task_joints_.push_back(std::move(joints));
      Eigen::Vector3d target = Eigen::Vector3d::Zero();
      if (t.type == PlanTask::Type::kPosition)
        target = t.has_target ? t.target : robot->FramePose(task_frame_.back()).translation() + t.offset;
      position_target_.push_back(target);
      orientation_target_.push_back(task_frame_.back() >= 0
                                        ? Eigen::Matrix3d(robot->FramePose(task_frame_.back()).linear())
                                        : Eigen::Matrix3d::Identity());
    }
  }
  const int nj = robot->num_joints();
  limit_.assign(nj, 0.0);
  torque_row_.assign(nj, -1);
  for (int j = 0; j < nj; ++j) {
    auto l = plan_.torque_limit.find(robot->joint_names()[j]);
    if (l != plan_.torque_limit.end()) {
      limit_[j] = l->second;
      limited_.push_back(j);
    }
  }
  static_torque_ = std::make_unique<model::StaticTorque>(*robot, contact_frames_);

  // The rows and their bounds.
  const char* axes[] = {"x", "y", "z"};
  first_pose_row_ = 0;
  for (const std::string& f : plan_.contacts.frames) {
    for (const char* a : axes) AddRow("pose " + f + " origin " + a, 0.0, 0.0);
    AddRow("pose " + f + " x-axis point y", 0.0, 0.0);
    AddRow("pose " + f + " x-axis point z", 0.0, 0.0);
    AddRow("pose " + f + " y-axis point z", 0.0, 0.0);
  }
  first_balance_row_ = num_hard_rows();
  for (const char* a : axes) AddRow(std::string("balance force ") + a, 0.0, 0.0);
  for (const char* a : axes) AddRow(std::string("balance moment ") + a, 0.0, 0.0);
  first_distribution_row_ = num_hard_rows();
  if (plan_.contacts.minimum_norm) {
    distribution_ = MinimumNormRows();
    for (int i = 0; i < distribution_.rows(); ++i)
      AddRow("distribution internal wrench " + std::to_string(i + 1), 0.0, 0.0);
  }
  first_cone_row_ = num_hard_rows();
  for (const std::string& f : plan_.contacts.frames) {
    for (const char* face : {"friction +x", "friction -x", "friction +y", "friction -y", "cop x max",
                             "cop x min", "cop y max", "cop y min"})
      AddRow("cone " + f + " " + face, -kInfinity, 0.0);
  }
  first_torque_row_ = num_hard_rows();
  for (int j : limited_) {
    torque_row_[j] = num_hard_rows();
    AddRow("torque " + robot->joint_names()[j], -torque_bound(j), torque_bound(j));
  }
  first_distance_row_ = num_hard_rows();
  if (plan_.self_collision) collision_ = std::make_unique<model::SelfCollisionGeometry>(*robot);
  SelectPairs(q_start_, kPairSelectionDistance, {});
  tau_.resize(nj);
  G_.setZero(nj, nv_);
  w_W_.assign(num_contacts(), model::Vector6d::Zero());
  J_contact_.assign(num_contacts(), Eigen::MatrixXd::Zero(6, nv_));
  J_com_.setZero(3, nv_);
  J_task_.assign(tasks_.size(), Eigen::MatrixXd::Zero(6, nv_));
}

Eigen::MatrixXd PlanProblem::MinimumNormRows() const {
  // The balance map at the contacts' start poses, moments about the world
  // origin: A w = [sum f_c; sum p_c x f_c + n_c]. Its null space (the
  // internal wrenches) does not depend on the point the moments are taken
  // about, nor on the CoM: sum f_c = 0 there.
  const int k = num_contacts();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6 * k);
  for (int c = 0; c < k; ++c) {
    A.block<3, 3>(0, 6 * c).setIdentity();
    A.block<3, 3>(3, 6 * c) = Skew(contact_start_[c].translation());
    A.block<3, 3>(3, 6 * c + 3).setIdentity();
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  const Eigen::MatrixXd N = svd.matrixV().rightCols(6 * k - svd.rank());
  // w is the least W-norm wrench of its resultant when it is W-orthogonal
  // to every internal wrench: N^T W w = 0, W = diag(1, 1/L^2) per contact.
  Eigen::VectorXd W(6 * k);
  for (int c = 0; c < k; ++c) W.segment<6>(6 * c) << 1, 1, 1, Eigen::Vector3d::Constant(1.0 / (kMomentLength * kMomentLength));
  return N.transpose() * W.asDiagonal();
}

std::vector<int> PlanProblem::SelectPairs(const Eigen::VectorXd& q, double within,
                                          const std::vector<int>& also) {
  hard_lo_.conservativeResize(first_distance_row_);
  hard_hi_.conservativeResize(first_distance_row_);
  hard_names_.resize(first_distance_row_);
  pairs_.clear();
  if (collision_) {
    robot_->Update(q, Eigen::VectorXd::Zero(nv_));
    collision_->Update(*robot_, within);
    for (int k = 0; k < collision_->num_pairs(); ++k) {
      const auto& d = collision_->distances()[k];
      const bool near = d.computed && d.distance_m < within;
      if (!near && std::find(also.begin(), also.end(), k) == also.end()) continue;
      pairs_.push_back(k);
      AddRow("distance " + collision_->PairName(k), plan_.self_collision_margin, kInfinity);
    }
  }
  hard_.resize(num_hard_rows());
  hard_J_.setZero(num_hard_rows(), num_variables());
  return pairs_;
}

std::vector<int> PlanProblem::PenetratingPairs(const Eigen::VectorXd& q, double tolerance) {
  std::vector<int> closer;
  if (!collision_) return closer;
  robot_->Update(q, Eigen::VectorXd::Zero(nv_));
  collision_->Update(*robot_, plan_.self_collision_margin);
  for (int k : collision_->computed_pairs())
    if (collision_->distances()[k].distance_m < plan_.self_collision_margin - tolerance) closer.push_back(k);
  return closer;
}

void PlanProblem::AddRow(const std::string& name, double lo, double hi) {
  hard_names_.push_back(name);
  hard_lo_.conservativeResize(hard_lo_.size() + 1);
  hard_hi_.conservativeResize(hard_hi_.size() + 1);
  hard_lo_(hard_lo_.size() - 1) = lo;
  hard_hi_(hard_hi_.size() - 1) = hi;
}

bool PlanProblem::SetPositionTarget(const std::string& task, const Eigen::Vector3d& target) {
  for (size_t t = 0; t < tasks_.size(); ++t) {
    if (tasks_[t]->name != task || tasks_[t]->type != PlanTask::Type::kPosition) continue;
    position_target_[t] = target;
    return true;
  }
  return false;
}

Eigen::Vector3d PlanProblem::PositionTarget(const std::string& task) const {
  for (size_t t = 0; t < tasks_.size(); ++t)
    if (tasks_[t]->name == task && tasks_[t]->type == PlanTask::Type::kPosition) return position_target_[t];
  throw std::invalid_argument("PositionTarget: the plan has no Position task '" + task + "'");
}

double PlanProblem::torque_bound(int joint) const { return plan_.sigma * limit_[joint]; }

void PlanProblem::SetTorqueLimit(int joint, double limit) {
  if (torque_row_[joint] < 0)
    throw std::invalid_argument("joint '" + robot_->joint_names()[joint] + "' has no torque limit in the plan");
  limit_[joint] = limit;
  plan_.torque_limit[robot_->joint_names()[joint]] = limit;
  hard_lo_(torque_row_[joint]) = -torque_bound(joint);
  hard_hi_(torque_row_[joint]) = torque_bound(joint);
}

Eigen::VectorXd PlanProblem::Configuration(const Eigen::VectorXd& x) const {
  Eigen::VectorXd q(q_centre_.size());
  robot_->Integrate(q_centre_, x.head(nv_), 1.0, q);
  return q;
}

Eigen::VectorXd PlanProblem::Variables(const Eigen::VectorXd& q, const Eigen::VectorXd& w) const {
  Eigen::VectorXd x(num_variables());
  Eigen::VectorXd dv(nv_);
  robot_->Difference(q_centre_, q, 1.0, dv);
  x << dv, w;
  return x;
}

Eigen::VectorXd PlanProblem::BalancedWrenches(const Eigen::VectorXd& q) {
  robot_->Update(q, Eigen::VectorXd::Zero(nv_));
  std::vector<model::Vector6d> w(num_contacts(), model::Vector6d::Zero());
  static_torque_->Balance(*robot_, kMomentLength, w);
  Eigen::VectorXd out(6 * num_contacts());
  for (int c = 0; c < num_contacts(); ++c) out.segment<6>(6 * c) = w[c];
  return out;
}

void PlanProblem::VariableBounds(Eigen::VectorXd* lo, Eigen::VectorXd* hi) const {
  const int n = num_variables();
  lo->setConstant(n, -kInfinity);
  hi->setConstant(n, kInfinity);
  const auto& joints = robot_->description().joints;
  for (int j = 0; j < robot_->num_joints(); ++j) {
    const int v = robot_->dof_address(j);
    const double qc = q_centre_(robot_->qpos_address(j));
    (*lo)(v) = joints[j].limits.lower - qc;
    (*hi)(v) = joints[j].limits.upper - qc;
  }
  for (int c = 0; c < num_contacts(); ++c) (*lo)(nv_ + 6 * c + 2) = plan_.contacts.min_normal_force;
}

void PlanProblem::ChartJacobian(const Eigen::VectorXd& dv) { chart_rotation_ = RightJacobian(dv.segment<3>(3)); }

void PlanProblem::ApplyChart(Eigen::Ref<Eigen::MatrixXd> M) const {
  M.middleCols<3>(3) = (M.middleCols<3>(3) * chart_rotation_).eval();
}

void PlanProblem::Evaluate(const Eigen::VectorXd& x) {
  const Eigen::VectorXd dv = x.head(nv_);
  q_ = Configuration(x);
  robot_->Update(q_, Eigen::VectorXd::Zero(nv_));
  ChartJacobian(dv);
  hard_J_.setZero();
  const int k = num_contacts();
  for (int c = 0; c < k; ++c) {
    w_W_[c] = x.segment<6>(nv_ + 6 * c);
    robot_->FrameJacobian(contact_frames_[c], J_contact_[c]);
    ApplyChart(J_contact_[c]);
  }
  for (size_t t = 0; t < tasks_.size(); ++t) {
    if (task_frame_[t] < 0) continue;
    robot_->FrameJacobian(task_frame_[t], J_task_[t]);
    ApplyChart(J_task_[t]);
  }

  // Pose rows.
  for (int c = 0; c < k; ++c) {
    const int r = first_pose_row_ + 6 * c;
    const Eigen::Isometry3d X = robot_->FramePose(contact_frames_[c]);
    const Eigen::Isometry3d& X0 = contact_start_[c];
    const Eigen::Vector3d p = X.translation();
    const Eigen::Vector3d a = p + kPinLength * X.linear().col(0), a0 = X0.translation() + kPinLength * X0.linear().col(0);
    const Eigen::Vector3d b = p + kPinLength * X.linear().col(1), b0 = X0.translation() + kPinLength * X0.linear().col(1);
    hard_.segment<3>(r) = p - X0.translation();
    hard_(r + 3) = a.y() - a0.y();
    hard_(r + 4) = a.z() - a0.z();
    hard_(r + 5) = b.z() - b0.z();
    hard_J_.block(r, 0, 3, nv_) = J_contact_[c].topRows<3>();
    const Eigen::MatrixXd Ja = PointJacobian(J_contact_[c], a, p);
    const Eigen::MatrixXd Jb = PointJacobian(J_contact_[c], b, p);
    hard_J_.block(r + 3, 0, 2, nv_) = Ja.bottomRows<2>();
    hard_J_.block(r + 5, 0, 1, nv_) = Jb.row(2);
  }

  // Balance rows: the base rows of g(q) = sum_c J_c^T w_c, as the
  // whole robot's forces and moments about its CoM.
  const mjModel* m = robot_->mj_model();
  const Eigen::Vector3d gravity(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  com_ = robot_->CenterOfMass();
  robot_->CenterOfMassJacobian(J_com_);
  ApplyChart(J_com_);
  const int rb = first_balance_row_;
  Eigen::Vector3d force = robot_->total_mass() * gravity, moment = Eigen::Vector3d::Zero();
  Eigen::MatrixXd dmoment_dv = Eigen::MatrixXd::Zero(3, nv_);
  for (int c = 0; c < k; ++c) {
    const Eigen::Vector3d f = w_W_[c].head<3>(), n = w_W_[c].tail<3>();
    const Eigen::Vector3d p = robot_->FramePose(contact_frames_[c]).translation();
    force += f;
    moment += (p - com_).cross(f) + n;
    dmoment_dv += -Skew(f) * (J_contact_[c].topRows<3>() - J_com_);
    const int col = nv_ + 6 * c;
    hard_J_.block<3, 3>(rb, col).setIdentity();
    hard_J_.block<3, 3>(rb + 3, col) = Skew(p - com_);
    hard_J_.block<3, 3>(rb + 3, col + 3).setIdentity();
  }
  hard_.segment<3>(rb) = force;
  hard_.segment<3>(rb + 3) = moment;
  hard_J_.block(rb + 3, 0, 3, nv_) = dmoment_dv;

  // Distribution rows: linear in the wrenches, constant.
  if (distribution_.rows() > 0) {
    const Eigen::VectorXd w = x.tail(6 * k);
    hard_.segment(first_distribution_row_, distribution_.rows()) = distribution_ * w;
    hard_J_.block(first_distribution_row_, nv_, distribution_.rows(), 6 * k) = distribution_;
  }

  // Cone rows, in each contact's start axes.
  const double mu = plan_.contacts.friction;
  for (int c = 0; c < k; ++c) {
    const Eigen::Matrix3d& R0 = contact_start_[c].linear();
    const Eigen::Vector3d ex = R0.col(0), ey = R0.col(1), ez = R0.col(2);
    const ContactSet& s = plan_.contacts;
    // Each row: a . f + b . n.
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    const std::pair<Eigen::Vector3d, Eigen::Vector3d> rows[8] = {
        {ex - mu * ez, zero},         {-ex - mu * ez, zero},
        {ey - mu * ez, zero},         {-ey - mu * ez, zero},
        {-s.cop_x_max * ez, -ey},     {s.cop_x_min * ez, ey},
        {-s.cop_y_max * ez, ex},      {s.cop_y_min * ez, -ex}};
    for (int i = 0; i < 8; ++i) {
      const int r = first_cone_row_ + 8 * c + i;
      hard_(r) = rows[i].first.dot(w_W_[c].head<3>()) + rows[i].second.dot(w_W_[c].tail<3>());
      hard_J_.block<1, 3>(r, nv_ + 6 * c) = rows[i].first.transpose();
      hard_J_.block<1, 3>(r, nv_ + 6 * c + 3) = rows[i].second.transpose();
    }
  }

  // Torque rows.
  std::vector<bool> rows(robot_->num_joints(), false);
  for (int j : limited_) rows[j] = true;
  static_torque_->Compute(*robot_, w_W_, rows, tau_, G_);
  ApplyChart(G_);
  for (int j : limited_) {
    const int r = torque_row_[j];
    hard_(r) = tau_(j);
    hard_J_.block(r, 0, 1, nv_) = G_.row(j);
    const int dof = robot_->dof_address(j);
    for (int c = 0; c < k; ++c) hard_J_.block<1, 6>(r, nv_ + 6 * c) = -J_contact_[c].col(dof).transpose();
  }

  // Distance rows.
  if (collision_) {
    collision_->Update(*robot_, kFarDistance);
    Eigen::RowVectorXd row(nv_);
    for (size_t i = 0; i < pairs_.size(); ++i) {
      const int r = first_distance_row_ + static_cast<int>(i);
      const auto& d = collision_->distances()[pairs_[i]];
      if (!d.computed || d.distance_m >= kFarDistance) {
        hard_(r) = kFarDistance;
        continue;
      }
      hard_(r) = d.distance_m;
      collision_->DistanceJacobian(*robot_, pairs_[i], row);
      row.segment<3>(3) = (row.segment<3>(3) * chart_rotation_).eval();
      hard_J_.block(r, 0, 1, nv_) = row;
    }
  }
}

int PlanProblem::TaskRowCount(const PlanTask& task) const {
  switch (task.type) {
    case PlanTask::Type::kPosition: return static_cast<int>(task.indices.size());
    case PlanTask::Type::kOrientation: return 3;
    case PlanTask::Type::kLowest: return 1;
    case PlanTask::Type::kPosture: return static_cast<int>(task.joints.size());
  }
  return 0;
}

void PlanProblem::TaskRows(const PlanTask& task, Eigen::VectorXd* r, Eigen::MatrixXd* J) const {
  const int t = static_cast<int>(std::find(tasks_.begin(), tasks_.end(), &task) - tasks_.begin());
  if (t >= static_cast<int>(tasks_.size())) throw std::invalid_argument("TaskRows: not this plan's task");
  const int rows = TaskRowCount(task);
  r->resize(rows);
  J->setZero(rows, num_variables());
  switch (task.type) {
    case PlanTask::Type::kPosition: {
      const Eigen::Vector3d e = robot_->FramePose(task_frame_[t]).translation() - position_target_[t];
      for (int i = 0; i < rows; ++i) {
        (*r)(i) = e(task.indices[i]);
        J->block(i, 0, 1, nv_) = J_task_[t].row(task.indices[i]);
      }
      return;
    }
    case PlanTask::Type::kOrientation: {
      // (R e_x).(R0 e_y), (R e_x).(R0 e_z), (R e_y).(R0 e_z): zero at R = R0,
      // with independent gradients there.
      const Eigen::Matrix3d R = robot_->FramePose(task_frame_[t]).linear();
      const Eigen::Matrix3d& R0 = orientation_target_[t];
      const Eigen::MatrixXd J_ang = J_task_[t].bottomRows<3>();
      const int axis[3][2] = {{0, 1}, {0, 2}, {1, 2}};
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d u = R.col(axis[i][0]), b = R0.col(axis[i][1]);
        (*r)(i) = u.dot(b);
        J->block(i, 0, 1, nv_) = b.transpose() * (-Skew(u) * J_ang);
      }
      return;
    }
    case PlanTask::Type::kLowest: {
      (*r)(0) = robot_->FramePose(task_frame_[t]).translation().z();
      J->block(0, 0, 1, nv_) = J_task_[t].row(2);
      return;
    }
    case PlanTask::Type::kPosture: {
      for (int i = 0; i < rows; ++i) {
        const int j = task_joints_[t][i];
        (*r)(i) = q_(robot_->qpos_address(j)) - q_start_(robot_->qpos_address(j));
        (*J)(i, robot_->dof_address(j)) = 1.0;
      }
      return;
    }
  }
}

double PlanProblem::TaskValue(const PlanTask& task, Eigen::VectorXd* gradient) const {
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  TaskRows(task, &r, &J);
  if (task.type == PlanTask::Type::kLowest) {
    if (gradient != nullptr) *gradient = task.weight * J.row(0).transpose();
    return task.weight * r(0);
  }
  if (gradient != nullptr) *gradient = task.weight * J.transpose() * r;
  return 0.5 * task.weight * r.squaredNorm();
}

double PlanProblem::Objective(int level, Eigen::VectorXd* gradient) const {
  if (gradient != nullptr) gradient->setZero(num_variables());
  Eigen::VectorXd g;
  double value = 0.0;
  for (const PlanTask& task : plan_.levels[level]) {
    value += TaskValue(task, gradient != nullptr ? &g : nullptr);
    if (gradient != nullptr) *gradient += g;
  }
  return value;
}

}  // namespace wbc::planner
