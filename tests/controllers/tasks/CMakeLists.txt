# Task tests. The Task base (task.cc) is compiled by wbc_stack; link it after
# wbc_tasks so the static link resolves Task::Task. Until wbc_stack exists,
# compile task.cc into the test itself (never into wbc_tasks).
if(TARGET wbc_stack)
  set(_task_libs wbc_tasks wbc_stack wbc_model)
  set(_task_base "")
else()
  set(_task_libs wbc_tasks wbc_model)
  set(_task_base ${PROJECT_SOURCE_DIR}/controllers/tasks/task.cc)
endif()
foreach(t task_jacobian cartesian_convergence)
  wbc_add_test(${t}_test SOURCES ${t}_test.cc ${_task_base} LIBS ${_task_libs} LABELS controllers)
endforeach()
wbc_add_test(task_allocation_test SOURCES task_allocation_test.cc ${_task_base}
  LIBS ${_task_libs} LABELS controllers)
