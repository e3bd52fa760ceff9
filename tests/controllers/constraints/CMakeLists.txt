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
