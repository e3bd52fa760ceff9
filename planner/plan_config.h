#pragma once
// A plan file: the static, position-level problem wbc-plan solves, in the
// stack file's format (controllers/config/stack_loader.h): `stack` lists
// the priority levels of task names, each task a map with its `type`, and
// `constraints` names the hard constraints' definitions.
//
//   start: home                  # MJCF keyframe: the initial guess, and
//                                # where the contact frames' poses are read
//   stack:
//     - [left_wrist, right_wrist]
//     - [waist_height]
//     - [posture]
//   constraints: [contacts, torque_limits, self_collision]
//   left_wrist:   {type: Position, distal_link: l_wrist, offset: [0, 0, -0.18]}
//   waist_height: {type: Lowest, distal_link: Waist}
//   posture:      {type: Posture, weight: 1.0}     # towards `start`
//   contacts:
//     type: Contacts
//     frames: [l_sole, r_sole]    # held at their start poses
//     friction: 0.8               # linearised cone (four faces)
//     cop_x: [-0.07, 0.13]        # centre of pressure box in the frame, m
//     cop_y: [-0.05, 0.05]
//     distribution: minimum_norm  # no squeeze between the feet (or free)
//   torque_limits: {type: TorqueLimits, sigma: 0.85, limits: {legs: 20.0}}
//   self_collision: {type: SelfCollision, margin: 0.005}
//
// Task types (position level; each a function of the configuration q):
//   Position  the distal_link origin at `target` (world, m) or at its start
//             position plus `offset`; optional indices (of x y z), weight
//   Orientation  the distal_link's orientation at its start orientation,
//             weight
//   Lowest    the distal_link origin's height, minimised (linear objective)
//   Posture   the joints (all, or `joints`: names or SRDF groups) at the
//             start's values, weight
// Errors: ConfigError "FILE:LINE: KEY: what is wrong" (yaml_node.h).

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/robot_description.h"

namespace wbc::planner {

struct PlanTask {
  enum class Type { kPosition, kOrientation, kLowest, kPosture };
  std::string name;
  Type type = Type::kPosition;
  std::string frame;                 // Position, Lowest: distal_link
  bool has_target = false;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // Position: world, when has_target
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // Position: from the start, otherwise
  std::vector<int> indices{0, 1, 2};  // Position: rows of x y z
  std::vector<std::string> joints;    // Posture: joint names (expanded groups)
  double weight = 1.0;
};

struct ContactSet {
  std::vector<std::string> frames;
  double friction = 0.8;
  double cop_x_min = -0.05, cop_x_max = 0.05, cop_y_min = -0.03, cop_y_max = 0.03;
  double min_normal_force = 0.0;  // N, per contact
  // `distribution: minimum_norm`: the wrenches without internal wrench
  // (plan_problem.h's distribution rows); `free` (the default): any that
  // balance the robot within the cones.
  bool minimum_norm = false;
};

struct PlanConfig {
  std::string file;
  std::string start = "home";
  std::vector<std::vector<PlanTask>> levels;
  ContactSet contacts;
  double sigma = 1.0;
  std::map<std::string, double> torque_limit;  // joint -> N m (before sigma)
  bool self_collision = false;
  double self_collision_margin = 0.005;
};

// Throws controllers::ConfigError.
PlanConfig ParsePlan(const std::string& yaml_text, const std::string& file,
                     const model::RobotDescription& robot);
PlanConfig LoadPlanFile(const std::string& path, const model::RobotDescription& robot);

}  // namespace wbc::planner
