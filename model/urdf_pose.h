#pragma once
// A urdfdom pose as an Eigen isometry (internal to model/).

#include <Eigen/Geometry>
#include <urdf_model/pose.h>

namespace wbc::model {

inline Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  q.normalize();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

}  // namespace wbc::model
