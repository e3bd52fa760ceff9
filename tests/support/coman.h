#pragma once
// Test support: the project's COMAN model, loaded from the source tree.

#include <memory>
#include <random>
#include <string>

#include <Eigen/Core>

#include "model/robot_model.h"

namespace wbc::test {

inline std::string SourcePath(const std::string& relative) {
  return std::string(WBC_SOURCE_DIR) + "/" + relative;
}

// COMAN from model/coman + mjcf/coman_scene.xml (with floor and keyframe
// `home`) or mjcf/coman.xml.
inline std::unique_ptr<model::RobotModel> LoadComan(bool scene = true) {
  return std::make_unique<model::RobotModel>(
      model::LoadRobotDescription(SourcePath("model/coman/coman.urdf"),
                                  SourcePath("model/coman/coman.srdf")),
      SourcePath(scene ? "mjcf/coman_scene.xml" : "mjcf/coman.xml"));
}

// A random configuration: joints uniform in their ranges shrunk by `margin`
// (rad), random base position in a 1 m box and random base orientation.
inline Eigen::VectorXd RandomConfiguration(const model::RobotModel& robot, std::mt19937& rng,
                                           double margin = 0.05) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.nq());
  for (int i = 0; i < 3; ++i) q[i] = unit(rng) - 0.5;
  Eigen::Vector4d quat = Eigen::Vector4d::NullaryExpr([&] { return unit(rng) - 0.5; });
  q.segment<4>(3) = quat.normalized();
  for (int j = 0; j < robot.num_joints(); ++j) {
    const auto& lim = robot.description().joints[j].limits;
    q[robot.qpos_address(j)] = lim.lower + margin + unit(rng) * (lim.upper - lim.lower - 2 * margin);
  }
  return q;
}

inline Eigen::VectorXd RandomVector(int n, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> dist(-scale, scale);
  return Eigen::VectorXd::NullaryExpr(n, [&] { return dist(rng); });
}

}  // namespace wbc::test
