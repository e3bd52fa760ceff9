# Tests of scenario/ (wbc-scenario): the network-free parts, and the
# process-level acceptance test of the squat (needs wbc-sim and wbcd).
wbc_add_test(scenario_test
  SOURCES scenario_config_test.cc check_evaluator_test.cc report_writers_test.cc
          scenario_player_test.cc state_kinematics_test.cc child_process_test.cc
          settle_speeds_test.cc source_filter_test.cc receive_failures_test.cc
  LIBS wbc_scenario wbc_planned_targets tinyxml2::tinyxml2
  LABELS scenario)

# Every scenario file, each through the real processes over UDP multicast on
# a port of its own (active-set back-end, lockstep; each file's header says
# what it judges). The squat again on the ipopt back-end: its runs that
# name no stack file of their own take coman_squat_ipopt.yaml (with_torque_limits;
# the runs that switch the constraint off or loosen it name the unguarded
# active-set stacks).
if(TARGET wbc-scenario)
  set(port 7760)
  foreach(scenario squat reach lean squat_fast infeasible planned_squat)
    add_test(NAME ${scenario}_acceptance
      COMMAND $<TARGET_FILE:wbc-scenario> run ${PROJECT_SOURCE_DIR}/scenarios/${scenario}.yaml
              --out ${PROJECT_BINARY_DIR}/${scenario}-test
              --lcm-url "udpm://239.255.76.67:${port}?ttl=0")
    set_tests_properties(${scenario}_acceptance PROPERTIES TIMEOUT 600 LABELS acceptance)
    list(APPEND acceptance_tests ${scenario}_acceptance)
    math(EXPR port "${port} + 1")
  endforeach()
  add_test(NAME squat_acceptance_ipopt
    COMMAND $<TARGET_FILE:wbc-scenario> squat
            --stack ${PROJECT_SOURCE_DIR}/controllers/config/coman_squat_ipopt.yaml
            --out ${PROJECT_BINARY_DIR}/squat-test-ipopt
            --lcm-url "udpm://239.255.76.67:7740?ttl=0")
  set_tests_properties(squat_acceptance_ipopt PROPERTIES TIMEOUT 900 LABELS acceptance)
  list(APPEND acceptance_tests squat_acceptance_ipopt)
  # The squat through the hardware bridge (wbc-robot-emulator behind
  # wbc-hwbridge, real time), with the emulator's default noise and latency
  # and with 5 % of the packets lost each way. Alone on the machine: real
  # time on two cores shared with other tests would time the daemon's ticks
  # against the load, not against the robot.
  set(port 7776)
  set(link_port 7822)
  foreach(loss 0 0.05)
    set(name squat_bridge_acceptance_loss_${loss})
    add_test(NAME ${name}
      COMMAND $<TARGET_FILE:wbc-scenario> run ${PROJECT_SOURCE_DIR}/scenarios/squat_bridge.yaml
              --target bridge --emulator-arg=--loss=${loss} --link-port ${link_port}
              --out ${PROJECT_BINARY_DIR}/squat-bridge-test-${loss}
              --lcm-url "udpm://239.255.76.67:${port}?ttl=0")
    set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS acceptance RUN_SERIAL TRUE)
    list(APPEND acceptance_tests ${name})
    math(EXPR port "${port} + 1")
    math(EXPR link_port "${link_port} + 2")
  endforeach()
endif()

# The runner end to end against the real wbc-sim, with a hold-only stand-in
# for wbcd (hold_daemon): recording, LCM log, CSV, JUnit, plots, exit status;
# and with the real wbcd, the reproducibility of a lockstep run.
add_executable(scenario_hold_daemon hold_daemon.cc)
target_link_libraries(scenario_hold_daemon PRIVATE wbc_lcmtypes)
if(TARGET wbc-sim AND TARGET wbc-scenario)
  # forged_messages_process_test.cc: LCM port 7790.
  wbc_add_test(scenario_process_test
    SOURCES scenario_process_test.cc forged_messages_process_test.cc
    LIBS wbc_scenario tinyxml2::tinyxml2
    LABELS process)
  target_compile_definitions(scenario_process_test PRIVATE
    WBC_SCENARIO_BIN="$<TARGET_FILE:wbc-scenario>"
    WBC_SIM_BIN="$<TARGET_FILE:wbc-sim>"
    WBC_HOLD_DAEMON_BIN="$<TARGET_FILE:scenario_hold_daemon>"
    WBC_DAEMON_BIN="$<TARGET_FILE:wbcd>")
  add_dependencies(scenario_process_test wbc-scenario wbc-sim scenario_hold_daemon wbcd)
  # Keeps every core busy for one of its two runs: alone, not to slow others.
  add_test(NAME scenario_lockstep_reproducible
    COMMAND scenario_process_test "[reproducible]")
  set_tests_properties(scenario_lockstep_reproducible PROPERTIES
    RUN_SERIAL TRUE TIMEOUT 300 LABELS process)
endif()

# The sanitizer build's run-time options (tests/CMakeLists.txt) on the tests
# registered here by hand, as wbc_add_test does for the discovered ones.
if(WBC_SANITIZE)
  foreach(t ${acceptance_tests} scenario_lockstep_reproducible)
    if(TEST ${t})
      set_tests_properties(${t} PROPERTIES ENVIRONMENT "${WBC_SANITIZER_ENV}")
    endif()
  endforeach()
endif()
