# Tests of supervisor/ (wbc_supervisor).
wbc_add_test(supervisor_command_check_test SOURCES command_check_test.cc LIBS wbc_supervisor wbc_model LABELS supervisor)
wbc_add_test(supervisor_command_supervisor_test SOURCES command_supervisor_test.cc LIBS wbc_supervisor wbc_model LABELS supervisor)
wbc_add_test(supervisor_fall_detector_test SOURCES fall_detector_test.cc LIBS wbc_supervisor LABELS supervisor)
wbc_add_test(supervisor_options_test SOURCES supervisor_options_test.cc LIBS wbc_supervisor LABELS supervisor)
