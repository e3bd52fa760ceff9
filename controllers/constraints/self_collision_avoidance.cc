#include "controllers/constraints/self_collision_avoidance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wbc::controllers {
namespace {

model::SelfCollisionGeometry MakeGeometry(const std::string& name,
                                          const SelfCollisionAvoidance::Config& c,
                                          const model::RobotModel& robot) {
  const std::string what = "self-collision avoidance '" + name + "': ";
  if (!(c.safety_distance_m >= 0.0) || !std::isfinite(c.safety_distance_m)) {
    throw std::invalid_argument(what + "d_safe must be a distance >= 0 m");
  }
  if (!(c.detection_distance_m > c.safety_distance_m) || !std::isfinite(c.detection_distance_m)) {
    throw std::invalid_argument(what + "d_detect must be a distance > d_safe");
  }
  if (!(c.gain > 0.0 && c.gain <= 1.0)) {
    throw std::invalid_argument(what + "gain must be in (0, 1]");
  }
  if (!(c.recovery_velocity >= 0.0) || !std::isfinite(c.recovery_velocity)) {
    throw std::invalid_argument(what + "recovery_velocity must be >= 0 m/s");
  }
  if (c.max_pairs < 1) throw std::invalid_argument(what + "max_pairs must be >= 1");
  try {
    return model::SelfCollisionGeometry(robot, {c.pairs, c.exclude});
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + e.what());
  }
}

}  // namespace

SelfCollisionAvoidance::SelfCollisionAvoidance(std::string name, Config config,
                                               const model::RobotModel& robot)
    : Constraint(std::move(name)),
      cfg_(std::move(config)),
      geometry_(MakeGeometry(name_, cfg_, robot)) {
  const int m = cfg_.max_pairs;
  const double inf = std::numeric_limits<double>::infinity();
  C_ = Eigen::MatrixXd::Zero(m, robot.nv());
  l_ = Eigen::VectorXd::Constant(m, -inf);
  u_ = Eigen::VectorXd::Constant(m, inf);
  lb_ = Eigen::VectorXd::Constant(robot.nv(), -inf);
  ub_ = Eigen::VectorXd::Constant(robot.nv(), inf);
  row_pair_.assign(m, -1);
  pair_row_.assign(geometry_.num_pairs(), -1);
  selected_.assign(geometry_.num_pairs(), 0);
  close_.reserve(geometry_.num_pairs());
}

void SelfCollisionAvoidance::Update(const model::RobotModel& robot, const ControlContext& context) {
  const double inf = std::numeric_limits<double>::infinity();
  geometry_.Update(robot, cfg_.detection_distance_m);
  const auto& distances = geometry_.distances();

  // The close pairs; the max_pairs closest of them if there are more.
  close_.clear();
  for (int k : geometry_.computed_pairs()) {
    if (distances[k].distance_m < cfg_.detection_distance_m) close_.push_back(k);
  }
  num_close_ = static_cast<int>(close_.size());
  num_dropped_ = std::max(0, num_close_ - cfg_.max_pairs);
  if (num_dropped_ > 0) {
    std::nth_element(close_.begin(), close_.begin() + cfg_.max_pairs, close_.end(),
                     [&](int i, int j) { return distances[i].distance_m < distances[j].distance_m; });
    close_.resize(cfg_.max_pairs);  // shrinking keeps the capacity
  }

  // Rows: a pair keeps its row; freed rows go to the new pairs.
  for (int k : close_) selected_[k] = 1;
  for (int& k : row_pair_) {
    if (k >= 0 && !selected_[k]) {
      pair_row_[k] = -1;
      k = -1;
    }
  }
  int free_row = 0;
  for (int k : close_) {
    if (pair_row_[k] >= 0) continue;
    while (row_pair_[free_row] >= 0) ++free_row;  // exists: at most max_pairs pairs
    row_pair_[free_row] = k;
    pair_row_[k] = free_row;
  }
  for (int k : close_) selected_[k] = 0;

  const bool acceleration = context.level == ControlLevel::kAcceleration;
  const double dt = context.dt_s;
  for (int i = 0; i < cfg_.max_pairs; ++i) {
    const int k = row_pair_[i];
    if (k < 0) {
      C_.row(i).setZero();
      l_[i] = -inf;
      u_[i] = inf;
      continue;
    }
    const double d = distances[k].distance_m;
    // The damper's bound on d_dot, capped at the recovery speed.
    const double d_dot_min =
        std::min(-cfg_.gain * (d - cfg_.safety_distance_m) / dt, cfg_.recovery_velocity);
    if (acceleration) {
      double bias = 0.0;
      geometry_.DistanceJacobian(robot, k, C_.row(i), &bias);
      const double d_dot = C_.row(i).dot(robot.v());
      l_[i] = (d_dot_min - d_dot) / dt - bias;
    } else {
      geometry_.DistanceJacobian(robot, k, C_.row(i));
      l_[i] = d_dot_min;
    }
    u_[i] = inf;
  }
}

}  // namespace wbc::controllers
