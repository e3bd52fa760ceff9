# Tests of inject/ (wbc-busfuzz): the generators and the channel choice
# without the network, and the squat through wbc-scenario while the fuzzer
# attacks the bus (LCM ports 7785 and 7786).
wbc_add_test(busfuzz_test
  SOURCES generators_test.cc bus_fuzzer_test.cc busfuzz_options_test.cc
  LIBS wbc_busfuzz
  LABELS inject)

if(TARGET wbc-scenario AND TARGET wbc-sim AND TARGET wbcd)
  add_executable(busfuzz_squat_test busfuzz_squat_test.cc)
  target_link_libraries(busfuzz_squat_test PRIVATE wbc_catch_main wbc_lcmtypes)
  target_compile_definitions(busfuzz_squat_test PRIVATE
    WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WBC_BINARY_DIR="${PROJECT_BINARY_DIR}"
    WBC_SCENARIO_BIN="$<TARGET_FILE:wbc-scenario>" WBC_BUSFUZZ_BIN="$<TARGET_FILE:wbc-busfuzz>")
  add_dependencies(busfuzz_squat_test wbc-scenario wbc-sim wbcd wbc-busfuzz)
  # Two squat runs, the fuzzer at 500 messages a second: alone, not to
  # load the others' lockstep runs (nor be slowed by them).
  add_test(NAME busfuzz_squat_acceptance COMMAND busfuzz_squat_test)
  set_tests_properties(busfuzz_squat_acceptance PROPERTIES
    LABELS acceptance RUN_SERIAL TRUE TIMEOUT 900)
  if(WBC_SANITIZE)
    set_tests_properties(busfuzz_squat_acceptance PROPERTIES ENVIRONMENT "${WBC_SANITIZER_ENV}")
  endif()
endif()

# --- wbc-relay -----------------------------------------------------------
# The options, the drop decision and the routing without the network; the
# pump between two memq:// buses.
wbc_add_test(inject_relay_test
  SOURCES relay_options_test.cc relay_router_test.cc relay_test.cc
  LIBS wbc_relay
  LABELS inject)

# wbc-relay as a process between two UDP multicast buses (ports 7797, 7798).
wbc_add_test(wbc_relay_process_test SOURCES wbc_relay_process_test.cc LIBS wbc_relay
  LABELS inject process TIMEOUT 60)
target_compile_definitions(wbc_relay_process_test PRIVATE WBC_RELAY_EXE="$<TARGET_FILE:wbc-relay>")
add_dependencies(wbc_relay_process_test wbc-relay)

# The squat in real time with 10 % of the states and commands dropped by
# wbc-relay between wbc-sim (port 7795) and wbcd (port 7796), wbc-scenario
# attached on the sim's side. Alone on the machine: real time on two cores
# shared with other tests would time the daemon's ticks against the load.
if(TARGET wbc-scenario AND TARGET wbc-sim AND TARGET wbcd)
  add_test(NAME squat_relay_drop_acceptance
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/relay_squat_test.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_BINARY_DIR}/squat-relay-test 0.1 7795 7796)
  set_tests_properties(squat_relay_drop_acceptance PROPERTIES
    TIMEOUT 240 LABELS acceptance RUN_SERIAL TRUE)
  if(WBC_SANITIZE)
    set_tests_properties(squat_relay_drop_acceptance PROPERTIES ENVIRONMENT "${WBC_SANITIZER_ENV}")
  endif()
endif()
# --- end wbc-relay -------------------------------------------------------

# --- two hosts -----------------------------------------------------------
# The squat with wbc-sim and wbc-scenario in one network namespace and wbcd
# in another, joined by a veth pair (udpm, ttl=1, port 7799); skipped (exit
# 77) where namespaces cannot be made, e.g. without root.
if(TARGET wbc-scenario AND TARGET wbc-sim AND TARGET wbcd)
  add_test(NAME squat_two_hosts_acceptance
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_squat_test.sh ${PROJECT_BINARY_DIR}
            ${PROJECT_BINARY_DIR}/squat-netns-test 7799)
  set_tests_properties(squat_two_hosts_acceptance PROPERTIES
    TIMEOUT 240 LABELS acceptance RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
  if(WBC_SANITIZE)
    set_tests_properties(squat_two_hosts_acceptance PROPERTIES ENVIRONMENT "${WBC_SANITIZER_ENV}")
  endif()
endif()
# --- end two hosts -------------------------------------------------------
