#pragma once
// Limits on a frame's twist, world-aligned at the frame's origin:
// |(J_WF x)_i| <= vmax_i for the selected rows i (0-2 linear, 3-5 angular),
// as rows l <= C x <= u.
//
//   velocity level:      C = S J_WF,  -vmax <= C qd* <= vmax
//   acceleration level:  C = S J_WF,  (-vmax - S J v)/dT - S Jdot v <= C qdd
//                                      <= (vmax - S J v)/dT - S Jdot v

#include <string>
#include <vector>

#include <Eigen/Core>

#include "controllers/constraints/constraint.h"

namespace wbc::controllers {

class CartesianVelocityLimits : public Constraint {
 public:
  struct Config {
    std::string distal_link;      // the frame, a RobotModel frame name
    double linear_limit = 1.0;    // m/s, > 0, each of x y z
    double angular_limit = 1.0;   // rad/s, > 0, each of x y z
    std::vector<int> indices;     // rows kept (empty: all 6), strictly increasing in [0, 6)
  };

  // Throws std::invalid_argument for an unknown frame (listing the frames)
  // or a config outside the ranges above.
  CartesianVelocityLimits(std::string name, Config config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;

 private:
  Config cfg_;
  int frame_;
  std::vector<int> rows_;
  Eigen::MatrixXd J_;  // (6 x nv) scratch
};

}  // namespace wbc::controllers
