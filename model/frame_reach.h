#pragma once
// How far apart two frames of a robot can ever be: an upper bound on
// |p_A - p_B| over every configuration, from the MuJoCo tree alone. Along
// the bodies between the two frames (up from A to their lowest common
// ancestor, down to B) each body adds the length of its offset from its
// parent plus twice the offsets of its joints' anchors (a hinge away from
// the body's origin swings it around the anchor), and each frame its
// offset in its body. Joint limits are ignored, so the bound is reached
// only by a chain that can stretch straight; a free joint (the floating
// base) adds nothing, so it bounds frames of one robot, not the robot's
// place in the world.

#include "model/robot_model.h"

namespace wbc::model {

// m, >= 0; frame_a == frame_b gives 0.
double FrameReach(const RobotModel& robot, int frame_a, int frame_b);

}  // namespace wbc::model
