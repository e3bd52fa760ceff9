# Task tests. The Task base (task.cc) is compiled by wbc_stack; link it after
# wbc_tasks so the static link resolves Task::Task.
set(_task_libs wbc_tasks wbc_stack wbc_model)
foreach(t task_jacobian cartesian_convergence)
  wbc_add_test(${t}_test SOURCES ${t}_test.cc LIBS ${_task_libs} LABELS controllers)
endforeach()
wbc_add_test(task_allocation_test SOURCES task_allocation_test.cc
  LIBS ${_task_libs} LABELS controllers)
