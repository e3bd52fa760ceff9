#pragma once
// The robot as URDF + SRDF describe it: joints in URDF document order, their
// limits, the link tree, named frames, SRDF groups and collision filters.
// Plain data, filled once by LoadRobotDescription(); nothing here touches MuJoCo.

#include <array>
#include <map>
#include <string>
#include <vector>

namespace wbc::model {

struct JointLimits {
  double lower = 0.0;     // rad
  double upper = 0.0;     // rad
  double velocity = 0.0;  // rad/s, > 0
  double effort = 0.0;    // Nm, > 0
  double damping = 0.0;   // Nm s/rad
};

// One actuated (revolute / prismatic / continuous) joint of the URDF.
struct ActuatedJoint {
  std::string name;
  std::string parent_link;
  std::string child_link;
  JointLimits limits;
};

// A fixed frame that controllers and sensors refer to by name (a URDF link,
// massless or not): its parent link with mass and its pose in that link.
struct NamedFrame {
  std::string name;
  std::string body_link;            // nearest ancestor link that is a MuJoCo body
  std::array<double, 3> p_BF{};     // position of the frame in body_link (m)
  std::array<double, 4> quat_BF{1, 0, 0, 0};  // orientation, w x y z
};

struct RobotDescription {
  std::string name;
  std::string urdf_path;
  std::string srdf_path;                 // empty when no SRDF was given
  std::string root_link;                 // the floating base link ("Waist")
  bool floating_base = false;
  std::vector<ActuatedJoint> joints;     // URDF document order
  std::vector<NamedFrame> frames;        // every link, massless or not
  // SRDF groups resolved to actuated joint names (chains, links, subgroups).
  std::map<std::string, std::vector<std::string>> groups;
  // SRDF group_state name -> joint name -> value (rad).
  std::map<std::string, std::map<std::string, double>> group_states;
  // SRDF disable_collisions pairs (link names).
  std::vector<std::pair<std::string, std::string>> disabled_collisions;
  // Frames of the SRDF group "force_torque_sensors" (child links of its joints).
  std::vector<std::string> force_torque_frames;

  // Index of a joint in `joints`; throws std::invalid_argument naming the
  // joint and listing the known ones.
  int JointIndex(const std::string& name) const;
  // Joint names of a group; throws std::invalid_argument listing the groups.
  const std::vector<std::string>& GroupJoints(const std::string& group) const;
};

// Loads a URDF (urdfdom) and, when srdf_path is not empty, its SRDF (tinyxml2).
// Throws std::runtime_error naming the file and what is wrong with it.
RobotDescription LoadRobotDescription(const std::string& urdf_path,
                                      const std::string& srdf_path = "");

}  // namespace wbc::model
