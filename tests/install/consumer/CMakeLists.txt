# A project of its own using an installed wbc (the install test,
# tests/install/install_test.cmake, builds it against a temporary prefix).
cmake_minimum_required(VERSION 3.16)
project(wbc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(wbc REQUIRED)
message(STATUS "wbc ${wbc_DATA_DIR}")

# Every installed header, in one file: each must compile with only the
# package's include directories (and its dependencies').
file(GLOB_RECURSE wbc_headers RELATIVE ${wbc_INCLUDE_DIR}
     ${wbc_INCLUDE_DIR}/*.h ${wbc_INCLUDE_DIR}/*.hpp)
set(all_headers ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc)
set(text "// Generated: every header of ${wbc_INCLUDE_DIR}.\n")
foreach(header ${wbc_headers})
  string(APPEND text "#include \"${header}\"\n")
endforeach()
file(WRITE ${all_headers} "${text}")

add_executable(wbc_consumer main.cc ${all_headers})
target_link_libraries(wbc_consumer PRIVATE wbc::config wbc::lcmtypes wbc::daemon)
target_compile_definitions(wbc_consumer PRIVATE WBC_DATA_DIR="${wbc_DATA_DIR}")
