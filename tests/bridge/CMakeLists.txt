# Tests of bridge/: the robot link (codec, socket, udp driver) and
# wbc-robot-emulator. The ones on sockets use UDP ports 7800-7819 on
# 127.0.0.1, each test case ports of its own.
wbc_add_test(bridge_udp_protocol_test SOURCES udp_protocol_test.cc LIBS wbc_bridge_link
  LABELS bridge)
wbc_add_test(bridge_udp_driver_test SOURCES udp_driver_test.cc LIBS wbc_bridge_link
  LABELS bridge)
wbc_add_test(bridge_options_test SOURCES bridge_options_test.cc LIBS wbc_bridge LABELS bridge)
wbc_add_test(bridge_emulator_models_test SOURCES emulator_models_test.cc LIBS wbc_robot_emulator
  LABELS bridge)

# Starts wbc-robot-emulator (about 1.5 s, real time) on ports 7812-7813.
wbc_add_test(bridge_robot_emulator_process_test SOURCES robot_emulator_process_test.cc
  LIBS wbc_robot_emulator LABELS bridge)
target_compile_definitions(bridge_robot_emulator_process_test PRIVATE
  WBC_ROBOT_EMULATOR_EXE="$<TARGET_FILE:wbc-robot-emulator>")
add_dependencies(bridge_robot_emulator_process_test wbc-robot-emulator)

# wbc-hwbridge with wbc-robot-emulator and real wbcd daemons (about 30 s,
# real time): LCM ports 7775 and 7778, UDP ports 7820-7821 and 7826-7828.
wbc_add_test(bridge_hwbridge_process_test SOURCES hwbridge_process_test.cc LIBS wbc_lcmtypes wbc_model
  LABELS bridge)
target_compile_definitions(bridge_hwbridge_process_test PRIVATE
  WBC_ROBOT_EMULATOR_EXE="$<TARGET_FILE:wbc-robot-emulator>"
  WBC_HWBRIDGE_EXE="$<TARGET_FILE:wbc-hwbridge>" WBCD_EXE="$<TARGET_FILE:wbcd>"
  WBC_ESTOP_EXE="$<TARGET_FILE:wbc-estop>")
add_dependencies(bridge_hwbridge_process_test wbc-robot-emulator wbc-hwbridge wbcd wbc-estop)
