#include "controllers/tasks/pose_error.h"

#include <cmath>

namespace wbc::controllers {

Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(),
       a.z(), 0.0, -a.x(),
      -a.y(), a.x(), 0.0;
  return S;
}

Eigen::Vector3d RotationLog(const Eigen::Matrix3d& R) {
  // Eigen's AngleAxis goes through the quaternion, which is accurate near
  // both 0 and pi (unlike acos of the trace).
  const Eigen::AngleAxisd aa(R);
  double angle = aa.angle();
  Eigen::Vector3d axis = aa.axis();
  if (angle > M_PI) {  // AngleAxis may return (2 pi - theta, -axis)
    angle = 2.0 * M_PI - angle;
    axis = -axis;
  }
  return angle * axis;
}

model::Vector6d PoseError(const Eigen::Isometry3d& X_BT, const Eigen::Isometry3d& X_BD) {
  model::Vector6d e;
  e.head<3>() = X_BT.translation() - X_BD.translation();
  e.tail<3>() = RotationLog(X_BT.linear() * X_BD.linear().transpose());
  return e;
}

}  // namespace wbc::controllers
