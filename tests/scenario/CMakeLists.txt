# Tests of scenario/ (wbc-scenario): the network-free parts, and the
# process-level acceptance test of the squat (needs wbc-sim and wbcd).
wbc_add_test(scenario_test
  SOURCES scenario_config_test.cc check_evaluator_test.cc report_writers_test.cc
          scenario_player_test.cc state_kinematics_test.cc
  LIBS wbc_scenario tinyxml2::tinyxml2
  LABELS scenario)

# The paper's squat, with and without the torque constraint, through the real
# processes. Passes only once wbc-sim and wbcd exist and the controller meets
# the acceptance criteria of scenarios/squat.yaml.
if(TARGET wbc-scenario)
  add_test(NAME squat_acceptance
    COMMAND $<TARGET_FILE:wbc-scenario> squat
            --out ${PROJECT_BINARY_DIR}/squat-test
            --lcm-url "udpm://239.255.76.67:7710?ttl=0")
  set_tests_properties(squat_acceptance PROPERTIES TIMEOUT 600 LABELS acceptance)
endif()
