#pragma once
// Small SO(3)/SE(3) helpers shared by the Cartesian and contact tasks.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/robot_model.h"

namespace wbc::controllers {

// [a]_x, the matrix with [a]_x b = a x b.
Eigen::Matrix3d Skew(const Eigen::Vector3d& a);

// The rotation vector of R (the log map of SO(3)): theta * axis, theta in
// [0, pi]. Well defined everywhere (axis arbitrary but consistent at pi).
Eigen::Vector3d RotationLog(const Eigen::Matrix3d& R);

// Error that drives X_BD towards X_BT, both expressed in frame B:
//   e = [p_BT - p_BD; log(R_BT R_BD^T)]   (6 x 1), B's axes.
// The angular part is the rotation vector w (B's axes) with
// exp([w]_x) R_BD = R_BT, so that w_BD = (lambda/dT) e_ang closes it.
model::Vector6d PoseError(const Eigen::Isometry3d& X_BT, const Eigen::Isometry3d& X_BD);

}  // namespace wbc::controllers
