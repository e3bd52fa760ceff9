# inject/: fault-injection tools, processes put on or between the project's
# LCM buses to test the others against faults and hostile input.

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
