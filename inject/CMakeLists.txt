# inject/: fault-injection tools. wbc-busfuzz sends random, mutated, spoofed
# and replayed instances of every wbc type on every wbc channel while the
# real processes run. wbc_busfuzz holds the generators and the choice of
# what to send, without the network (tests/inject/ checks them); the
# program adds the bus.
add_library(wbc_busfuzz STATIC
  bus_fuzzer.cc
  busfuzz_options.cc
  command_fuzz.cc
  echo_filter.cc
  fuzz_random.cc
  fuzz_summary.cc
  garbage_payloads.cc
  log_replay_source.cc
  message_fuzz.cc
  reference_fuzz.cc
  report_fuzz.cc
  signal_fuzz.cc
  state_fuzz.cc
  status_fuzz.cc
  wire_names.cc
)
target_link_libraries(wbc_busfuzz PUBLIC wbc_lcmtypes)

add_executable(wbc-busfuzz wbc_busfuzz_main.cc)
target_link_libraries(wbc-busfuzz PRIVATE wbc_busfuzz)

# --- wbc-relay -----------------------------------------------------------
# Forwards the channels between a robot side's bus and a controller's,
# dropping a fraction of some. wbc_relay: the options, the drop decision,
# the routing and the pump (the first three without the network).
add_library(wbc_relay
  drop_decision.cc
  relay.cc
  relay_options.cc
  relay_router.cc
)
target_link_libraries(wbc_relay PUBLIC wbc::lcm)

add_executable(wbc-relay wbc_relay_main.cc)
target_link_libraries(wbc-relay PRIVATE wbc_relay wbc_lcmtypes)
# --- end wbc-relay -------------------------------------------------------
