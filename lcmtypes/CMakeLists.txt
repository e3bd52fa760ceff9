# LCM message types of package `wbc`.
#
# At build time lcm-gen turns lcmtypes/*.lcm into
#   - C++ headers in ${CMAKE_CURRENT_BINARY_DIR}/cpp/wbc/*.hpp, exposed by the
#     INTERFACE library `wbc_lcmtypes` (code does #include "wbc/robot_state_t.hpp"),
#   - with a JDK, ${CMAKE_BINARY_DIR}/lcmtypes/wbc_lcmtypes.jar (target
#     `wbc_lcmtypes_jar`, part of `all`), which lcm-spy uses to decode the types.
# Everything is regenerated when a .lcm file changes. The list below is
# explicit so that a new type is a reviewed change; add the file here.

set(WBC_LCM_TYPES
  wrench_t
  robot_state_t
  joint_command_t
  task_reference_t
  controller_status_t
  state_ack_t
  estop_t
  supervisor_status_t
  bridge_status_t
  plan_check_t
)

set(wbc_lcm_files "")
set(wbc_lcm_hpp "")
set(wbc_lcm_java "")
set(wbc_lcm_cpp_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(wbc_lcm_java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
foreach(type ${WBC_LCM_TYPES})
  list(APPEND wbc_lcm_files ${CMAKE_CURRENT_SOURCE_DIR}/${type}.lcm)
  list(APPEND wbc_lcm_hpp ${wbc_lcm_cpp_dir}/wbc/${type}.hpp)
  list(APPEND wbc_lcm_java ${wbc_lcm_java_dir}/wbc/${type}.java)
endforeach()

# C++: --cpp-std c++11 makes the constants `static constexpr`, which C++17
# makes inline, so they can be ODR-used (passed by reference) without a
# separate definition. lcm-gen writes to cpp-raw/; harden_cpp.cmake copies the
# headers to cpp/ with bounds checks added to the decoders (see that file).
set(wbc_lcm_raw_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp-raw)
string(REPLACE ";" "," wbc_lcm_types_csv "${WBC_LCM_TYPES}")
add_custom_command(
  OUTPUT ${wbc_lcm_hpp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${wbc_lcm_raw_dir}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${wbc_lcm_raw_dir}
          ${wbc_lcm_files}
  COMMAND ${CMAKE_COMMAND} -DIN_DIR=${wbc_lcm_raw_dir} -DOUT_DIR=${wbc_lcm_cpp_dir}
          -DTYPES=${wbc_lcm_types_csv}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/harden_cpp.cmake
  DEPENDS ${wbc_lcm_files} ${CMAKE_CURRENT_SOURCE_DIR}/harden_cpp.cmake
  COMMENT "lcm-gen: C++ headers for the wbc LCM types"
  VERBATIM)

# An INTERFACE library with the generated headers as sources: every target
# that links it waits for the headers to be generated.
# SYSTEM: the generated code does not build warning-free with -Wpedantic.
add_library(wbc_lcmtypes INTERFACE ${wbc_lcm_hpp} lcm_codec.h)
# Installed, the generated headers are in the package's include directory
# (cmake/WbcInstall.cmake installs ${wbc_lcm_cpp_dir}/wbc).
target_include_directories(wbc_lcmtypes SYSTEM INTERFACE $<BUILD_INTERFACE:${wbc_lcm_cpp_dir}>)
target_link_libraries(wbc_lcmtypes INTERFACE wbc::lcm)

# Java: the jar lcm-spy needs to decode the types (scripts/lcm-spy).
find_file(LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
if(Java_FOUND AND LCM_JAR)
  set(wbc_lcm_class_dir ${CMAKE_CURRENT_BINARY_DIR}/classes)
  set(WBC_LCMTYPES_JAR ${CMAKE_BINARY_DIR}/lcmtypes/wbc_lcmtypes.jar)
  # Sources and classes are made anew each time so that a removed or renamed
  # type never lingers in the jar.
  add_custom_command(
    OUTPUT ${WBC_LCMTYPES_JAR}
    BYPRODUCTS ${wbc_lcm_java}
    COMMAND ${CMAKE_COMMAND} -E remove_directory ${wbc_lcm_java_dir}
    COMMAND ${CMAKE_COMMAND} -E remove_directory ${wbc_lcm_class_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${wbc_lcm_java_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${wbc_lcm_class_dir}
    COMMAND ${LCM_GEN} --java --jpath ${wbc_lcm_java_dir} ${wbc_lcm_files}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${LCM_JAR}
            -d ${wbc_lcm_class_dir} ${wbc_lcm_java}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${WBC_LCMTYPES_JAR} -C ${wbc_lcm_class_dir} .
    DEPENDS ${wbc_lcm_files}
    COMMENT "lcm-gen + javac: ${WBC_LCMTYPES_JAR}"
    VERBATIM)
  add_custom_target(wbc_lcmtypes_jar ALL DEPENDS ${WBC_LCMTYPES_JAR})
  # Read by tests/lcmtypes (the Java decode test) through these properties.
  set_target_properties(wbc_lcmtypes_jar PROPERTIES
    WBC_JAR_FILE ${WBC_LCMTYPES_JAR}
    WBC_LCM_JAR ${LCM_JAR})
else()
  message(STATUS "lcmtypes: no JDK or no /usr/share/java/lcm.jar "
                 "(packages default-jdk-headless, liblcm-java); "
                 "wbc_lcmtypes.jar and lcm-spy decoding are not built")
endif()
