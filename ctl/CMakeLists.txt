# ctl/: wbc-ctl, a running wbcd driven from a terminal: one reference per
# run, answered from the status's acknowledgements; the e-stop; a live
# status table. wbc_ctl holds the parts without LCM (command line, messages,
# table); wbc-ctl adds the bus. Like wbc-scenario it drives wbcd as a black
# box: from the stack file it reads only names and frames (scenario/
# stack_names.h) and it computes measured poses with the robot model
# (scenario/state_kinematics.h).
add_library(wbc_ctl STATIC
  ctl_command.cc
  estop_message.cc
  reference_message.cc
  status_table.cc
)
target_link_libraries(wbc_ctl PUBLIC wbc_scenario wbc_model wbc_lcmtypes Eigen3::Eigen)

add_executable(wbc-ctl wbc_ctl_main.cc)
# The default stack file and robot are in the data directory (model/data_path.h).
target_link_libraries(wbc-ctl PRIVATE wbc_ctl wbc_data_path wbc_message_auth)
