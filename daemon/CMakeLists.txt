# daemon/: wbcd, the controller daemon (LCM I/O, control loop, status).
# The judgement of a decoded WBC_STATE (measured_state.h, state_gate.h), on
# the model and the LCM types only: wbcd's, and wbc-scenario's of the states
# it records, which must not link the controller.
add_library(wbc_state_gate measured_state.cc state_gate.cc)
target_link_libraries(wbc_state_gate PUBLIC wbc_lcmtypes wbc_model)

add_library(wbc_daemon
  controller.cc
  state_period_monitor.cc
  pose_trajectory.cc
  reference_acks.cc
  reference_gate.cc
  reference_policy.cc
  run_log.cc
  trajectory_sequence.cc
)
target_link_libraries(wbc_daemon PUBLIC wbc_config wbc_lcmtypes wbc_model wbc_state_gate)

add_executable(wbcd wbcd_main.cc)
# wbc_feasibility: --plan (planner/feasibility_checker.h).
# wbc_message_auth: --key signs the commands (supervisor/message_auth.h).
target_link_libraries(wbcd PRIVATE wbc_daemon wbc_feasibility wbc_data_path wbc_message_auth wbc_faults)
