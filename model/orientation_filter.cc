#include "model/orientation_filter.h"

#include <stdexcept>

namespace wbc::model {
namespace {

// exp of a rotation vector (rad) as a quaternion.
Eigen::Quaterniond Exp(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle < 1e-12) return Eigen::Quaterniond(1.0, 0.5 * r.x(), 0.5 * r.y(), 0.5 * r.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle));
}

// The rotation vector of q (the shorter way round).
Eigen::Vector3d Log(Eigen::Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::AngleAxisd aa(q);
  return aa.angle() * aa.axis();
}

}  // namespace

OrientationFilter::OrientationFilter(double time_constant_s) : time_constant_s_(time_constant_s) {
  if (!(time_constant_s >= 0.0))
    throw std::invalid_argument("orientation filter: the time constant must be >= 0");
}

void OrientationFilter::Reset(const Eigen::Quaterniond& R_WB) {
  R_WB_ = R_WB.normalized();
  started_ = true;
}

const Eigen::Quaterniond& OrientationFilter::Update(const Eigen::Vector3d& w_B,
                                                    const Eigen::Quaterniond& measured,
                                                    double dt_s) {
  if (!started_) {
    Reset(measured);
    return R_WB_;
  }
  const Eigen::Quaterniond predicted = R_WB_ * Exp(w_B * dt_s);
  const double a = dt_s / (time_constant_s_ + dt_s);
  R_WB_ = (predicted * Exp(a * Log(predicted.conjugate() * measured.normalized()))).normalized();
  return R_WB_;
}

}  // namespace wbc::model
