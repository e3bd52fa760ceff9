# daemon/: wbcd, the controller daemon (LCM I/O, control loop, status).
add_library(wbc_daemon
  controller.cc
  state_gate.cc
  measured_state.cc
  state_period_monitor.cc
  pose_trajectory.cc
  reference_acks.cc
  reference_policy.cc
  run_log.cc
  trajectory_sequence.cc
)
target_link_libraries(wbc_daemon PUBLIC wbc_config wbc_lcmtypes wbc_model)

add_executable(wbcd wbcd_main.cc)
# wbc_feasibility: --plan (planner/feasibility_checker.h).
# wbc_command_auth: --key signs the commands (supervisor/command_auth.h).
target_link_libraries(wbcd PRIVATE wbc_daemon wbc_feasibility wbc_data_path wbc_command_auth wbc_faults)
