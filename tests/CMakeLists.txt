# Catch2 v2 tests, mirroring the source tree. Each area's folder registers its
# own executables with wbc_add_test().

# WBC_SANITIZE=ON: run-time options of ASan, LeakSanitizer and UBSan for
# every test, passed on to the processes a test starts. Leaks inside
# third-party libraries are suppressed by sanitizer/lsan.supp (each entry says
# why); everything else fails the test.
if(WBC_SANITIZE)
  set(WBC_SANITIZER_ENV
    "ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()

add_library(wbc_catch_main STATIC catch_main.cc)
target_link_libraries(wbc_catch_main PUBLIC Catch2::Catch2)

# wbc_add_test(NAME SOURCES a.cc b.cc LIBS lib1 lib2 [LABELS l] [TIMEOUT s])
# One executable per test file group; every TEST_CASE becomes a ctest test
# (TIMEOUT: each one's bound, for tests that start processes).
function(wbc_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE wbc_catch_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WBC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # -w NoTests: a ctest test whose filter matches no test case fails
  # instead of passing with "No tests ran" (a name with a ';' is cut there
  # by the discovery, and its truncated filter matched nothing).
  if(T_TIMEOUT)
    catch_discover_tests(${name} EXTRA_ARGS -w NoTests PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  else()
    catch_discover_tests(${name} EXTRA_ARGS -w NoTests PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(WBC_SANITIZE)
    # The sanitizer options on every test of this executable (and so on the
    # wbcd, wbc-sim and wbc-scenario processes it starts). Discovered tests
    # exist only when ctest runs, so a ctest include file, read after the
    # discovery's own, sets them.
    set(env_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_sanitizer_env.cmake)
    file(WRITE ${env_file}
      "if(DEFINED ${name}_TESTS)\n"
      "  set_tests_properties(\${${name}_TESTS} PROPERTIES ENVIRONMENT \"${WBC_SANITIZER_ENV}\")\n"
      "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${env_file})
  endif()
endfunction()

foreach(area lcmtypes faults model controllers supervisor sim bridge daemon planner scenario inject ctl viewer bench install fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
