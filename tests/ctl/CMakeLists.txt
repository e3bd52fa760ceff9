# Tests of ctl/ (wbc-ctl): the command line, the messages and the status
# table without LCM (and the placeholder pose against the real controller:
# wbc_daemon), then the program against a real wbc-sim and wbcd.
wbc_add_test(ctl_test
  SOURCES ctl_command_test.cc reference_message_test.cc estop_message_test.cc
          status_table_test.cc
  LIBS wbc_ctl wbc_daemon
  LABELS ctl)

# wbc-ctl as a process over LCM, ports 7780-7789 (one per test case).
wbc_add_test(wbc_ctl_process_test SOURCES wbc_ctl_process_test.cc
  LIBS wbc_model wbc_lcmtypes
  LABELS process TIMEOUT 180)
target_compile_definitions(wbc_ctl_process_test PRIVATE WBC_CTL_PATH="$<TARGET_FILE:wbc-ctl>"
  WBCD_PATH="$<TARGET_FILE:wbcd>" WBC_SIM_PATH="$<TARGET_FILE:wbc-sim>")
add_dependencies(wbc_ctl_process_test wbc-ctl wbcd wbc-sim)
