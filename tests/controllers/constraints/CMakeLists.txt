# Constraint tests. torque_limits_test also solves QPs with wbc_solvers.
wbc_add_test(joint_limits_test SOURCES joint_limits_test.cc
  LIBS wbc_constraints wbc_model LABELS controllers)
wbc_add_test(torque_limits_test SOURCES torque_limits_test.cc
  LIBS wbc_constraints wbc_solvers wbc_model LABELS controllers)
wbc_add_test(torque_limits_standing_test SOURCES torque_limits_standing_test.cc
  LIBS wbc_constraints wbc_model LABELS controllers)
wbc_add_test(contact_wrenches_test SOURCES contact_wrenches_test.cc
  LIBS wbc_constraints wbc_model LABELS controllers)
wbc_add_test(servo_torque_prediction_test SOURCES servo_torque_prediction_test.cc
  LIBS wbc_constraints wbc_sim wbc_model LABELS controllers)
wbc_add_test(constraint_allocation_test SOURCES constraint_allocation_test.cc
  LIBS wbc_constraints wbc_model LABELS controllers)
# Self-collision avoidance, its closed loop with the MuJoCo scene and daemon::Controller.
wbc_add_test(self_collision_avoidance_test SOURCES self_collision_avoidance_test.cc
  LIBS wbc_daemon wbc_sim LABELS controllers)
