foreach(t measured_state pose_trajectory trajectory_sequence controller state_period_monitor reference_policy reference_gate)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.cc)
    wbc_add_test(${t}_test SOURCES ${t}_test.cc LIBS wbc_daemon LABELS daemon)
  endif()
endforeach()

# wbcd's event lines and summary; counts allocations (malloc_counter.h): its own executable.
wbc_add_test(run_log_test SOURCES run_log_test.cc LIBS wbc_daemon LABELS daemon)
# The state gate; counts allocations too.
wbc_add_test(state_gate_test SOURCES state_gate_test.cc LIBS wbc_daemon LABELS daemon)
# The references acknowledged in the statuses; counts allocations too.
wbc_add_test(reference_acks_test SOURCES reference_acks_test.cc LIBS wbc_daemon LABELS daemon)

# Links the sim library as the test's physics (the daemon itself never does).
wbc_add_test(controller_allocation_test SOURCES controller_allocation_test.cc
  LIBS wbc_daemon wbc_sim LABELS daemon)
wbc_add_test(controller_status_test SOURCES controller_status_test.cc
  LIBS wbc_daemon wbc_sim LABELS daemon)

# wbcd as a process over LCM (ports 7720-7722, 7750-7754, 7756 and 7757, one per test case).
wbc_add_test(wbcd_process_test SOURCES wbcd_test.cc LIBS wbc_sim wbc_lcmtypes wbc_model
  LABELS process)
target_compile_definitions(wbcd_process_test PRIVATE WBCD_PATH="$<TARGET_FILE:wbcd>"
  WBC_SIM_PATH="$<TARGET_FILE:wbc-sim>")
add_dependencies(wbcd_process_test wbcd wbc-sim)
