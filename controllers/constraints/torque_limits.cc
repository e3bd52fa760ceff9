#include "controllers/constraints/torque_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/join.h"

namespace wbc::controllers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A relaxed joint's rows come back once its static torque is inside the
// bounds by this fraction of their width (hysteresis).
constexpr double kRelaxationHysteresis = 0.02;
// A relaxed joint may apply its static torque plus this fraction of it and
// kRelaxedReserve of half its bounds' width: the servo keeps enough in hand
// to stop a sag and hold (with the fraction of the bound alone, a knee
// limited far below its holding torque lets the waist sink).
constexpr double kRelaxedReserve = 0.05;
constexpr double kRelaxedHoldReserve = 0.2;
// Time constant of the static torque's filter for the relaxation decision,
// s: a contact transient or the stance's rocking is not a posture that
// cannot be held.
constexpr double kStaticFilter_s = 0.02;
// The static wrenches' moments weigh as forces at this lever, m (a foot's
// half-width on COMAN): StaticTorque::Balance.
constexpr double kContactPatch_m = 0.05;

model::ServoModel ServoOrDefault(const model::ServoModel& servo, const model::RobotModel& robot) {
  if (servo.kp.size() > 0) return servo;
  model::ServoModel out = model::DefaultServoModel(robot);
  out.substeps = servo.substeps;
  return out;
}

void CheckUnit(const std::string& name, const char* key, double value) {
  if (!(value > 0.0 && value <= 1.0)) {
    throw std::invalid_argument("torque limits '" + name + "': " + key + " must be in (0, 1], got " +
                                std::to_string(value));
  }
}

}  // namespace

const char* ToString(TorquePrediction prediction) {
  return prediction == TorquePrediction::kServo ? "servo" : "dynamics";
}

const char* ToString(TorqueForm form) { return form == TorqueForm::kTighten ? "tighten" : "paper"; }

TorqueLimits::TorqueLimits(std::string name, Config config, const model::RobotModel& robot)
    : Constraint(std::move(name)),
      cfg_(std::move(config)),
      wrenches_(robot, cfg_.contacts, cfg_.alpha),
      statics_(robot, wrenches_.frames(), /*cop_follows_com=*/true),
      servo_(robot, ServoOrDefault(cfg_.servo, robot)),
      dynamics_(robot, cfg_.horizon_s, cfg_.velocity_alpha) {
  CheckUnit(name_, "sigma", cfg_.sigma);
  if (!(cfg_.static_gain >= 0.0 && cfg_.static_gain <= 1.0)) {
    throw std::invalid_argument("torque limits '" + name_ + "': static_gain must be in [0, 1], got " +
                                std::to_string(cfg_.static_gain));
  }
  if (!(cfg_.static_margin >= 0.0 && cfg_.static_margin < 1.0)) {
    throw std::invalid_argument("torque limits '" + name_ + "': static_margin must be in [0, 1), got " +
                                std::to_string(cfg_.static_margin));
  }
  if (!(cfg_.measured_tolerance_Nm > 0.0)) {
    throw std::invalid_argument("torque limits '" + name_ + "': measured_tolerance must be > 0 N m");
  }
  if (cfg_.form == TorqueForm::kPaper && cfg_.prediction != TorquePrediction::kDynamics) {
    throw std::invalid_argument("torque limits '" + name_ +
                                "': form paper (eq. 8 as printed) needs prediction dynamics");
  }
  const int n = robot.num_joints();
  const int nv = robot.nv();
  tau_min_.resize(n);
  tau_max_.resize(n);
  effort_.resize(n);
  for (int j = 0; j < n; ++j) {
    effort_[j] = robot.description().joints[j].limits.effort;
    tau_max_[j] = effort_[j];
    tau_min_[j] = -effort_[j];
    dof_.push_back(robot.dof_address(j));
  }
  for (const auto& [key, tau] : cfg_.limits) SetLimit(robot, key, tau);
  for (int j = 0; j < n; ++j) {
    if (!(tau_max_[j] > 0.0)) {
      throw std::invalid_argument("torque limits '" + name_ + "': joint '" +
                                  robot.joint_names()[j] +
                                  "' has no URDF effort limit; set one under `limits`");
    }
  }
  lo_t_ = Eigen::VectorXd::Zero(n);
  hi_t_ = Eigen::VectorXd::Zero(n);
  lo_ = Eigen::VectorXd::Zero(n);
  hi_ = Eigen::VectorXd::Zero(n);
  tau_s_ = Eigen::VectorXd::Zero(n);
  tau_s_f_ = Eigen::VectorXd::Zero(n);
  tau_scratch_ = Eigen::VectorXd::Zero(n);
  G_ = Eigen::MatrixXd::Zero(n, nv);
  static_rows_.assign(n, cfg_.static_gain > 0.0);
  relaxed_.assign(n, 0);
  w_static_.assign(wrenches_.size(), model::Vector6d::Zero());
  q_meas_ = Eigen::VectorXd::Zero(robot.nq());
  v_meas_ = Eigen::VectorXd::Zero(nv);
  tau_meas_ = Eigen::VectorXd::Zero(robot.num_joints());
  const int torque_rows = cfg_.prediction == TorquePrediction::kDynamics ? n : 0;
  const int static_rows = cfg_.static_gain > 0.0 ? n : 0;
  static_row0_ = torque_rows;
  C_ = Eigen::MatrixXd::Zero(torque_rows + static_rows, nv);
  l_ = Eigen::VectorXd::Zero(torque_rows + static_rows);
  u_ = Eigen::VectorXd::Zero(torque_rows + static_rows);
  lb_ = Eigen::VectorXd::Constant(nv, -kInf);
  ub_ = Eigen::VectorXd::Constant(nv, kInf);
}

void TorqueLimits::SetMeasuredWrench(int contact, const Eigen::Vector3d& force_S,
                                     const Eigen::Vector3d& torque_S) {
  wrenches_.SetMeasured(contact, force_S, torque_S);
}

void TorqueLimits::SetMeasuredWrench(const std::string& frame, const Eigen::Vector3d& force_S,
                                     const Eigen::Vector3d& torque_S) {
  const int c = wrenches_.Index(frame);
  if (c < 0) {
    throw std::invalid_argument("torque limits '" + name_ + "': '" + frame +
                                "' is not one of its contacts: " + model::Join(wrenches_.names()));
  }
  wrenches_.SetMeasured(c, force_S, torque_S);
}

void TorqueLimits::SetMeasuredJointState(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& v,
                                         const Eigen::Ref<const Eigen::VectorXd>& tau,
                                         double t_s) {
  q_meas_ = q;
  v_meas_ = v;
  tau_meas_ = tau;
  t_meas_s_ = t_s;
  has_measured_state_ = true;
}

void TorqueLimits::SetSentReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                                    const Eigen::Ref<const Eigen::VectorXd>& qd_ref) {
  servo_.SetSentReference(q_ref, qd_ref);
}

void TorqueLimits::ResetFilter() {
  wrenches_.Reset();
  dynamics_.Reset();
  servo_.Reset();
  std::fill(relaxed_.begin(), relaxed_.end(), 0);
  has_static_filter_ = false;
}

void TorqueLimits::SetLimit(const model::RobotModel& robot, const std::string& joint_or_group,
                            double tau) {
  if (!(tau > 0.0)) {
    throw std::invalid_argument("torque limit of '" + joint_or_group +
                                "' must be > 0 N m, got " + std::to_string(tau));
  }
  const auto& description = robot.description();
  for (int j = 0; j < robot.num_joints(); ++j) {
    if (robot.joint_names()[j] == joint_or_group) {
      tau_min_[j] = -tau;
      tau_max_[j] = tau;
      return;
    }
  }
  const auto group = description.groups.find(joint_or_group);
  if (group == description.groups.end()) {
    std::vector<std::string> groups;
    for (const auto& g : description.groups) groups.push_back(g.first);
    throw std::invalid_argument("'" + joint_or_group +
                                "' is neither a joint nor an SRDF group; joints are: " +
                                model::Join(robot.joint_names()) + "; groups are: " + model::Join(groups));
  }
  for (const auto& joint : group->second) {
    const int j = description.JointIndex(joint);
    tau_min_[j] = -tau;
    tau_max_[j] = tau;
  }
}

void TorqueLimits::ReadMeasurements(const Measurements& m) {
  if (resolved_for_ != &m) {
    wrench_slot_.assign(wrenches_.size(), -1);
    for (int c = 0; c < wrenches_.size(); ++c) {
      const auto it = std::find(m.wrench_frames.begin(), m.wrench_frames.end(), wrenches_.names()[c]);
      if (it == m.wrench_frames.end()) {
        throw std::invalid_argument("torque limits '" + name_ + "': contact '" + wrenches_.names()[c] +
                                    "' is not among the measured frames: " + model::Join(m.wrench_frames));
      }
      wrench_slot_[c] = static_cast<int>(it - m.wrench_frames.begin());
    }
    resolved_for_ = &m;
  }
  for (int c = 0; c < wrenches_.size(); ++c) {
    const int slot = wrench_slot_[c];
    if (!m.wrench_measured[slot]) continue;
    wrenches_.SetMeasured(c, m.wrenches[slot].head<3>(), m.wrenches[slot].tail<3>());
  }
  if (m.has_sent_reference) servo_.SetSentReference(m.q_ref, m.qd_ref);
}

void TorqueLimits::Update(const model::RobotModel& robot, const ControlContext& context) {
  if (context.measured != nullptr) ReadMeasurements(*context.measured);
  dt_s_ = context.dt_s;
  level_ = context.level;
  wrenches_.Update(robot);
  const double s = cfg_.sigma;
  lo_t_ = 0.5 * (tau_min_ + tau_max_) - 0.5 * s * (tau_max_ - tau_min_);
  hi_t_ = 0.5 * (tau_min_ + tau_max_) + 0.5 * s * (tau_max_ - tau_min_);
  // The posture's own static wrenches, from the model alone (the measured
  // ones carry the stance's rocking and the motion's accelerations; static
  // rows driven by them feed those back into the command).
  for (auto& w : w_static_) w.setZero();
  statics_.Balance(robot, kContactPatch_m, w_static_);
  statics_.Compute(robot, w_static_, static_rows_, tau_s_, G_);
  UpdateRelaxation();
  if (cfg_.prediction == TorquePrediction::kServo) {
    const Measurements* m = context.measured;
    if (m != nullptr && m->has_joint_state) {
      servo_.Update(robot, context, {m->q, m->v, m->tau, m->t_s});
    } else if (has_measured_state_) {
      servo_.Update(robot, context, {q_meas_, v_meas_, tau_meas_, t_meas_s_});
    } else {
      // No measurement: each Update stands alone (no history, no torque).
      servo_.Reset();
      servo_.Update(robot, context, {robot.q(), robot.v(), Eigen::VectorXd(), 0.0});
    }
  } else {
    dynamics_.Update(robot, context, wrenches_.generalized_force());
  }
  FillRows(robot, context);
}

void TorqueLimits::UpdateRelaxation() {
  if (!has_static_filter_) {
    tau_s_f_ = tau_s_;
    has_static_filter_ = true;
  } else {
    tau_s_f_ += dt_s_ / (kStaticFilter_s + dt_s_) * (tau_s_ - tau_s_f_);
  }
  for (int j = 0; j < static_cast<int>(relaxed_.size()); ++j) {
    const double margin = kRelaxationHysteresis * (hi_t_[j] - lo_t_[j]);
    if (tau_s_f_[j] > hi_t_[j] || tau_s_f_[j] < lo_t_[j]) {
      relaxed_[j] = 1;
    } else if (tau_s_f_[j] < hi_t_[j] - margin && tau_s_f_[j] > lo_t_[j] + margin) {
      relaxed_[j] = 0;
    }
  }
}

void TorqueLimits::FillRows(const model::RobotModel& robot, const ControlContext& context) {
  const int n = static_cast<int>(dof_.size());
  const bool paper = cfg_.form == TorqueForm::kPaper && context.level == ControlLevel::kVelocity;
  for (int j = 0; j < n; ++j) {
    if (relaxed_[j]) {
      const double reserve = kRelaxedHoldReserve * std::abs(tau_s_f_[j]) +
                             kRelaxedReserve * 0.5 * (hi_t_[j] - lo_t_[j]);
      lo_[j] = std::max(-effort_[j], std::min(lo_t_[j], tau_s_f_[j] - reserve));
      hi_[j] = std::min(effort_[j], std::max(hi_t_[j], tau_s_f_[j] + reserve));
    } else if (paper) {
      const double shift =
          (1.0 - cfg_.sigma) * (dynamics_.D_actuated()[j] + dynamics_.Mqd_actuated()[j] / dynamics_.dt_s());
      lo_[j] = cfg_.sigma * tau_min_[j] - shift;
      hi_[j] = cfg_.sigma * tau_max_[j] - shift;
    } else {
      lo_[j] = lo_t_[j];
      hi_[j] = hi_t_[j];
    }
  }
  if (cfg_.prediction == TorquePrediction::kServo) {
    // tau_j = slope_j x_j + offset_j in [lo_j, hi_j] as bounds on x_j.
    for (int j = 0; j < n; ++j) {
      const double slope = servo_.slope()[j];
      const int i = dof_[j];
      if (!(slope > 0.0)) {
        lb_[i] = -kInf;
        ub_[i] = kInf;
      } else {
        lb_[i] = (lo_[j] - servo_.offset()[j]) / slope;
        ub_[i] = (hi_[j] - servo_.offset()[j]) / slope;
      }
    }
  } else {
    C_.topRows(n) = dynamics_.slope();
    for (int j = 0; j < n; ++j) {
      l_[j] = lo_[j] - dynamics_.offset()[j];
      u_[j] = hi_[j] - dynamics_.offset()[j];
    }
  }
  if (cfg_.static_gain <= 0.0) return;
  // The posture one tick on: q (+) dT x (velocity level), q (+) dT (v + dT x)
  // (acceleration level, semi-implicit Euler), so dT G x, resp. dT^2 G x + dT G v.
  // The rows are that divided by dT (N m/s, resp. N m/s per 1/s): rows of dT G
  // (1e-3 of G) would let a solver's relative tolerance admit x off by 1e-6.
  const bool acceleration = context.level == ControlLevel::kAcceleration;
  const double scale = acceleration ? dt_s_ : 1.0;
  const double g = cfg_.static_gain / dt_s_;
  const double keep = 1.0 - cfg_.static_margin;
  for (int j = 0; j < n; ++j) {
    const int r = static_row0_ + j;
    const double centre = 0.5 * (lo_t_[j] + hi_t_[j]);
    const double lo_s = centre - keep * (centre - lo_t_[j]);
    const double hi_s = centre + keep * (hi_t_[j] - centre);
    const double drift = acceleration ? G_.row(j).dot(robot.v()) : 0.0;
    C_.row(r) = scale * G_.row(j);
    l_[r] = g * (lo_s - tau_s_[j]) - drift;
    u_[r] = g * (hi_s - tau_s_[j]) - drift;
    // Outside: the posture may not get worse on that side.
    if (tau_s_[j] > hi_s) u_[r] = -drift;
    if (tau_s_[j] < lo_s) l_[r] = -drift;
  }
}

void TorqueLimits::PredictedTorques(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> tau) const {
  if (cfg_.prediction == TorquePrediction::kServo) {
    servo_.Predict(x, tau);
  } else {
    dynamics_.Predict(x, tau);
  }
}

void TorqueLimits::RowStates(const Eigen::Ref<const Eigen::VectorXd>& x, double tol_Nm,
                             std::vector<TorqueRowState>& states) const {
  const int n = static_cast<int>(dof_.size());
  states.resize(n);
  PredictedTorques(x, tau_scratch_);
  for (int j = 0; j < n; ++j) {
    if (relaxed_[j]) {
      states[j] = TorqueRowState::kRelaxed;
      continue;
    }
    if (tau_scratch_[j] >= hi_[j] - tol_Nm) {
      states[j] = TorqueRowState::kUpper;
    } else if (tau_scratch_[j] <= lo_[j] + tol_Nm) {
      states[j] = TorqueRowState::kLower;
    } else {
      states[j] = TorqueRowState::kFree;
      if (cfg_.static_gain > 0.0) {
        const int r = static_row0_ + j;
        const double y = C_.row(r).dot(x);
        if (y <= l_[r] + tol_Nm || y >= u_[r] - tol_Nm) states[j] = TorqueRowState::kStatic;
      }
    }
  }
}

}  // namespace wbc::controllers
