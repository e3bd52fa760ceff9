# Tests of inject/ (the fault-injection tools).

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

# --- end wbc-relay -------------------------------------------------------

