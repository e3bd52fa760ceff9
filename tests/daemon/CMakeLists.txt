foreach(t measured_state pose_trajectory controller wbcd)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.cc)
    wbc_add_test(${t}_test SOURCES ${t}_test.cc LIBS wbc_daemon LABELS daemon)
  endif()
endforeach()

# Links the sim library as the test's physics (the daemon itself never does).
wbc_add_test(controller_allocation_test SOURCES controller_allocation_test.cc
  LIBS wbc_daemon wbc_sim LABELS daemon)
