#pragma once
// What every task and constraint needs to know about the tick besides the
// robot state: the time step and whether the unknown is qd* or qdd.

namespace wbc::controllers {

enum class ControlLevel {
  kVelocity,      // x = qd* (nv), rad/s (and m/s for the base)
  kAcceleration,  // x = qdd (nv)
};

struct ControlContext {
  double dt_s = 0.001;  // control period dT, > 0
  ControlLevel level = ControlLevel::kVelocity;
};

}  // namespace wbc::controllers
