# Tests of sim/ (wbc_sim and the wbc-sim executable).
wbc_add_test(sim_pd_law_test SOURCES pd_law_test.cc LIBS wbc_sim LABELS sim)
wbc_add_test(sim_options_test SOURCES sim_options_test.cc LIBS wbc_sim LABELS sim)
wbc_add_test(sim_state_builder_test SOURCES state_builder_test.cc LIBS wbc_sim LABELS sim)
wbc_add_test(sim_joint_servo_test SOURCES joint_servo_test.cc LIBS wbc_sim LABELS sim)
wbc_add_test(sim_state_ack_inbox_test SOURCES state_ack_inbox_test.cc LIBS wbc_sim LABELS sim)

# Starts the real executables as child processes; each test case on an LCM
# port of its own (7701-7704, 7755).
wbc_add_test(wbc_sim_process_test SOURCES wbc_sim_process_test.cc LIBS wbc_sim LABELS sim)
target_compile_definitions(wbc_sim_process_test PRIVATE WBC_SIM_EXE="$<TARGET_FILE:wbc-sim>"
  WBC_ESTOP_EXE="$<TARGET_FILE:wbc-estop>")
add_dependencies(wbc_sim_process_test wbc-sim wbc-estop)

# Counts allocations (malloc_counter.h interposes malloc): its own executable.
wbc_add_test(sim_tick_allocation_test SOURCES sim_tick_allocation_test.cc LIBS wbc_sim LABELS sim)
