# controllers/stack/: the strict-priority stack and the shared task machinery
# (the Task base class and the one place where tasks become weighted rows).
add_library(wbc_stack
  level_problem.cc
  null_space_basis.cc
  null_space_chain.cc
  stack.cc
  task_rows.cc
  ${PROJECT_SOURCE_DIR}/controllers/tasks/task.cc)
target_link_libraries(wbc_stack PUBLIC wbc_solvers wbc_model Eigen3::Eigen)
