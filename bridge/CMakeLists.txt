# bridge/: the hardware bridge's robot side. wbc_bridge_link is the robot
# link (the driver interface's structs, the UDP protocol's codec, the UDP
# socket, the udp driver and the driver registry); emulator/ is the robot's
# end of that link, wbc-robot-emulator.
add_library(wbc_bridge_link
  driver_registry.cc
  robot_driver.cc
  udp_driver.cc
  udp_protocol.cc
  udp_socket.cc
)
