# Tests of bridge/: the robot link (codec, socket, udp driver) and
# wbc-robot-emulator. The ones on sockets use UDP ports 7800-7819 on
# 127.0.0.1, each test case ports of its own.
wbc_add_test(bridge_udp_protocol_test SOURCES udp_protocol_test.cc LIBS wbc_bridge_link
  LABELS bridge)
wbc_add_test(bridge_udp_driver_test SOURCES udp_driver_test.cc LIBS wbc_bridge_link
  LABELS bridge)
wbc_add_test(bridge_emulator_models_test SOURCES emulator_models_test.cc LIBS wbc_robot_emulator
  LABELS bridge)
