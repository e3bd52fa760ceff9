# bridge/: the hardware bridge. wbc_bridge_link is the robot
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

# wbc-robot-emulator: the robot's end of the link, COMAN in MuJoCo with the
# sim's scene and joint servo. wbc_robot_emulator holds its network-free
# parts (sensor noise and quantisation, the link's loss and delay, the
# sensor model, the servo reference and its watchdog, the options); the
# executable adds the socket and the real-time loop.
add_library(wbc_robot_emulator
  emulator/emulator_options.cc
  emulator/impaired_link.cc
  emulator/noise_source.cc
  emulator/sensor_model.cc
  emulator/servo_reference.cc
)
# The default --mjcf and --urdf are in the data directory (model/data_path.h).
target_link_libraries(wbc_robot_emulator PUBLIC wbc_bridge_link wbc_sim PRIVATE wbc_data_path)

add_executable(wbc-robot-emulator emulator/robot_emulator_main.cc emulator/robot_link.cc)
target_link_libraries(wbc-robot-emulator PRIVATE wbc_robot_emulator)

# wbc-hwbridge: the bus side over a driver. wbc_bridge holds its parts
# without LCM or sockets of its own (the state from raw sensors with the
# base estimate, the options); the executable adds the loop.
add_library(wbc_bridge
  bridge_options.cc
  sensor_state.cc
)
target_link_libraries(wbc_bridge PUBLIC wbc_bridge_link wbc_supervisor wbc_model
  PRIVATE wbc_data_path)

add_executable(wbc-hwbridge wbc_hwbridge_main.cc)
target_link_libraries(wbc-hwbridge PRIVATE wbc_bridge)
