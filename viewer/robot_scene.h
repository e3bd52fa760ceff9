#pragma once
// The robot as a logged or live state says it is, for drawing: the MJCF
// scene (floor, light) posed from a robot_state_t by joint name, kinematics
// only (no physics step, no contact solve), with what the picture adds on
// top: the force/torque sensors' forces as arrows (a foot's from its
// centre of pressure on the floor), markers (e.g. task targets), and the
// links of joints near or over their torque limit coloured.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "wbc/robot_state_t.hpp"

namespace wbc::viewer {

// A sphere drawn at a point of the world, e.g. a hand's target.
struct Marker {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.02;
  std::array<float, 4> rgba{{0.1f, 0.8f, 0.2f, 0.6f}};
};

// A joint's torque against its limit: |tau| / limit.
struct JointLoad {
  std::string joint;
  double fraction = 0.0;
};

// Load fractions from which a joint's link is coloured: from kNearLimit its
// part's colour turns towards orange as the load grows, at kOverLimit and
// beyond it is red.
inline constexpr double kNearLimit = 0.6;
inline constexpr double kOverLimit = 1.0;

// Arrow length per newton of a sensor's force, m/N; forces below
// kMinArrowForce N are not drawn (sensor noise, a foot in the air).
inline constexpr double kArrowMetresPerNewton = 0.0015;
inline constexpr double kMinArrowForce = 5.0;

class RobotScene {
 public:
  // Loads the MJCF (throws std::runtime_error with MuJoCo's message).
  explicit RobotScene(const std::string& mjcf_path);
  ~RobotScene();
  RobotScene(const RobotScene&) = delete;
  RobotScene& operator=(const RobotScene&) = delete;

  // Poses the robot: each joint of the state by name, the base pose, then
  // MuJoCo's kinematics; the state's wrenches become the arrows. Returns ""
  // or one line naming what the model lacks (a joint, a sensor frame) or a
  // non-finite value; the robot then keeps its previous pose.
  std::string SetState(const wbc::robot_state_t& state);

  void SetMarkers(std::vector<Marker> markers) { markers_ = std::move(markers); }
  void SetJointLoads(const std::vector<JointLoad>& loads);

  // Adds the arrows and markers to a scene MuJoCo built from this model
  // (after mjv_updateScene) and colours the loaded joints' links.
  void Decorate(mjvScene* scene) const;

  mjModel* model() const { return model_; }
  mjData* data() const { return data_; }

 private:
  struct Arrow {
    Eigen::Vector3d from, to;
  };
  // The arrow of one sensor's wrench (environment on robot, sensor frame).
  bool WrenchArrow(int site, const double force[3], const double torque[3], Arrow* arrow) const;

  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::vector<Arrow> arrows_;
  std::vector<Marker> markers_;
  std::vector<double> body_load_;  // per body: the load of the joint that moves it (0: none)
};

}  // namespace wbc::viewer
