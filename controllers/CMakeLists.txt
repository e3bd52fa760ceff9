# controllers/: tasks, constraints, the priority stack, solver back-ends and
# stack configuration. Each concept folder builds its own library.
foreach(part solvers tasks constraints stack config)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
