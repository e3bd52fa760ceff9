# Tests of the wbc LCM types (lcmtypes/).

wbc_add_test(lcmtypes_test
  SOURCES lcm_roundtrip_test.cc lcm_codec_test.cc lcm_url_test.cc trajectory_profile_test.cc
  LIBS wbc_lcmtypes
  LABELS lcmtypes)

# With a JDK: the Java classes (the jar lcm-spy uses) decode what C++ encodes.
if(TARGET wbc_lcmtypes_jar)
  get_target_property(wbc_jar wbc_lcmtypes_jar WBC_JAR_FILE)
  get_target_property(wbc_lcm_jar wbc_lcmtypes_jar WBC_LCM_JAR)
  set(java_class_dir ${CMAKE_CURRENT_BINARY_DIR}/java-classes)
  set(java_class ${java_class_dir}/PrintRobotState.class)
  add_custom_command(
    OUTPUT ${java_class}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_class_dir}
    COMMAND ${Java_JAVAC_EXECUTABLE} -encoding UTF-8 -cp ${wbc_lcm_jar}:${wbc_jar}
            -d ${java_class_dir} ${CMAKE_CURRENT_SOURCE_DIR}/PrintRobotState.java
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/PrintRobotState.java ${wbc_jar} wbc_lcmtypes_jar
    COMMENT "javac PrintRobotState (lcmtypes Java decode test)"
    VERBATIM)
  add_custom_target(lcmtypes_java_test_classes ALL DEPENDS ${java_class})

  wbc_add_test(lcmtypes_java_test
    SOURCES lcm_java_decode_test.cc
    LIBS wbc_lcmtypes
    LABELS lcmtypes)
  add_dependencies(lcmtypes_java_test lcmtypes_java_test_classes)
  target_compile_definitions(lcmtypes_java_test PRIVATE
    WBC_JAVA="${Java_JAVA_EXECUTABLE}"
    WBC_JAVA_CLASSPATH="${wbc_lcm_jar}:${wbc_jar}:${java_class_dir}")
endif()
