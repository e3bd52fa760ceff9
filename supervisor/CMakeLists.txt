# supervisor/: the robot side's safety supervisor, one implementation for
# wbc-sim and wbc-hwbridge: command checks, the start guard and the one
# owner (CommandInbox), expiry, hold, damp, e-stop and clamps
# (CommandSupervisor), fall detection, and the joint reference it produces.
add_library(wbc_supervisor
  command_check.cc
  command_inbox.cc
  command_supervisor.cc
  fall_detector.cc
  joint_reference.cc
)
target_link_libraries(wbc_supervisor PUBLIC wbc_lcmtypes)
