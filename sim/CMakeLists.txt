# sim/: wbc-sim, the MuJoCo process speaking the wbc LCM protocol.
# wbc_sim holds the network-free parts (scene, PD law, servo, state
# building); the safety supervisor is supervisor/'s; wbc-sim adds the LCM loop.
add_library(wbc_sim
  joint_servo.cc
  pd_law.cc
  sim_options.cc
  sim_scene.cc
  state_ack_inbox.cc
  state_builder.cc
)
# The default --mjcf and --urdf are in the data directory (model/data_path.h).
target_link_libraries(wbc_sim PUBLIC wbc_model wbc_supervisor wbc_lcmtypes wbc::lcm wbc::mujoco
  PRIVATE wbc_data_path)

add_executable(wbc-sim wbc_sim_main.cc)
target_link_libraries(wbc-sim PRIVATE wbc_sim)

# wbc-estop: sends a soft e-stop or its reset on <prefix>ESTOP.
add_executable(wbc-estop wbc_estop_main.cc)
target_link_libraries(wbc-estop PRIVATE wbc_lcmtypes)
