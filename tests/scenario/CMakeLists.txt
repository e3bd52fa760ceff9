# Tests of scenario/ (wbc-scenario): the network-free parts, and the
# process-level acceptance test of the squat (needs wbc-sim and wbcd).
wbc_add_test(scenario_test
  SOURCES scenario_config_test.cc check_evaluator_test.cc report_writers_test.cc
          scenario_player_test.cc state_kinematics_test.cc child_process_test.cc
  LIBS wbc_scenario tinyxml2::tinyxml2
  LABELS scenario)

# The paper's squat, with and without the torque constraint, through the real
# processes over UDP multicast on a port of its own (active-set back-end,
# lockstep: 9.6 s for both runs in a clean-clone CI run). Every check of
# scenarios/squat.yaml.
if(TARGET wbc-scenario)
  add_test(NAME squat_acceptance
    COMMAND $<TARGET_FILE:wbc-scenario> squat
            --out ${PROJECT_BINARY_DIR}/squat-test
            --lcm-url "udpm://239.255.76.67:7710?ttl=0")
  set_tests_properties(squat_acceptance PROPERTIES TIMEOUT 600 LABELS acceptance)
  # The same on the ipopt back-end (26 s for both runs in the same CI run).
  add_test(NAME squat_acceptance_ipopt
    COMMAND $<TARGET_FILE:wbc-scenario> squat
            --stack ${PROJECT_SOURCE_DIR}/controllers/config/coman_squat_ipopt.yaml
            --out ${PROJECT_BINARY_DIR}/squat-test-ipopt
            --lcm-url "udpm://239.255.76.67:7740?ttl=0")
  set_tests_properties(squat_acceptance_ipopt PROPERTIES TIMEOUT 900 LABELS acceptance)
endif()

# The runner end to end against the real wbc-sim, with a hold-only stand-in
# for wbcd (hold_daemon): recording, LCM log, CSV, JUnit, plots, exit status;
# and with the real wbcd, the reproducibility of a lockstep run.
add_executable(scenario_hold_daemon hold_daemon.cc)
target_link_libraries(scenario_hold_daemon PRIVATE wbc_lcmtypes)
if(TARGET wbc-sim AND TARGET wbc-scenario)
  wbc_add_test(scenario_process_test
    SOURCES scenario_process_test.cc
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
  foreach(t squat_acceptance squat_acceptance_ipopt scenario_lockstep_reproducible)
    if(TEST ${t})
      set_tests_properties(${t} PROPERTIES ENVIRONMENT "${WBC_SANITIZER_ENV}")
    endif()
  endforeach()
endif()
