#pragma once
// The speeds a settle step judges: each joint's velocity and the base's
// linear velocity, low-passed (first order, the scenario's settle_filter_s;
// 0: as measured) so that sensor noise does not keep a still robot from
// settling. A real robot's velocities (the bridge target: encoder
// quantisation, 0.01 rad/s of noise) are never all below a 0.01 tolerance
// at once; their 50 ms mean is.

#include <cstdint>
#include <vector>

#include "wbc/robot_state_t.hpp"

namespace wbc::scenario {

class SettleSpeeds {
 public:
  explicit SettleSpeeds(double time_constant_s) : time_constant_s_(time_constant_s) {}

  // One state (utime increasing). The first state sets the filters. No
  // allocation after the first call.
  void Update(const wbc::robot_state_t& state);

  double max_joint_speed() const { return max_joint_speed_; }  // rad/s
  int fastest_joint() const { return fastest_joint_; }          // index into the state's joints
  double base_speed() const { return base_speed_; }             // m/s

 private:
  double time_constant_s_;
  std::vector<double> qd_;  // filtered
  double v_[3] = {0, 0, 0};
  bool started_ = false;
  int64_t last_utime_ = 0;
  double max_joint_speed_ = 0.0, base_speed_ = 0.0;
  int fastest_joint_ = 0;
};

}  // namespace wbc::scenario
