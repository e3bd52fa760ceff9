# Catch2 v2 tests, mirroring the source tree. Each area's folder registers its
# own executables with wbc_add_test().

add_library(wbc_catch_main STATIC catch_main.cc)
target_link_libraries(wbc_catch_main PUBLIC Catch2::Catch2)

# wbc_add_test(NAME SOURCES a.cc b.cc LIBS lib1 lib2 [LABELS l])
# One executable per test file group; every TEST_CASE becomes a ctest test.
function(wbc_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE wbc_catch_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WBC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}")
endfunction()

foreach(area lcmtypes model controllers sim daemon scenario)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
