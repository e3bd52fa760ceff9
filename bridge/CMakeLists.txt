# bridge/: the hardware bridge's robot side. wbc_bridge_link is the robot
# link: the driver interface's structs and the UDP protocol's codec.
add_library(wbc_bridge_link
  robot_driver.cc
  udp_protocol.cc
)
