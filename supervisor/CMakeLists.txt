# supervisor/: the robot side's safety supervisor, one implementation for
# wbc-sim and wbc-hwbridge: command checks, the start guard and the one
# owner (CommandInbox), expiry, hold, damp, e-stop and clamps
# (CommandSupervisor), fall detection, the joint reference it produces, and
# the robot side of the bus around them (RobotBus).
add_library(wbc_supervisor
  command_check.cc
  command_inbox.cc
  command_supervisor.cc
  fall_detector.cc
  joint_reference.cc
  robot_bus.cc
  supervisor_options.cc
)
target_link_libraries(wbc_supervisor PUBLIC wbc_model wbc_lcmtypes wbc::lcm)
