# Tests of supervisor/ (wbc_supervisor).
wbc_add_test(supervisor_command_check_test SOURCES command_check_test.cc LIBS wbc_supervisor wbc_model LABELS supervisor)
wbc_add_test(supervisor_command_supervisor_test SOURCES command_supervisor_test.cc LIBS wbc_supervisor wbc_model LABELS supervisor)
wbc_add_test(supervisor_fall_detector_test SOURCES fall_detector_test.cc LIBS wbc_supervisor LABELS supervisor)
wbc_add_test(supervisor_options_test SOURCES supervisor_options_test.cc LIBS wbc_supervisor LABELS supervisor)
wbc_add_test(supervisor_command_inbox_test SOURCES command_inbox_test.cc LIBS wbc_supervisor wbc_model LABELS supervisor)
wbc_add_test(supervisor_command_key_test SOURCES command_key_test.cc LIBS wbc_message_auth LABELS supervisor)
# Counts allocations (malloc_counter.h interposes malloc): its own executable.
# wbc::sodium: the test computes crypto_auth itself, as a third party would.
wbc_add_test(supervisor_message_auth_test SOURCES message_auth_test.cc
  LIBS wbc_message_auth wbc_model wbc::sodium LABELS supervisor)
wbc_add_test(supervisor_robot_bus_test SOURCES robot_bus_test.cc LIBS wbc_supervisor LABELS supervisor)
wbc_add_test(supervisor_state_stream_watch_test SOURCES state_stream_watch_test.cc LIBS wbc_supervisor LABELS supervisor)
