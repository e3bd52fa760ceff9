# daemon/: wbcd, the controller daemon (LCM I/O, control loop, status).
add_library(wbc_daemon
  controller.cc
  measured_state.cc
  state_period_monitor.cc
  pose_trajectory.cc
  reference_acks.cc
  run_log.cc
  trajectory_sequence.cc
)
target_link_libraries(wbc_daemon PUBLIC wbc_config wbc_lcmtypes wbc_model)

# The planner's feasibility check of references (--plan), on a thread of
# its own; not installed (wbc_planner is a program's library).
add_library(wbc_feasibility STATIC feasibility_checker.cc)
target_link_libraries(wbc_feasibility PUBLIC wbc_planner wbc_lcmtypes Threads::Threads)

add_executable(wbcd wbcd_main.cc)
# wbc_command_auth: --key signs the commands (supervisor/command_auth.h).
target_link_libraries(wbcd PRIVATE wbc_daemon wbc_feasibility wbc_data_path wbc_command_auth)
