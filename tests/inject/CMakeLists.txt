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
