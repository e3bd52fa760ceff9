# cmake --install into a temporary prefix; a project of its own
# (consumer/) finds the package, links wbc::config and loads the squat stack
# with the installed model; the installed programs find their files in the
# prefix (install_test.cmake says what it checks). LCM port 7771.
if(WBC_SANITIZE)
  # The installed libraries are instrumented: so must the consumer be.
  string(REPLACE ";" " " wbc_consumer_flags "${wbc_sanitize_flags}")
endif()
add_test(NAME install_and_consume
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCXX_FLAGS=${wbc_consumer_flags}
    -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/reach.yaml
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_and_consume PROPERTIES LABELS install TIMEOUT 300)
if(WBC_SANITIZE)
  set_tests_properties(install_and_consume PROPERTIES ENVIRONMENT "${WBC_SANITIZER_ENV}")
endif()
