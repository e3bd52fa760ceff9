# wbc_constraints: joint position / velocity limits, Cartesian velocity
# limits, self-collision avoidance and the robot dynamics (torque) constraint.
add_library(wbc_constraints
  contact_generalized_force.cc
  contact_wrenches.cc
  dynamics_torque_prediction.cc
  servo_torque_prediction.cc
  joint_position_limits.cc
  joint_velocity_limits.cc
  cartesian_velocity_limits.cc
  self_collision_avoidance.cc
  torque_limits.cc
)
target_link_libraries(wbc_constraints PUBLIC wbc_model)
