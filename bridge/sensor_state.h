#pragma once
// The bus state (wbc::robot_state_t) from a robot's raw sensors: joints and
// wrenches as measured, the base pose estimated (model::BaseEstimator): its
// orientation from the IMU's, turned into the base's through the model's
// kinematics and smoothed with the gyro (model::OrientationFilter), its
// position from the standing feet, where the feet are those F/T sensors
// whose force says they carry the robot.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bridge/robot_driver.h"
#include "model/base_estimator.h"
#include "model/orientation_filter.h"
#include "model/robot_model.h"
#include "wbc/robot_state_t.hpp"

namespace wbc::bridge {

// A foot of the estimator: its sole frame (on the ground when it stands) and
// the F/T sensor that carries its load.
struct FootSensor {
  std::string sole_frame;  // e.g. "l_sole"
  std::string ft_frame;    // one of the layout's ft_frames, e.g. "l_leg_ft"
};

class SensorState {
 public:
  // `robot` is the estimator's model (its state is overwritten; it must
  // outlive this). Throws std::invalid_argument when the layout's joints
  // differ from the model's (order included), a frame is unknown, or a foot
  // names no F/T sensor of the layout.
  struct Config {
    std::vector<FootSensor> feet;
    double contact_force_N = 50.0;             // a foot stands above this, > 0
    double orientation_time_constant_s = 0.1;  // OrientationFilter's, >= 0
    double velocity_time_constant_s = 0.02;    // BaseEstimator's, >= 0
  };
  SensorState(model::RobotModel& robot, const RobotLayout& layout, const Config& config);

  // Sizes *state and writes its names. Allocates; call once.
  void Init(wbc::robot_state_t* state) const;

  // Fills *state (prepared by Init) from one frame: utime = the robot's
  // clock, seq as given. The first frame starts the estimate standing on
  // the ground at x = y = 0 (BaseEstimator::ResetOnGround). No allocation.
  void Fill(const SensorFrame& frame, int64_t seq, wbc::robot_state_t* state);

  const model::BaseEstimator& estimator() const { return estimator_; }

 private:
  model::RobotModel& robot_;
  RobotLayout layout_;
  model::BaseEstimator estimator_;
  model::OrientationFilter orientation_;
  int imu_frame_;
  std::vector<int> foot_ft_;          // per foot, its sensor's index in the layout
  std::vector<double> foot_force_N_;  // per foot, scratch
  Eigen::VectorXd q_joints_, q_model_;
  bool started_ = false;
  int64_t last_time_us_ = 0;
};

}  // namespace wbc::bridge
