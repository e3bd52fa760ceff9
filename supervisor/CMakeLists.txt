# supervisor/: the robot side's safety supervisor, one implementation for
# wbc-sim and wbc-hwbridge: command checks, authentication, the start guard
# and the one owner (CommandInbox), expiry, hold, damp, e-stop and clamps
# (CommandSupervisor), fall detection, the joint reference it produces, and
# the robot side of the bus around them (RobotBus).

# The commands' key and their tags (libsodium): signed by wbcd, verified by
# the inbox; its own library so that wbcd links it without the supervisor.
add_library(wbc_message_auth
  message_auth.cc
  command_key.cc
)
target_link_libraries(wbc_message_auth PUBLIC wbc_lcmtypes PRIVATE wbc::sodium)

add_library(wbc_supervisor
  command_check.cc
  command_inbox.cc
  command_supervisor.cc
  fall_detector.cc
  joint_reference.cc
  state_stream_watch.cc
  robot_bus.cc
  supervisor_options.cc
)
target_link_libraries(wbc_supervisor PUBLIC wbc_model wbc_lcmtypes wbc_message_auth wbc_faults wbc::lcm)
