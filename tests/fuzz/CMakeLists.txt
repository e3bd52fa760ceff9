# Fuzz targets (LLVMFuzzerTestOneInput) for every LCM message decoder, the
# robot link's datagram decoders and the stack, scenario and plan file
# parsers. Here each is built with fuzz_driver.cc and replays its committed
# seed corpus (corpus/<target>/) as a ctest test; with WBC_FUZZ (clang's
# libFuzzer: scripts/test-fuzz) the same sources search for new inputs.
set(lcm_messages_libs wbc_lcmtypes)
set(udp_link_libs wbc_bridge_link)
set(stack_file_libs wbc_config)
set(scenario_file_libs wbc_scenario)
set(plan_file_libs wbc_planner)
foreach(t lcm_messages udp_link stack_file scenario_file plan_file)
  if(WBC_FUZZ)
    add_executable(${t}_fuzz ${t}_fuzz.cc)
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${t}_fuzz ${t}_fuzz.cc fuzz_driver.cc)
    add_test(NAME fuzz_corpus_${t} COMMAND ${t}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz_corpus_${t} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  target_link_libraries(${t}_fuzz PRIVATE ${${t}_libs})
  target_compile_definitions(${t}_fuzz PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
