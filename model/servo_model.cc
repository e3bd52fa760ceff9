#include "model/servo_model.h"

namespace wbc::model {

ServoModel DefaultServoModel(const RobotModel& robot) {
  ServoModel servo;
  const int n = robot.num_joints();
  servo.kp.resize(n);
  servo.kd.resize(n);
  for (int j = 0; j < n; ++j) {
    const double effort = robot.description().joints[j].limits.effort;
    servo.kp[j] = 20.0 * effort;
    servo.kd[j] = 0.02 * effort;
  }
  return servo;
}

}  // namespace wbc::model
